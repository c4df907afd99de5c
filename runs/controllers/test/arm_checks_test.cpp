// The arm checks against the shipped RV-M2: the top-down reach scan agrees with the closed-form wrist
// limit, the shipped scenarios pass, and a band beyond the reach is refused naming the key and the reach.
#include "runs/controllers/arm_checks.h"

#include <gtest/gtest.h>

#include <cmath>

#include "control/grasp_stage.h"
#include "control/top_down_ik.h"
#include "runs/scenario/scenario_error.h"
#include "sim/world_config.h"

namespace vsgrasp::runs {
namespace {

// r at which the wrist point L above the pre-grasp TCP is a2 + a3 from the shoulder (the outer limit)
double wrist_limit_radius(const Scenario& s, const control::TopDownIk& ik) {
  const sim::WorldConfig world;
  const double pre_z =
      world.table.top_z_m + world.tray.size_m.z() + s.cube.size_m[2] + s.grasp.approach_height_m;
  const double h = pre_z + ik.l_m() - ik.d1_m();
  const double reach = ik.a2_m() + ik.a3_m();
  return ik.a1_m() + std::sqrt(reach * reach - h * h);
}

TEST(ArmChecks, TopDownReachEndsAtTheWristLimitOfThePreGrasp) {
  const control::ArmKinematics arm = control::ArmKinematics::rvm2();
  const control::TopDownIk ik(arm);
  Scenario s = default_scenario();
  for (double approach : {0.05, 0.10, 0.20}) {
    s.grasp.approach_height_m = approach;
    const TopDownReach reach = top_down_reach(s, arm);
    const double limit = wrist_limit_radius(s, ik);
    EXPECT_LE(reach.max_m, limit) << approach;
    EXPECT_GT(reach.max_m, limit - 0.001) << approach;
    EXPECT_LT(reach.min_m, s.workspace.reach_radius_m.min) << approach;
  }
}

TEST(ArmChecks, ShippedScenariosFitTheArm) {
  for (const char* name : {"paper", "fast", "accel", "circle", "shuttle", "wide", "realistic"}) {
    const std::string path = std::string(VSGRASP_ASSETS_DIR) + "/scenarios/" + name + ".yaml";
    EXPECT_NO_THROW(check_scenario_against_arm(load_scenario(path), "")) << path;
  }
}

TEST(ArmChecks, BandBeyondTheReachIsRefusedNamingTheKeyAndTheReach) {
  Scenario s = default_scenario();
  const TopDownReach reach = top_down_reach(s, control::ArmKinematics::rvm2());
  s.workspace.reach_radius_m.max = reach.max_m + 0.002;
  try {
    check_scenario_against_arm(s, "");
    FAIL() << "a band 2 mm beyond the reach was accepted";
  } catch (const ScenarioError& e) {
    const std::string msg = e.what();
    EXPECT_NE(msg.find("'workspace.reach_radius_m'"), std::string::npos) << msg;
    EXPECT_NE(msg.find("pre-grasp"), std::string::npos) << msg;
  }
  s.workspace.reach_radius_m.max = reach.max_m;  // the reach's own end is fine
  EXPECT_NO_THROW(check_scenario_against_arm(s, ""));
  s.workspace.reach_radius_m.min = reach.min_m - 0.002;
  EXPECT_THROW(check_scenario_against_arm(s, ""), ScenarioError);
}

}  // namespace
}  // namespace vsgrasp::runs
