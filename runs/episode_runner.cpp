#include "runs/episode_runner.h"

#include <chrono>
#include <cmath>
#include <fstream>
#include <limits>
#include <memory>
#include <nlohmann/json.hpp>
#include <numbers>
#include <optional>

#include "control/arm_kinematics.h"
#include "runs/camera_rig.h"
#include "runs/closed_loop_factory.h"
#include "runs/csv_writer.h"
#include "runs/episode_setup.h"
#include "runs/fig7.h"
#include "runs/frame_export.h"
#include "runs/judge.h"
#include "runs/oracle_controller.h"
#include "runs/scenario_error.h"
#include "runs/trajectory_schema.h"
#include "runs/video_writer.h"
#include "sim/world.h"

namespace vsgrasp::runs {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

sim::WorldConfig world_config(const Scenario& scenario, const EpisodeSetup& setup,
                              const std::string& urdf_path) {
  sim::WorldConfig c;
  c.urdf_path = urdf_path;
  // a table large enough for every path the workspace bands allow
  c.table.centre_xy_m = Eigen::Vector2d(0.42, 0.0);
  c.table.size_xy_m = Eigen::Vector2d(0.54, 1.2);
  c.tray.motion = tray_motion(setup, scenario.motion.type);
  c.cube.size_m = Eigen::Vector3d(scenario.cube.size_m[0], scenario.cube.size_m[1], scenario.cube.size_m[2]);
  c.cube.mass_kg = scenario.cube.mass_kg;
  c.cube.friction = scenario.cube.friction;
  c.cube.yaw_rad = setup.cube_yaw_rad;
  c.gripper.force_n = scenario.grasp.close_force_n;
  apply_scene_colours(scenario.scene, c);
  return c;
}

bool is_arm_link(const sim::World& world, const std::string& body) {
  return body != world.finger_link_name(sim::Finger::kLeft) &&
         body != world.finger_link_name(sim::Finger::kRight) && body != "cube" && body != "tray" &&
         body != "table" && body != "ground";
}

/// An arm link (not a finger) touching the table, tray, cube or ground: a collision.
std::optional<std::string> arm_collision(const sim::World& world) {
  for (const auto& c : world.contacts()) {
    if (c.distance_m > 0.0) continue;
    const bool a_arm = is_arm_link(world, c.body_a), b_arm = is_arm_link(world, c.body_b);
    if (a_arm != b_arm) return (a_arm ? c.body_a : c.body_b) + " hit " + (a_arm ? c.body_b : c.body_a);
  }
  return std::nullopt;
}

std::string face_status_name(const perception::CornerDetection& d) {
  if (d.complete) return "found";
  std::string s(d.reason.empty() ? "not_found" : d.reason);
  for (auto& ch : s) {
    if (ch == ',' || ch == ' ') ch = '_';
  }
  return s;
}

using Clock = std::chrono::steady_clock;
double seconds_since(Clock::time_point t0) {
  return std::chrono::duration<double>(Clock::now() - t0).count();
}

/// Wall time per part of one episode outside the camera rig (which times render and perception itself).
struct EpisodeTiming {
  double physics_s = 0, capture_s = 0, control_s = 0, logging_s = 0, export_s = 0;
  std::int64_t steps = 0;
};

/// Wall time per part of one episode (timing.json; not reproducible).
nlohmann::ordered_json timing_json(const EpisodeResult& result, const EpisodeTiming& timing,
                                   const CaptureTiming& rig) {
  nlohmann::ordered_json t;
  t["wall_s"] = result.wall_s;
  t["sim_time_s"] = result.sim_time_s;
  t["real_time_factor"] = result.wall_s > 0 ? result.sim_time_s / result.wall_s : 0.0;
  t["physics_s"] = timing.physics_s;
  t["render_s"] = rig.render_s;
  t["sensor_s"] = rig.sensor_s;  // part of render_s
  t["perception_s"] = rig.perception_s;
  t["control_s"] = timing.control_s;
  t["logging_s"] = timing.logging_s;
  t["export_s"] = timing.export_s;
  t["ground_truth_s"] = rig.truth_s;
  t["other_s"] = result.wall_s - timing.physics_s - timing.capture_s - timing.control_s - timing.logging_s -
                 timing.export_s;
  t["physics_steps"] = timing.steps;
  t["camera_frames"] = rig.frames;
  return t;
}

/// The ground truth of one physics step that logging, the judge and the oracle read.
struct StepTruth {
  sim::ContactSummary left, right;  // finger-cube contacts
  Eigen::Isometry3d cube_pose, tcp_pose;
};

/// One trajectory.csv row, in the order of trajectory::trajectory_columns() (runs/trajectory_schema.h).
void write_trajectory_row(CsvWriter& log, const sim::World& world, const std::string& phase,
                          const CameraFrame& shot, const ControlCommand& cmd, const StepTruth& truth) {
  const Eigen::VectorXd q = world.joint_positions(), qd = world.joint_velocities();
  const Eigen::Quaterniond rot(truth.cube_pose.linear());
  log.add(world.time_s()).add(phase);
  for (int j = 0; j < control::kNumArmJoints; ++j) log.add(q(j));
  for (int j = 0; j < control::kNumArmJoints; ++j) log.add(qd(j));
  for (int j = 0; j < control::kNumArmJoints; ++j) log.add(cmd.value(j));
  log.add(world.gripper_opening_m());
  for (int k = 0; k < 3; ++k) log.add(truth.cube_pose.translation()(k));
  log.add(rot.w()).add(rot.x()).add(rot.y()).add(rot.z());
  for (int k = 0; k < 3; ++k) log.add(truth.tcp_pose.translation()(k));
  log.add(truth.left.normal_force_n).add(truth.right.normal_force_n).add(face_status_name(shot.detection));
  for (int i = 0; i < 4; ++i) {
    const bool ok = shot.detection.complete;
    log.add(ok ? shot.detection.px[i].x() : kNaN).add(ok ? shot.detection.px[i].y() : kNaN);
  }
  for (int i = 0; i < 4; ++i) {
    const auto& t = shot.true_px[i];
    log.add(t ? t->x() : kNaN).add(t ? t->y() : kNaN);
  }
  for (const auto* pts : {&cmd.predicted_px, &cmd.reference_px}) {
    for (int i = 0; i < 4; ++i) {
      log.add(cmd.has_features ? (*pts)[i].x() : kNaN).add(cmd.has_features ? (*pts)[i].y() : kNaN);
    }
  }
  log.add(detection_error_px(shot).value_or(kNaN)).add(cmd.image_error_px);
}

/// What the judge sees of one physics step (ground truth: judging only).
JudgeSample judge_sample(const sim::World& world, const StepTruth& truth, double lift_start_cube_z) {
  JudgeSample s;
  s.time_s = world.time_s();
  s.left_force_n = truth.left.normal_force_n;
  s.right_force_n = truth.right.normal_force_n;
  s.left_normal = truth.left.normal_on_b;
  s.right_normal = truth.right.normal_on_b;
  s.cube_touches_support = sim::summarize(world.cube_support_contacts()).points > 0;
  s.cube_rise_m = truth.cube_pose.translation().z() - lift_start_cube_z;
  s.cube_in_tcp_m = truth.tcp_pose.inverse() * truth.cube_pose.translation();
  return s;
}

/// The oracle baseline's ground-truth observation (the only controller that gets one).
OracleObservation oracle_observation(const sim::World& world, const StepTruth& truth, double cube_height_m) {
  OracleObservation obs;
  obs.time_s = world.time_s();
  obs.cube_pose = truth.cube_pose;
  obs.cube_velocity_mps = world.cube_linear_velocity();
  obs.cube_height_m = cube_height_m;
  obs.q_rad = world.joint_positions();
  obs.left_force_n = truth.left.normal_force_n;
  obs.right_force_n = truth.right.normal_force_n;
  return obs;
}

}  // namespace

