// Only the judge declares success: a controller whose state machine jumps to Done without a hold, or that
// "holds" a cube it never lifted, does not get a success, whatever its phase says.
#include <gtest/gtest.h>

#include <filesystem>

#include "runs/episode/episode_runner.h"
#include "runs/scenario/seeding.h"

namespace vsgrasp::runs {
namespace {

/// Stands still and reports `phase_at_once` from the first frame on (Hold for `hold_frames` frames, then
/// Done).
class FakeController : public EpisodeController {
 public:
  FakeController(GraspPhase first, int frames) : first_(first), frames_(frames) {}
  ControlCommand update(const control::ControllerInput& in) override {
    ++seen_;
    ControlCommand c;
    c.value = in.joints.q_rad;
    return c;
  }
  GraspPhase phase() const override { return seen_ <= frames_ ? first_ : GraspPhase::kDone; }
  double grasp_time_s() const override { return -1; }

 private:
  GraspPhase first_;
  int frames_;
  int seen_ = 0;
};

EpisodeResult run_with(std::unique_ptr<render::Renderer>& renderer, GraspPhase first, int frames) {
  EpisodeResources res;
  res.renderer = renderer.get();
  res.controller_override = [=](const ControllerContext&) {
    return std::make_unique<FakeController>(first, frames);
  };
  RunOptions options;
  options.controller = "ibvs";
  options.write_trajectory = false;
  const auto dir = std::filesystem::temp_directory_path() / "vsgrasp_judge_decides";
  return run_episode(default_scenario(), options, res, 0, episode_seed(1, 0), dir);
}

TEST(JudgeDecides, ControllerJumpingToDoneIsNotASuccess) {
  auto renderer = render::Renderer::create();
  const EpisodeResult r = run_with(renderer, GraspPhase::kDone, 0);
  EXPECT_FALSE(r.success());
  EXPECT_EQ(r.outcome, EpisodeOutcome::kMissed) << r.reason;
  EXPECT_NE(r.reason.find("judge"), std::string::npos) << r.reason;
}

TEST(JudgeDecides, HoldOfACubeNeverLiftedIsNotASuccess) {
  auto renderer = render::Renderer::create();
  const EpisodeResult r = run_with(renderer, GraspPhase::kHold, 1);  // one frame of "hold", then Done
  EXPECT_FALSE(r.success());
  EXPECT_EQ(r.outcome, EpisodeOutcome::kDropped) << r.reason;
}

}  // namespace
}  // namespace vsgrasp::runs
