#include "runs/study/run_request.h"

#include <sys/stat.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstring>

#include "common/enum_names.h"
#include "learning/firl_learner.h"
#include "runs/controllers/controller_registry.h"
#include "runs/scenario/scenario_error.h"

namespace vsgrasp::runs {
void check_field_choice(const char* field, const std::string& value,
                        const std::vector<std::string>& allowed) {
  if (std::find(allowed.begin(), allowed.end(), value) != allowed.end()) return;
  std::string list;
  for (const auto& a : allowed) list += (list.empty() ? "" : ", ") + a;
  throw ScenarioError(std::string(field) + " = '" + value + "': must be one of " + list);
}

std::vector<std::string> predictor_choices() { return {"none", "kalman"}; }

std::vector<std::string> learning_rule_choices() { return names_of(learning::kLearningRuleNames); }

void check_field_range(const char* field, long long value, long long low, long long high) {
  if (value < low || value > high)
    throw ScenarioError(std::string(field) + " = " + std::to_string(value) + ": must be from " +
                        std::to_string(low) + " to " + std::to_string(high));
}

void check_field_file(const char* field, const std::string& path) {
  if (path.empty()) return;  // not given: the default
  if (const std::string problem = input_file_problem(path); !problem.empty())
    throw ScenarioError(std::string(field) + ": " + problem);
}

std::string input_file_problem(const std::string& path) {
  struct stat st {};
  if (::stat(path.c_str(), &st) != 0)
    return "'" + path + "': not found (cannot open it: " + std::strerror(errno) + ")";
  if (S_ISDIR(st.st_mode)) return "'" + path + "' is a folder, not a file";
  if (!S_ISREG(st.st_mode))
    return "'" + path + "' is not a regular file (a FIFO, pipe, device or socket): give a file";
  if (::access(path.c_str(), R_OK) != 0) return "'" + path + "': cannot read it: " + std::strerror(errno);
  return "";
}

void check_request_fields(const RunRequest& r) {
  check_field_range("episodes", r.episodes, 1, kMaxEpisodes);
  check_field_range("first_episode", r.first_episode, 0, kMaxFirstEpisode);
  check_field_range("jobs", r.jobs, 0, kMaxJobs);
  check_field_range("frames", r.options.frames_every, 0, kMaxFramesEvery);
  if (!std::isfinite(r.speed_mps) || r.speed_mps > kMaxSpeedMps)
    throw ScenarioError("speed_mps = " + std::to_string(r.speed_mps) + ": must be from 0 to " +
                        std::to_string(kMaxSpeedMps) + " m/s (or not given)");
  check_field_choice("controller", r.options.controller, controller_names());
  check_field_choice("predictor", r.options.predictor, predictor_choices());
  if (r.options.record_servo && !controller_kind(r.options.controller).servo_stage)
    throw ScenarioError(
        "controller = '" + r.options.controller +
        "': records no servo frames (it does not servo through the grasp stage); record ibvs, "
        "firl or a servo law (a ServoLaw, register_servo_law)");
  if (!r.options.rule.empty()) check_field_choice("rule", r.options.rule, learning_rule_choices());
  check_field_file("scenario", r.scenario_file);
  check_field_file("urdf", r.urdf_path);
  if (r.options.weights != "untrained") check_field_file("weights", r.options.weights);
}

}  // namespace vsgrasp::runs
