#include "runs/cli/sweep_command.h"

#include <CLI/CLI.hpp>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <map>
#include <memory>
#include <nlohmann/json.hpp>
#include <opencv2/imgcodecs.hpp>
#include <set>
#include <sstream>

#include "common/atomic_file.h"
#include "common/provenance.h"
#include "runs/batch/output_paths.h"
#include "runs/batch/shard.h"
#include "runs/cli/run_command.h"
#include "runs/controllers/controller_registry.h"
#include "runs/report/line_chart.h"
#include "runs/scenario/scenario_error.h"
#include "runs/scenario/scenario_overrides.h"
#include "runs/study/run_batch.h"

namespace vsgrasp::runs {
namespace fs = std::filesystem;
using Json = nlohmann::ordered_json;

namespace {

struct SweepArgs {
  RunRequest run;  // the flags every point shares
  std::vector<std::string> sets;
  std::string controllers = "ibvs";
  std::string out = "out/sweep";
  std::string shard;
  bool resume = false;
};

struct Point {
  std::string controller, value, dir;
};

std::vector<std::string> split_list(const std::string& text) {
  std::vector<std::string> out;
  std::stringstream in(text);
  for (std::string item; std::getline(in, item, ',');) {
    const auto b = item.find_first_not_of(' '), e = item.find_last_not_of(' ');
    out.push_back(b == std::string::npos ? "" : item.substr(b, e - b + 1));
  }
  if (text.empty() || text.back() == ',') out.push_back("");  // getline drops a last, empty item
  return out;
}

/// Refuses an empty, repeated or folder-unsafe item of a comma list (each names a folder of the sweep).
void check_list(const std::vector<std::string>& items, const std::string& what) {
  std::set<std::string> seen;
  for (const auto& v : items) {
    if (v.empty()) throw ScenarioError("sweep: " + what + ": an empty value in the list");
    if (!seen.insert(v).second) throw ScenarioError("sweep: " + what + ": '" + v + "' is listed twice");
    if (v.find('/') != std::string::npos || v == "." || v == "..")
      throw ScenarioError("sweep: " + what + ": '" + v +
                          "' cannot be part of a folder name (it contains '/' or is '.' or '..')");
  }
}

/// The one --set with a list is the swept key; the others are fixed overrides of every point.
void split_sets(const SweepArgs& a, std::vector<std::string>& fixed, ScenarioOverride& swept,
                std::vector<std::string>& values) {
  int lists = 0;
  for (const auto& s : a.sets) {
    const ScenarioOverride o = parse_override(s);
    const bool is_list =
        o.value.find(',') != std::string::npos && o.value.front() != '{' && o.value.front() != '[';
    if (!is_list) {
      fixed.push_back(s);
      continue;
    }
    ++lists;
    swept = o;
    values = split_list(o.value);
  }
  if (lists != 1) {
    throw ScenarioError("sweep: give exactly one --set KEY=V1,V2,... with the values to sweep (got " +
                        std::to_string(lists) + "), e.g. --set motion.speed_mps=0.01,0.025,0.05");
  }
  check_list(values, "--set " + swept.key + "=" + swept.value);
}

void write_outputs(const SweepArgs& a, const std::string& key, const std::vector<Point>& points,
                   const std::vector<std::string>& controllers, const std::vector<std::string>& values) {
  std::ostringstream csv;
  csv << "controller,key,value,episodes,successes,success_rate,wilson95_low,wilson95_high,"
         "median_time_to_grasp_s,median_tracking_err_px,run\n";
  std::map<std::string, Series> lines;
  const cv::Scalar colours[] = {{200, 60, 20}, {30, 140, 30}, {20, 20, 200}, {150, 50, 150}};
  bool numeric = true;
  for (const auto& v : values) {
    char* end = nullptr;
    std::strtod(v.c_str(), &end);
    numeric = numeric && end && *end == '\0';
  }
  for (std::size_t k = 0; k < points.size(); ++k) {
    const Point& p = points[k];
    std::ifstream in(fs::path(p.dir) / "summary.json");
    const Json s = Json::parse(in);
    const auto num = [&](const char* name) {
      return s.contains(name) && s[name].is_number() ? s[name].dump() : "";
    };
    csv << p.controller << "," << key << "," << p.value << "," << s["episodes"] << "," << s["successes"]
        << "," << s["success_rate"].dump() << "," << s["success_rate_wilson95"]["low"].dump() << ","
        << s["success_rate_wilson95"]["high"].dump() << "," << num("median_time_to_grasp_s") << ","
        << num("median_tracking_err_px") << "," << p.dir << "\n";
    Series& line = lines[p.controller];
    const auto index = std::find(controllers.begin(), controllers.end(), p.controller) - controllers.begin();
    line.label = p.controller;
    line.bgr = colours[index % 4];
    line.markers = true;
    line.x.push_back(numeric ? std::stod(p.value) : static_cast<double>(line.x.size()));
    line.y.push_back(s["success_rate"].get<double>());
    line.y_low.push_back(s["success_rate_wilson95"]["low"].get<double>());
    line.y_high.push_back(s["success_rate_wilson95"]["high"].get<double>());
  }
  std::vector<Series> series;
  for (const auto& c : controllers) series.push_back(lines[c]);
  ChartSpec spec;
  spec.title = "grasp success rate, Wilson 95 % interval (" + std::to_string(a.run.episodes) +
               " episodes per point, seed " + std::to_string(a.run.seed) + ")";
  spec.x_label = numeric ? key : key + " (value index)";
  spec.y_label = "success rate";
  spec.width = 1000;
  spec.height = 420;
  const cv::Mat img = draw_line_chart(spec, series, {});
  std::vector<unsigned char> png;
  if (!cv::imencode(".png", img, png)) throw std::runtime_error("sweep: PNG encoding failed");
  write_file_atomically(fs::path(a.out) / "sweep.csv", csv.str());
  write_file_atomically(fs::path(a.out) / "sweep.png",
                        std::string_view(reinterpret_cast<const char*>(png.data()), png.size()));
}

/// The controllers of the sweep exist, and the learner flags have a point they act on.
void check_controllers(const SweepArgs& a, const std::vector<std::string>& controllers) {
  check_list(controllers, "--controllers " + a.controllers);
  bool any_learner = false;
  for (const auto& c : controllers) {
    const ControllerKind* kind = find_controller_kind(c);
    if (!kind) throw ScenarioError("sweep: --controllers: unknown controller '" + c + "'");
    any_learner = any_learner || kind->takes_learner_flags;
  }
  // the learner flags act on the learner's points of a mixed sweep; with no such point they are a mistake
  const bool learner_flags =
      !a.run.options.weights.empty() || a.run.options.freeze || !a.run.options.rule.empty();
  if (learner_flags && !any_learner)
    throw ScenarioError("sweep: --weights, --freeze and --rule apply to the " + kinds_taking_learner_flags() +
                        " points only, and --controllers " + a.controllers + " has none");
}

/// --out is new, or a sweep folder of this very sweep (continued with --resume or replaced).
void check_sweep_folder(const SweepArgs& a, const fs::path& out, const Json& definition) {
  if (fs::exists(out) && !fs::is_directory(out))
    throw ScenarioError("sweep: --out " + a.out + " exists and is not a folder");
  if (fs::exists(out) && !a.resume && !a.run.overwrite)
    throw ScenarioError("sweep: --out " + a.out + " exists: continue it with --resume, or pass --overwrite");
  // a sweep writes only into a folder of its own (sweep.json from its start, sweep.csv at its end)
  if (fs::exists(out) && !fs::is_empty(out) && !fs::exists(out / "sweep.json") &&
      !fs::exists(out / "sweep.csv"))
    throw ScenarioError(
        "sweep: --out " + a.out +
        " is not a vsgrasp sweep folder (no sweep.json): vsgrasp writes a sweep only into a new "
        "folder or one of its own sweeps; choose another --out");
  if (fs::exists(out / "sweep.json")) {  // our folder, but is it this sweep?
    Json theirs = Json::parse(std::ifstream(out / "sweep.json"), nullptr, false);
    if (!theirs.is_discarded()) theirs.erase("command_line");
    if (theirs != definition)
      throw ScenarioError("sweep: --out " + a.out + " holds another sweep (" +
                          (theirs.is_discarded() ? std::string("an unreadable sweep.json") : theirs.dump()) +
                          "; this command: " + definition.dump() +
                          "): its results would be mixed or replaced; choose another --out");
  }
}

/// The sweep's points, controller by controller, value by value.
struct SweepPlan {
  std::vector<Point> points;
  std::vector<RunRequest> requests;
};

/// Every point is checked as its run would check it (scenario, flags, weights, and the folder of the points
/// this shard runs) before the first one runs; two values that give one scenario are the same point.
SweepPlan plan_points(const SweepArgs& a, const std::vector<std::string>& fixed,
                      const ScenarioOverride& swept, const std::vector<std::string>& values,
                      const std::vector<std::string>& controllers, const fs::path& out, const Shard& shard) {
  SweepPlan plan;
  std::map<std::string, std::string> value_of_hash;  // controller + scenario hash -> the value giving it
  for (const auto& c : controllers) {
    for (const auto& v : values) {
      Point p{c, v, (out / c / (swept.key + "=" + v)).string()};
      RunRequest r = a.run;
      r.options.controller = c;
      if (!controller_kind(c).takes_learner_flags)
        r.options.weights.clear(), r.options.freeze = false, r.options.rule.clear();
      r.sets = fixed;
      r.sets.push_back(swept.key + "=" + v);
      r.out_dir = p.dir;
      r.resume_dir = a.resume ? p.dir : "";
      r.shard = "0/1";
      const std::size_t index = plan.points.size();
      const bool ours =
          index % static_cast<std::size_t>(shard.count) == static_cast<std::size_t>(shard.index);
      const std::string hash = check_run_request(r, ours);
      const auto [it, fresh] = value_of_hash.emplace(c + " " + hash, v);
      if (!fresh)
        throw ScenarioError("sweep: --set " + swept.key + "=" + swept.value + ": '" + it->second + "' and '" +
                            v + "' give the same scenario (one point twice)");
      plan.points.push_back(p);
      plan.requests.push_back(r);
    }
  }
  return plan;
}

void sweep(const SweepArgs& a) {
  std::vector<std::string> fixed, values;
  ScenarioOverride swept;
  split_sets(a, fixed, swept, values);
  const auto controllers = split_list(a.controllers);
  check_controllers(a, controllers);
  const fs::path out = output_folder_path(a.out, "--out");
  const Json definition = {{"key", swept.key}, {"values", values}, {"controllers", controllers}};
  check_sweep_folder(a, out, definition);
  const Shard shard = a.shard.empty() ? shard_from_environment() : parse_shard(a.shard);
  const SweepPlan plan = plan_points(a, fixed, swept, values, controllers, out, shard);
  std::error_code ec;
  fs::create_directories(out, ec);
  if (ec)
    throw ScenarioError("sweep: cannot create --out " + a.out + ": " + ec.message() +
                        " (choose a writable folder)");
  if (!fs::exists(out / "sweep.json")) {
    Json marker = {{"command_line", remembered_command_line()}};
    marker.update(definition);
    write_file_atomically(out / "sweep.json", marker.dump(2) + "\n");
  }
  const std::vector<Point>& points = plan.points;
  for (std::size_t k = static_cast<std::size_t>(shard.index); k < points.size(); k += shard.count) {
    std::cerr << "vsgrasp sweep: point " << k + 1 << "/" << points.size() << ": --controller "
              << points[k].controller << " --set " << swept.key << "=" << points[k].value << "\n";
    run_batch(plan.requests[k]);
  }
  std::size_t complete = 0;
  for (const auto& p : points) complete += fs::exists(fs::path(p.dir) / "summary.json");
  if (complete < points.size()) {
    std::cerr << "vsgrasp sweep: " << complete << " of " << points.size()
              << " points complete; after the other shards, run this command again with --resume to write "
              << a.out << "/sweep.csv and sweep.png\n";
    return;
  }
  write_outputs(a, swept.key, points, controllers, values);
  std::cerr << "vsgrasp sweep: " << points.size() << " points -> " << a.out << "/sweep.csv, " << a.out
            << "/sweep.png\n";
}

}  // namespace

void add_sweep_command(CLI::App& app) {
  auto args = std::make_shared<SweepArgs>();
  CLI::App* cmd = app.add_subcommand("sweep", "run one scenario key over a list of values, per controller");
  cmd->add_option(
         "--set", args->sets,
         "KEY=V1,V2,...: the swept key and its values (exactly one list); KEY=VALUE: a fixed override")
      ->required();
  cmd->add_option("--controllers", args->controllers,
                  "comma-separated controllers, one line each in sweep.png")
      ->capture_default_str();
  cmd->add_option("--out", args->out, "sweep folder: <controller>/<key>=<value>/ runs, sweep.csv, sweep.png")
      ->capture_default_str();
  cmd->add_option("--shard", args->shard,
                  "i/N: run every N-th point (default: from the Slurm array, else 0/1); then --resume "
                  "collects");
  cmd->add_flag("--resume", args->resume, "continue the sweep in --out: finished points are kept");
  cmd->add_flag("--overwrite", args->run.overwrite, "replace existing point folders");
  add_run_flags(cmd, &args->run);
  cmd->callback([args] { sweep(*args); });
}

}  // namespace vsgrasp::runs
