#include "runs/episode/judge.h"

#include <sstream>
#include <stdexcept>
#include <string>

namespace vsgrasp::runs {

HoldJudge::HoldJudge(const JudgeSpec& spec, double lift_m, double hold_s)
    : spec_(spec), lift_m_(lift_m), hold_s_(hold_s) {
  if (!(hold_s > 0.0))
    throw std::invalid_argument("HoldJudge: hold_s must be > 0, got " + std::to_string(hold_s));
}

std::optional<JudgeFailure> HoldJudge::observe(const JudgeSample& s) {
  if (failure_) return failure_;
  if (samples_++ == 0) {
    cube_in_tcp_at_start_ = s.cube_in_tcp_m;
    first_t_ = s.time_s;
  }
  last_t_ = s.time_s;
  const auto fail = [&](EpisodeOutcome outcome, const std::string& why) {
    std::ostringstream text;
    text << why << " at t=" << s.time_s << " s";
    failure_ = JudgeFailure{outcome, text.str()};
    return failure_;
  };

  // both fingers touch the cube
  const bool left = s.left_force_n >= spec_.min_finger_force_n;
  const bool right = s.right_force_n >= spec_.min_finger_force_n;
  if (!left || !right) {
    return fail(EpisodeOutcome::kDropped, std::string("lost finger contact (") + (left ? "" : "left ") +
                                              (right ? "" : "right ") + "finger)");
  }
  // contact normals oppose
  const double dot = s.left_normal.normalized().dot(s.right_normal.normalized());
  if (!(dot < spec_.opposing_dot)) {
    std::ostringstream why;
    why << "finger contact normals do not oppose (n_L.n_R = " << dot << ")";
    return fail(EpisodeOutcome::kSlipped, why.str());
  }
  // off the support, lifted by the lift height
  if (s.cube_touches_support) return fail(EpisodeOutcome::kDropped, "cube touches the tray or table");
  if (s.cube_rise_m < lift_m_ - spec_.lift_tolerance_m) {
    std::ostringstream why;
    why << "cube rose only " << s.cube_rise_m * 1e3 << " mm of " << lift_m_ * 1e3 << " mm";
    return fail(EpisodeOutcome::kDropped, why.str());
  }
  // stays in the hand
  const double slip = (s.cube_in_tcp_m - cube_in_tcp_at_start_).norm();
  max_slip_m_ = std::max(max_slip_m_, slip);
  if (slip > spec_.max_slip_m) {
    std::ostringstream why;
    why << "cube slipped " << slip * 1e3 << " mm in the hand";
    return fail(EpisodeOutcome::kSlipped, why.str());
  }
  return std::nullopt;
}

}  // namespace vsgrasp::runs
