// Per-episode draws from the scenario: the cube's start, yaw and motion, from the episode seed only.
#pragma once

#include <Eigen/Core>
#include <cstdint>
#include <vector>

#include "runs/scenario/clutter_setup.h"
#include "runs/scenario/scenario.h"
#include "sim/tray_motion.h"

namespace vsgrasp::runs {

/// The lit scene's light for one episode (scene.light_*), drawn from the episode seed on a stream of its own.
struct EpisodeLight {
  double elevation_rad = 0, azimuth_rad = 0;  // where the light comes from, above the horizontal / from +x
  double intensity = 1;
  /// The light's direction of travel (from the light towards the scene), world frame, unit.
  Eigen::Vector3d direction() const;
};

EpisodeLight draw_episode_light(const SceneSpec& scene, std::uint64_t seed);

/// One episode's initial conditions (world frame, SI units).
struct EpisodeSetup {
  std::uint64_t seed = 0;
  Eigen::Vector2d cube_start_xy = Eigen::Vector2d::Zero();
  double cube_yaw_rad = 0;
  double heading_rad = 0;  // line/accel: direction of motion; circle: initial tangent
  double speed_mps = 0;
  double accel_mps2 = 0;
  double circle_radius_m = 0;
  int draws = 0;         // how many draws the reach check needed
  bool shuttle = false;  // workspace.boundary shuttle: the tray reverses at the band's edge
  double shuttle_back_m = 0, shuttle_forward_m = 0;  // its stroke behind / ahead of the start
  EpisodeLight light;                                // scene.lighting lit only
  std::vector<ClutterBoxSetup> clutter;              // clutter.boxes, drawn after the cube (clutter_setup.h)
};

/// The tray's motion for a setup (sim::TrayMotion; the cube rides on the tray).
sim::TrayMotion tray_motion(const EpisodeSetup& setup, MotionType type);

/// Where the cube's centre is at time t for a setup (the tray's path; the cube rides on it).
Eigen::Vector2d path_position(const EpisodeSetup& setup, MotionType type, double t_s);

/// Draws the setup of an episode: start in the start band, heading/speed/yaw in their intervals,
/// redrawn until the path stays in the reach band for workspace.path_check_s (boundary redraw), or until
/// the line through the start has a stroke of at least 2 cm inside the band (boundary shuttle). Throws
/// ScenarioError if no draw in 1000 fits (the scenario's bands cannot hold its motion).
EpisodeSetup draw_episode_setup(const Scenario& scenario, std::uint64_t seed);

}  // namespace vsgrasp::runs