std::vector<std::string> available_controllers() {
  std::vector<std::string> names = {"oracle"};
  for (const auto& n : closed_loop_controllers()) names.push_back(n);
  return names;
}

void check_run_options(const RunOptions& options) {
  const auto names = available_controllers();
  if (std::find(names.begin(), names.end(), options.controller) == names.end()) {
    std::string list;
    for (const auto& n : names) list += (list.empty() ? "" : ", ") + n;
    throw ScenarioError("--controller " + options.controller + ": not available (available: " + list + ")");
  }
}

EpisodeResult run_episode(const Scenario& scenario, const RunOptions& options,
                          const EpisodeResources& resources, int episode, std::uint64_t seed,
                          const std::filesystem::path& episode_dir) {
  const auto wall_start = std::chrono::steady_clock::now();
  EpisodeTiming timing;
  EpisodeResult result;
  result.episode = episode;
  result.seed = seed;
  const EpisodeSetup setup = draw_episode_setup(scenario, seed);
  result.extra["cube_start_xy_m"] = {setup.cube_start_xy.x(), setup.cube_start_xy.y()};
  result.extra["cube_yaw_rad"] = setup.cube_yaw_rad;
  result.extra["heading_rad"] = setup.heading_rad;
  result.extra["draws"] = setup.draws;
  if (setup.shuttle) result.extra["shuttle_stroke_m"] = {setup.shuttle_back_m, setup.shuttle_forward_m};
  result.extra["speed_mps"] = setup.speed_mps;
  if (scenario.scene.lighting == "lit") {
    constexpr double kToDeg = 180.0 / std::numbers::pi;
    result.extra["light_elevation_deg"] = setup.light.elevation_rad * kToDeg;
    result.extra["light_azimuth_deg"] = setup.light.azimuth_rad * kToDeg;
    result.extra["light_intensity"] = setup.light.intensity;
  }

  sim::World world(world_config(scenario, setup, resources.urdf_path));
  const auto arm = resources.urdf_path.empty() ? control::ArmKinematics::rvm2()
                                               : control::ArmKinematics::from_urdf_file(resources.urdf_path);
  CameraRig camera(*resources.renderer, scenario, setup.light, seed, arm);
  std::optional<OracleController> oracle;
  std::unique_ptr<EpisodeController> closed_loop;
  if (options.controller == "oracle") {
    oracle.emplace(arm, scenario.grasp);
  } else {
    closed_loop = resources.controller_override
                      ? resources.controller_override()
                      : make_closed_loop_controller(options.controller, scenario, options, arm,
                                                    camera.intrinsics(), resources.firl, seed);
  }
  const auto phase = [&] { return oracle ? oracle->phase() : closed_loop->phase(); };
  const auto grasp_time = [&] { return oracle ? oracle->grasp_time_s() : closed_loop->grasp_time_s(); };

  const int steps_per_frame = camera_steps_per_frame(scenario.camera);
  const double frame_dt = steps_per_frame * world.dt_s();
  const double cube_height = scenario.cube.size_m[2];
  const std::filesystem::path frames_dir = episode_dir / "frames";
  if (options.frames_every > 0) std::filesystem::create_directories(frames_dir);
  std::optional<VideoWriter> eye_video, overview_video;  // --video: every camera frame
  if (options.video) {
    const FrameRate rate{static_cast<int>(kPhysicsRateHz), steps_per_frame};
    eye_video.emplace(episode_dir / "eye.mp4", rate);
    overview_video.emplace(episode_dir / "overview.mp4", rate);
  }

  std::optional<CsvWriter> log;
  if (options.write_trajectory) log.emplace(episode_dir / "trajectory.csv", trajectory::trajectory_columns());
  Fig7Recorder fig7;
  std::optional<HoldJudge> judge;
  double lift_start_cube_z = 0;
  ControlCommand cmd;
  int frame_index = 0;
  int detected_frames = 0;
  double det_err_sum = 0;
  int det_err_count = 0;

  const auto finish = [&](EpisodeOutcome outcome, const std::string& reason) {
    result.outcome = outcome;
    result.reason = reason;
    result.sim_time_s = world.time_s();
    result.time_to_grasp_s = grasp_time();
    result.max_slip_m = judge ? judge->max_slip_m() : 0.0;
    result.extra["camera_frames"] = frame_index;
    result.extra["frames_with_face"] = detected_frames;
    result.extra["mean_detection_error_px"] = det_err_count ? det_err_sum / det_err_count : kNaN;
    if (eye_video) {  // ffmpeg's failures throw (the run stops), they are no outcome
      const auto te = Clock::now();
      eye_video->finish();
      overview_video->finish();
      timing.export_s += seconds_since(te);
    }
    if (options.fig7 && fig7.ready()) {
      const auto te = Clock::now();
      fig7.write(episode_dir / "fig7.png",
                 scenario.name + ", " + options.controller + ", episode " + std::to_string(episode));
      timing.export_s += seconds_since(te);
    }
    if (closed_loop) {
      const nlohmann::ordered_json metrics = closed_loop->metrics();  // keep alive through the loop
      for (const auto& [key, value] : metrics.items()) result.extra[key] = value;
    }
    result.wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - wall_start).count();
    result.timing = timing_json(result, timing, camera.timing());  // not reproducible: timing.json only
    return result;
  };

  for (std::int64_t step = 0;; ++step) {
    const bool frame = step % steps_per_frame == 0;
    const auto left = sim::summarize(world.cube_finger_contacts(sim::Finger::kLeft));
    const auto right = sim::summarize(world.cube_finger_contacts(sim::Finger::kRight));
    const Eigen::Isometry3d cube_pose = world.cube_pose();
    const Eigen::Isometry3d tcp_pose = world.frame_pose("tcp");

    if (frame) {
      // camera frame: render, perceive, control
      const CameraFrame* shot = nullptr;
      auto t0 = Clock::now();
      try {
        shot = &camera.capture(world);
      } catch (const std::exception& e) {
        return finish(EpisodeOutcome::kRenderFailed, e.what());
      }
      timing.capture_s += seconds_since(t0);
      t0 = Clock::now();
      const GraspPhase before = phase();
      if (oracle) {
        const OracleObservation obs =
            oracle_observation(world, {left, right, cube_pose, tcp_pose}, cube_height);
        const OracleCommand o = oracle->update(obs, frame_dt);
        if (o.ik_failed) return finish(EpisodeOutcome::kUnreachable, o.ik_message);
        cmd = ControlCommand{};
        cmd.value = o.q_target_rad;
        cmd.close_gripper = o.close_gripper;
      } else {
        control::ControllerInput input;  // perception output and joint readings only
        input.corners = shot->measurement;
        input.joints.time_s = world.time_s();
        input.joints.q_rad = world.joint_positions();
        input.joints.qdot_radps = world.joint_velocities();
        cmd = closed_loop->update(input);
        if (cmd.failure) return finish(*cmd.failure, cmd.failure_reason);
      }
      if (cmd.mode == ControlCommand::Mode::kPosition) {
        world.set_position_targets(cmd.value);
      } else {
        world.set_velocity_targets(cmd.value);
      }
      if (cmd.close_gripper) world.close_gripper();
      timing.control_s += seconds_since(t0);
      if (before != GraspPhase::kLift && phase() == GraspPhase::kLift)
        lift_start_cube_z = cube_pose.translation().z();
      if (phase() == GraspPhase::kHold && !judge)
        judge.emplace(scenario.judge, scenario.grasp.lift_m, scenario.grasp.hold_s);

      if (options.fig7) fig7.observe(*shot, cmd);
      if (shot->detection.complete) ++detected_frames;
      if (const auto err = detection_error_px(*shot)) {
        det_err_sum += *err;
        ++det_err_count;
      }
      const bool png = options.frames_every > 0 && frame_index % options.frames_every == 0;
      if (png || eye_video) {  // the same overlaid images for the PNGs and the videos
        const auto te = Clock::now();
        const cv::Mat eye = eye_frame_image(*shot, to_string(phase()), closed_loop ? &cmd : nullptr);
        const cv::Mat overview = overview_frame_image(camera.overview(world), to_string(phase()));
        if (png) {
          write_frame_png(frames_dir, "eye", frame_index, eye);
          write_frame_png(frames_dir, "overview", frame_index, overview);
        }
        if (eye_video) {
          eye_video->add(eye);
          overview_video->add(overview);
        }
        timing.export_s += seconds_since(te);
      }
      ++frame_index;
    }
    if (log && (frame || options.log_steps)) {
      const auto tl = Clock::now();
      write_trajectory_row(*log, world, to_string(phase()), camera.last(), cmd,
                           {left, right, cube_pose, tcp_pose});
      log->end_row();
      timing.logging_s += seconds_since(tl);
    }

    // judge every physics step from the start of the hold; only the judge declares success, after watching
    // the whole hold (the controller may reach Done first: the judge keeps watching)
    const bool holding = phase() == GraspPhase::kHold || phase() == GraspPhase::kDone;
    if (judge && holding) {
      const JudgeSample s = judge_sample(world, {left, right, cube_pose, tcp_pose}, lift_start_cube_z);
      if (auto f = judge->observe(s)) return finish(f->outcome, f->reason);
      if (judge->succeeded()) return finish(EpisodeOutcome::kSuccess, "");
    }
    if (phase() == GraspPhase::kDone && !judge)
      return finish(EpisodeOutcome::kMissed,
                    "the controller ended the episode without a hold for the judge to watch");
    if (phase() == GraspPhase::kApproach || phase() == GraspPhase::kDescend) {
      if (auto hit = arm_collision(world)) return finish(EpisodeOutcome::kCollision, *hit);
    }
    if (world.diverged()) return finish(EpisodeOutcome::kPhysicsDiverged, "non-finite or exploding state");
    if (world.time_s() >= scenario.episode_timeout_s) {
      return finish(EpisodeOutcome::kTimeout, "phase " + to_string(phase()) + " at the timeout");
    }
    const auto tp = Clock::now();
    world.step();
    timing.physics_s += seconds_since(tp);
    ++timing.steps;
  }
}

}  // namespace vsgrasp::runs
