// A hand driven into a clutter box ends the episode as `collision`, naming the box; the same hand held
// above it does not.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <numbers>

#include "control/top_down_ik.h"
#include "runs/episode/episode_runner.h"
#include "runs/scenario/episode_setup.h"
#include "runs/scenario/seeding.h"

namespace vsgrasp::runs {
namespace {

/// Reports the approach and moves the TCP, hand pointing down, above `target` (0.05 m over it for the first
/// second) and then to `final_height_m` above it, the jaws across the box's diagonal.
class IntoTheBox : public EpisodeController {
 public:
  IntoTheBox(const Eigen::Vector3d& target, double final_height_m, double jaw_yaw_rad)
      : target_(target), final_height_m_(final_height_m), jaw_yaw_rad_(jaw_yaw_rad) {}
  ControlCommand update(const control::ControllerInput& in) override {
    static const control::ArmKinematics arm = control::ArmKinematics::rvm2();
    const control::TopDownIk ik(arm);
    const double height = in.joints.time_s < 1.0 ? 0.05 : final_height_m_;
    const auto sol = ik.solve(target_ + Eigen::Vector3d(0, 0, height), jaw_yaw_rad_, in.joints.q_rad(4));
    ControlCommand c;
    c.value = sol.ok() ? sol.q_rad : in.joints.q_rad;
    return c;
  }
  GraspPhase phase() const override { return GraspPhase::kApproach; }
  double grasp_time_s() const override { return -1; }

 private:
  Eigen::Vector3d target_;
  double final_height_m_, jaw_yaw_rad_;
};

EpisodeResult run_towards_box(double final_height_m) {
  Scenario s = load_scenario("", {{"clutter.boxes", "1"}, {"episode_timeout_s", "4"}});
  // the first episode whose box the hand can reach pointing down
  const control::ArmKinematics arm = control::ArmKinematics::rvm2();
  const control::TopDownIk ik(arm);
  std::uint64_t seed = 0;
  ClutterBoxSetup box;
  Eigen::Vector3d top;
  for (std::uint64_t i = 0; i < 100; ++i) {
    seed = episode_seed(5, i);
    box = draw_episode_setup(s, seed).clutter.at(0);
    top = Eigen::Vector3d(box.start_xy.x(), box.start_xy.y(), 0.10 + s.clutter.size_m[2]);
    if (ik.solve(top, 0).ok() && ik.solve(top + Eigen::Vector3d(0, 0, 0.05), 0).ok()) break;
  }
  auto renderer = render::Renderer::create();
  EpisodeResources res;
  res.renderer = renderer.get();
  const double yaw = box.yaw_rad + std::numbers::pi / 4;  // fingers over the box's corners
  res.controller_override = [=](const ControllerContext&) {
    return std::make_unique<IntoTheBox>(top, final_height_m, yaw);
  };
  RunOptions options;
  options.controller = "ibvs";
  options.write_trajectory = false;
  return run_episode(s, options, res, 0, seed,
                     std::filesystem::temp_directory_path() / "vsgrasp_clutter_hit");
}

TEST(ClutterCollision, HandDrivenIntoABoxIsACollisionNamingIt) {
  const EpisodeResult r = run_towards_box(0.0);
  EXPECT_EQ(r.outcome, EpisodeOutcome::kCollision) << r.reason;
  EXPECT_NE(r.reason.find("clutter_0"), std::string::npos) << r.reason;
  ASSERT_TRUE(r.extra.contains("clutter"));
  EXPECT_EQ(r.extra["clutter"].size(), 1u);
}

TEST(ClutterCollision, HandAboveTheBoxIsNoCollision) {
  const EpisodeResult r = run_towards_box(0.05);
  EXPECT_EQ(r.outcome, EpisodeOutcome::kTimeout) << r.reason;
}

}  // namespace
}  // namespace vsgrasp::runs
