// Scenario checks that need the arm's URDF: values the arm cannot carry out are refused before a run, so
// that no run ends every episode the same way because of a setting.
#pragma once

#include <string>
#include <vector>

#include "control/arm_kinematics.h"
#include "runs/scenario/scenario.h"

namespace vsgrasp::runs {

/// Radii from the J1 axis (m) where a top-down grasp has an IK solution at every height the grasp stage
/// uses (pre-grasp, the visual descent, the grasp and the lift), at azimuth 0; NaN bounds when none. The
/// widest contiguous interval of a 1 mm scan over 0.05-1 m.
struct TopDownReach {
  double min_m = 0, max_m = 0;
};
TopDownReach top_down_reach(const Scenario& scenario, const control::ArmKinematics& arm);

/// Throws ScenarioError when the scenario asks for what the arm in `urdf_path` (empty: the default) cannot
/// do, naming the key, its value, what the arm can do and the fix:
/// - grasp.close_force_n above the finger joints' effort (the world caps the squeeze at that effort, so the
///   key would silently do nothing);
/// - a workspace.reach_radius_m x reach_azimuth_deg band with a place that has no top-down grasp at one of
///   the grasp stage's heights (every cube that goes there would end its episode unreachable/joint_limit);
/// - a J1 range that does not cover the reach band's azimuths or the search's sweep, a J5 range under 90 deg,
///   a home pose with the fingertips not above the cube's top face;
/// - a camera that cannot see the whole top face from the pre-grasp or the lowest visual height (the
///   servo's reference s* would leave the image).
void check_scenario_against_arm(const Scenario& scenario, const std::string& urdf_path);

/// What `run`, `sweep`, `train` and `config` load: the scenario of `file` (empty: the built-in one) with
/// `overrides` applied, validated, its warnings printed when `warn`, and checked against the arm of
/// `urdf_path` (check_scenario_against_arm). Throws ScenarioError, or UrdfError / KinematicsError for a
/// bad URDF, naming the file and the problem.
Scenario load_checked_scenario(const std::string& file, const std::vector<ScenarioOverride>& overrides,
                               const std::string& urdf_path, bool warn);

}  // namespace vsgrasp::runs
