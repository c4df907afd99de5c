#include "runs/controllers/arm_checks.h"

#include <cmath>
#include <limits>
#include <numbers>
#include <sstream>
#include <vector>

#include "control/pregrasp.h"
#include "control/top_down_ik.h"
#include "runs/controllers/ibvs_episode_controller.h"
#include "runs/scenario/scenario_error.h"
#include "runs/scenario/scenario_warnings.h"
#include "sim/urdf_model.h"
#include "sim/world_config.h"

namespace vsgrasp::runs {
namespace {

constexpr double kDeg = std::numbers::pi / 180.0;

struct GraspHeight {
  double z_m = 0;
  std::string what;
};

// TCP heights of the grasp stage (control/grasp_stage.cpp): the pre-grasp above the top face, the visual
// descent every 1 cm, the grasp and the top of the lift; the face sits where the stage's search
// assumes it (the set-up's tray + the cube height)
std::vector<GraspHeight> grasp_heights(const Scenario& s) {
  const control::GraspStageConfig g = grasp_stage_config(s);
  const double top_z = g.search_face_z_m;
  const double pre_z = top_z + g.approach_height_m;
  const double grasp_z = top_z - s.cube.size_m[2] + g.tip_clearance_m + g.tcp_above_tips_m;
  std::vector<GraspHeight> h{{pre_z, "the pre-grasp (grasp.approach_height_m above the top face)"},
                             {grasp_z, "the grasp"},
                             {grasp_z + g.lift_m, "the top of the lift (grasp.lift_m)"}};
  for (double z = pre_z - 0.01; z > grasp_z; z -= 0.01) h.push_back({z, "the visual descent"});
  return h;
}

// the first height at which the top-down IK has no solution at (radius, azimuth), or the IK's message
struct ReachFailure {
  bool failed = false;
  std::string message;
};

ReachFailure reach_at(const control::TopDownIk& ik, const std::vector<GraspHeight>& heights, double r,
                      double azimuth_rad) {
  for (const GraspHeight& h : heights) {
    const Eigen::Vector3d tcp(r * std::cos(azimuth_rad), r * std::sin(azimuth_rad), h.z_m);
    // jaws across the arm's plane: J5 at 0, so only J1-J4 decide (the cube's 90 degree symmetry leaves
    // J5 a solution for any yaw)
    const control::IkResult res = ik.solve(tcp, azimuth_rad + std::numbers::pi / 2, 0.0);
    if (!res.ok()) {
      std::ostringstream m;
      m << "at " << h.what << ", TCP z = " << h.z_m << " m: " << res.message;
      return {true, m.str()};
    }
  }
  return {};
}

std::string fmt(double v) {
  std::ostringstream s;
  s << v;
  return s.str();
}

void check_grip_force(const Scenario& scenario, const sim::RobotModel& robot, const std::string& path) {
  const sim::RobotNames names;
  for (const std::string& joint : {names.finger_left_joint, names.finger_right_joint}) {
    const double effort = robot.links[static_cast<std::size_t>(robot.joint_link_index(joint))].joint.effort;
    if (scenario.grasp.close_force_n > effort + 1e-12) {
      std::ostringstream msg;
      msg << "key 'grasp.close_force_n' (" << scenario.grasp.close_force_n
          << " N) exceeds the effort limit of " << joint << " in " << path << " (" << effort
          << " N): the jaws cannot press harder, so the key would do nothing; give at most " << effort
          << " N";
      throw ScenarioError(msg.str());
    }
  }
}

// J1 must turn the arm over the reach band's azimuths and the search's sweep; J5 must turn the jaws to any
// cube yaw modulo its 90 degree symmetry
void check_waist_and_wrist(const Scenario& s, const control::ArmKinematics& arm, const std::string& path) {
  const control::Vector5d lo = arm.lower_rad(), hi = arm.upper_rad();
  const auto deg = [](double rad) { return fmt(rad / kDeg); };
  const std::string j1 = std::string(control::ArmKinematics::kJointNames[0]) + " range " + deg(lo(0)) + ".." +
                         deg(hi(0)) + " deg in " + path;
  const control::GraspStageConfig g = grasp_stage_config(s);
  const double reach = s.workspace.reach_azimuth_deg;
  if (lo(0) > 1e-9 || hi(0) < -1e-9)
    throw ScenarioError(s.source() +
                        ": the workspace bands are centred on azimuth 0 (the +x axis), outside the " + j1 +
                        ": this arm cannot face them (the bands have no azimuth offset)");
  for (double az : {-reach, reach})
    if (az * kDeg < lo(0) - 1e-9 || az * kDeg > hi(0) + 1e-9)
      throw ScenarioError(s.source() + ": key 'workspace.reach_azimuth_deg' (" + fmt(reach) +
                          ") goes where the arm cannot turn: azimuth " + fmt(az) + " deg is outside the " +
                          j1 + "; give a smaller reach_azimuth_deg (and start_azimuth_deg inside it)");
  for (double az : {g.search_centre_deg - g.search_sweep_deg, g.search_centre_deg + g.search_sweep_deg})
    if (az * kDeg < lo(0) - 1e-9 || az * kDeg > hi(0) + 1e-9)
      throw ScenarioError(
          s.source() + ": key 'workspace.start_azimuth_deg' {min: " + fmt(s.workspace.start_azimuth_deg.min) +
          ", max: " + fmt(s.workspace.start_azimuth_deg.max) +
          "}: the search sweeps the start band's azimuths and 5 deg beyond, to " + fmt(az) +
          " deg, outside the " + j1 + "; narrow the start band by 5 deg at that end");
  if (hi(4) - lo(4) < std::numbers::pi / 2 - 1e-9)
    throw ScenarioError(
        s.source() + ": " + control::ArmKinematics::kJointNames[4] + " range " + deg(lo(4)) + ".." +
        deg(hi(4)) + " deg in " + path +
        " spans less than 90 deg: the top-down grasp turns the jaws to the cube's yaw modulo its "
        "90 deg symmetry, which needs J5 to span 90 deg");
}

void check_reach_band(const Scenario& s, const control::ArmKinematics& arm, const std::string& path) {
  check_waist_and_wrist(s, arm, path);
  const control::TopDownIk ik(arm);
  const std::vector<GraspHeight> heights = grasp_heights(s);
  const WorkspaceSpec& w = s.workspace;
  const Interval band = w.reach_radius_m;
  // the arm is symmetric about J1: radii at azimuth 0 (every 1 mm and both ends), J1's range at the band's
  // azimuth ends
  const int n = std::max(1, static_cast<int>(std::ceil((band.max - band.min) / 0.001)));
  for (int i = 0; i <= n; ++i) {
    const double r = band.min + (band.max - band.min) * i / n;
    const ReachFailure f = reach_at(ik, heights, r, 0.0);
    if (!f.failed) continue;
    const TopDownReach reach = top_down_reach(s, arm);
    std::ostringstream msg;
    msg << s.source() << ": key 'workspace.reach_radius_m' {min: " << band.min << ", max: " << band.max
        << "} goes where the arm in " << path << " has no top-down grasp: " << r << " m from the J1 axis, "
        << f.message << ". ";
    if (std::isnan(reach.min_m))
      msg << "With these grasp settings the arm reaches no radius; lower grasp.approach_height_m or "
             "grasp.lift_m";
    else
      msg << "With these grasp settings (grasp.approach_height_m " << fmt(s.grasp.approach_height_m)
          << ", grasp.lift_m " << fmt(s.grasp.lift_m) << ", cube.size_m height " << fmt(s.cube.size_m[2])
          << ") it reaches " << fmt(reach.min_m) << "-" << fmt(reach.max_m)
          << " m: keep reach_radius_m (and start_radius_m inside it) within that, or change those settings";
    throw ScenarioError(msg.str());
  }
  const double r_mid = 0.5 * (band.min + band.max);
  for (double az : {-w.reach_azimuth_deg, w.reach_azimuth_deg}) {
    const ReachFailure f = reach_at(ik, heights, r_mid, az * kDeg);
    if (f.failed)
      throw ScenarioError(s.source() + ": key 'workspace.reach_azimuth_deg' (" + fmt(w.reach_azimuth_deg) +
                          ") goes where the arm in " + path + " has no top-down grasp: azimuth " + fmt(az) +
                          " deg, " + fmt(r_mid) + " m from the J1 axis, " + f.message +
                          "; give a smaller reach_azimuth_deg (and start_azimuth_deg inside it)");
  }
}

// the servo's reference s*(h) must lie in the image from the pre-grasp down to the lowest visual height
void check_reference_view(const Scenario& s, const control::ArmKinematics& arm) {
  const control::GraspStageConfig g = grasp_stage_config(s);
  for (double h : {g.approach_height_m, g.visual_min_height_m}) {
    try {
      control::reference_features(arm, camera_intrinsics(s.camera), cube_model(s), h);
    } catch (const std::invalid_argument& e) {
      throw ScenarioError(
          s.source() + ": the eye-in-hand camera cannot see the whole top face at " +
          (h == g.approach_height_m
               ? "the pre-grasp (grasp.approach_height_m " + fmt(h) + " m)"
               : "the lowest visual height (controller.visual_min_height_m " + fmt(h) + " m)") +
          " with camera.fov_y_deg " + fmt(s.camera.fov_y_deg) + " and a " + std::to_string(s.camera.width) +
          "x" + std::to_string(s.camera.height) + " image, so the servo has no reference there: " + e.what());
    }
  }
}

// the episode starts at the world's home pose: the fingertips must clear the cube's top face there
void check_home_pose(const Scenario& s, const control::ArmKinematics& arm, const std::string& path) {
  const sim::WorldConfig world;
  control::Vector5d q;
  for (int i = 0; i < control::kNumArmJoints; ++i) q(i) = world.initial_q[static_cast<std::size_t>(i)];
  q = q.cwiseMax(arm.lower_rad()).cwiseMin(arm.upper_rad());  // the world clamps it to the joint ranges
  const control::GraspStageConfig g = grasp_stage_config(s);
  const double top_z = g.search_face_z_m;
  const double tips_z = arm.base_T_tcp(q).translation().z() - g.tcp_above_tips_m;
  std::string home;
  for (int i = 0; i < control::kNumArmJoints; ++i) home += (i ? ", " : "") + fmt(q(i) / kDeg);
  if (tips_z < top_z + 0.005)
    throw ScenarioError(s.source() + ": the arm in " + path + " starts (home pose " + home +
                        " deg) with the fingertips at z = " + fmt(tips_z) +
                        " m, not 5 mm above the cube's top face at z = " + fmt(top_z) +
                        " m (cube.size_m height " + fmt(s.cube.size_m[2]) +
                        "): the hand would hit the cube at t = 0; use a shorter arm or a lower cube");
}

}  // namespace

TopDownReach top_down_reach(const Scenario& scenario, const control::ArmKinematics& arm) {
  const control::TopDownIk ik(arm);
  const std::vector<GraspHeight> heights = grasp_heights(scenario);
  constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
  TopDownReach best{kNaN, kNaN};
  double run_start = kNaN;
  for (int mm = 50; mm <= 1001; ++mm) {
    const double r = mm * 0.001;
    const bool ok = mm <= 1000 && !reach_at(ik, heights, r, 0.0).failed;
    if (ok && std::isnan(run_start)) run_start = r;
    if (!ok && !std::isnan(run_start)) {
      const double run_end = r - 0.001;
      if (std::isnan(best.min_m) || run_end - run_start > best.max_m - best.min_m)
        best = {run_start, run_end};
      run_start = kNaN;
    }
  }
  return best;
}

void check_scenario_against_arm(const Scenario& scenario, const std::string& urdf_path) {
  const std::string path = urdf_path.empty() ? sim::default_urdf_path() : urdf_path;
  check_grip_force(scenario, sim::load_urdf(path), path);
  const control::ArmKinematics arm = control::ArmKinematics::from_urdf_file(path);
  check_reach_band(scenario, arm, path);
  check_reference_view(scenario, arm);
  check_home_pose(scenario, arm, path);
}

Scenario load_checked_scenario(const std::string& file, const std::vector<ScenarioOverride>& overrides,
                               const std::string& urdf_path, bool warn) {
  Scenario scenario = load_scenario(file, overrides);
  if (warn) warn_about(scenario);
  check_scenario_against_arm(scenario, urdf_path);
  return scenario;
}

}  // namespace vsgrasp::runs
