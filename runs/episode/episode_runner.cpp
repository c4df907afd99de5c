#include "runs/episode/episode_runner.h"

#include <chrono>
#include <cmath>
#include <fstream>
#include <limits>
#include <memory>
#include <nlohmann/json.hpp>
#include <numbers>
#include <optional>

#include "common/pinhole_camera.h"
#include "control/arm_kinematics.h"
#include "runs/controllers/command_check.h"
#include "runs/controllers/controller_registry.h"
#include "runs/episode/camera_rig.h"
#include "runs/episode/fig7.h"
#include "runs/episode/frame_export.h"
#include "runs/episode/judge.h"
#include "runs/episode/servo_record.h"
#include "runs/report/csv_writer.h"
#include "runs/report/trajectory_schema.h"
#include "runs/report/video_writer.h"
#include "runs/scenario/episode_setup.h"
#include "runs/scenario/scenario_error.h"
#include "sim/world.h"

namespace vsgrasp::runs {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

sim::WorldConfig world_config(const Scenario& scenario, const EpisodeSetup& setup,
                              const std::string& urdf_path) {
  sim::WorldConfig c;
  c.urdf_path = urdf_path;
  // a table large enough for every path the workspace bands allow
  c.table.centre_xy_m = kTableCentreXyM;
  c.table.size_xy_m = kTableSizeXyM;
  c.tray.motion = tray_motion(setup, scenario.motion.type);
  c.cube.size_m = Eigen::Vector3d(scenario.cube.size_m[0], scenario.cube.size_m[1], scenario.cube.size_m[2]);
  c.cube.mass_kg = scenario.cube.mass_kg;
  c.cube.friction = scenario.cube.friction;
  c.cube.yaw_rad = setup.cube_yaw_rad;
  c.gripper.force_n = scenario.grasp.close_force_n;
  apply_scene_colours(scenario.scene, c);
  const ClutterSpec& k = scenario.clutter;
  for (const ClutterBoxSetup& b : setup.clutter) {
    sim::ClutterBoxConfig box;
    box.size_m = Eigen::Vector3d(k.size_m[0], k.size_m[1], k.size_m[2]);
    box.mass_kg = k.mass_kg;
    box.yaw_rad = b.yaw_rad;
    box.kinematic = k.motion == "line";
    const Eigen::Vector2d heading(std::cos(b.heading_rad), std::sin(b.heading_rad));
    box.motion = box.kinematic ? sim::TrayMotion::line(b.start_xy, heading, b.speed_mps)
                               : sim::TrayMotion::stationary(b.start_xy);
    const Eigen::Vector3f other = Eigen::Vector3d(k.rgb[0], k.rgb[1], k.rgb[2]).cast<float>();
    box.rgb = k.colour == "cube" ? c.cube.rgb : other;
    box.top_rgb = k.colour == "cube" ? c.cube.top_rgb : box.rgb;
    c.clutter.push_back(box);
  }
  return c;
}

bool is_finger(const sim::World& world, const std::string& body) {
  return body == world.finger_link_name(sim::Finger::kLeft) ||
         body == world.finger_link_name(sim::Finger::kRight);
}

bool is_arm_link(const sim::World& world, const std::string& body) {
  return !is_finger(world, body) && body != "cube" && body != "tray" && body != "table" && body != "ground" &&
         !sim::is_clutter_name(body);
}

/// Any link of the robot, fingers included.
bool is_robot_link(const sim::World& world, const std::string& body) {
  return is_finger(world, body) || is_arm_link(world, body);
}

/// An arm link (not a finger) touching the table, tray, cube or ground: a collision.
std::optional<std::string> arm_collision(const sim::World& world) {
  for (const auto& c : world.contacts()) {
    if (c.distance_m > 0.0) continue;
    const bool a_arm = is_arm_link(world, c.body_a), b_arm = is_arm_link(world, c.body_b);
    if (a_arm != b_arm && !sim::is_clutter_name(a_arm ? c.body_b : c.body_a))
      return (a_arm ? c.body_a : c.body_b) + " hit " + (a_arm ? c.body_b : c.body_a);
  }
  return std::nullopt;
}

/// Any robot link, a finger too, touching a clutter box: a collision (the hand went for the wrong box or
/// swept into one).
std::optional<std::string> clutter_collision(const sim::World& world) {
  if (world.clutter_count() == 0) return std::nullopt;
  for (const auto& c : world.contacts()) {
    if (c.distance_m > 0.0) continue;
    if (sim::is_clutter_name(c.body_a) && is_robot_link(world, c.body_b))
      return c.body_b + " hit " + c.body_a + " (a clutter box)";
    if (sim::is_clutter_name(c.body_b) && is_robot_link(world, c.body_a))
      return c.body_a + " hit " + c.body_b + " (a clutter box)";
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

/// One trajectory.csv row, in the order of trajectory::trajectory_columns()
/// (runs/report/trajectory_schema.h).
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
  log.add(cmd.meeting_m.x()).add(cmd.meeting_m.y()).add(cmd.meeting_t_s).add(cmd.meeting_sigma_m);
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

/// The ground-truth baseline's observation (the only controller kind that gets one).
GroundTruthObservation ground_truth_observation(const sim::World& world, const StepTruth& truth,
                                                double cube_height_m) {
  GroundTruthObservation obs;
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

/// One episode from set-up to outcome, split by what happens when: the set-up (draw, world, camera,
/// controller, writers), a camera frame (capture, control, exports), the checks that end it after each
/// physics step (judge, collision, divergence, timeout), and the result.
class EpisodeLoop {
 public:
  EpisodeLoop(const Scenario& scenario, const RunOptions& options, const EpisodeResources& resources,
              int episode, std::uint64_t seed, const std::filesystem::path& episode_dir)
      : scenario_(scenario),
        options_(options),
        episode_dir_(episode_dir),
        wall_start_(Clock::now()),
        setup_(draw_episode_setup(scenario, seed)),
        world_(world_config(scenario, setup_, resources.urdf_path)),
        arm_(resources.urdf_path.empty() ? control::ArmKinematics::rvm2()
                                         : control::ArmKinematics::from_urdf_file(resources.urdf_path)),
        camera_(resources.renderer, scenario, setup_.light, seed, arm_),
        steps_per_frame_(camera_steps_per_frame(scenario.camera)),
        frame_dt_(steps_per_frame_ * world_.dt_s()) {
    result_.episode = episode;
    result_.seed = seed;
    record_setup();
    const ControllerKind& kind = controller_kind(options.controller);
    const ControllerContext context{
        scenario, options, arm_, camera_.intrinsics(), seed, resources.controller_batch};
    if (resources.controller_override) {
      closed_loop_ = resources.controller_override(context);
    } else if (kind.make_ground_truth) {
      ground_truth_ = kind.make_ground_truth(context);
    } else {
      closed_loop_ = kind.make(context);
      check_commands_ = kind.user_supplied;
    }
    if (options.frames_every > 0) std::filesystem::create_directories(episode_dir / "frames");
    if (options.video) {  // --video: every camera frame
      const FrameRate rate{static_cast<int>(kPhysicsRateHz), steps_per_frame_};
      eye_video_.emplace(episode_dir / "eye.mp4", rate);
      overview_video_.emplace(episode_dir / "overview.mp4", rate);
    }
    if (options.write_trajectory)
      log_.emplace(episode_dir / "trajectory.csv", trajectory::trajectory_columns());
    if (options.record_servo && closed_loop_ && !episode_dir.empty()) {
      auto writer = std::make_shared<ServoFrameWriter>(episode_dir / "servo_frames.jsonl");
      closed_loop_->set_servo_observer(
          [writer](const control::IbvsOutput& ibvs, double t_s, const control::ServoCommand& command) {
            (*writer)(ibvs, t_s, command);
          });
    }
  }

  // Physics steps up to the next camera frame, which it captures; the result when the episode ended first.
  std::optional<EpisodeResult> to_next_frame() {
    for (;;) {
      truth_ = StepTruth{sim::summarize(world_.cube_finger_contacts(sim::Finger::kLeft)),
                         sim::summarize(world_.cube_finger_contacts(sim::Finger::kRight)), world_.cube_pose(),
                         world_.frame_pose("tcp")};
      if (step_ % steps_per_frame_ == 0) return capture();
      if (auto end = end_step(false)) return end;
    }
  }

  // The controller's command on the captured frame, then the physics up to the next frame.
  std::optional<EpisodeResult> advance() {
    if (auto end = control_frame()) return end;
    if (auto end = end_step(true)) return end;
    return to_next_frame();
  }

  GraspPhase phase() const { return ground_truth_ ? ground_truth_->phase() : closed_loop_->phase(); }
  const CameraFrame& frame() const { return camera_.last(); }
  const control::ControllerInput& input() const { return input_; }
  EpisodeTruth truth() const {
    EpisodeTruth t;
    t.time_s = world_.time_s();
    t.cube_pose = truth_.cube_pose;
    t.cube_velocity_mps = world_.cube_linear_velocity();
    t.tcp_pose = truth_.tcp_pose;
    t.left_force_n = truth_.left.normal_force_n;
    t.right_force_n = truth_.right.normal_force_n;
    t.gripper_opening_m = world_.gripper_opening_m();
    t.true_px = camera_.last().true_px;
    return t;
  }
  double frame_period_s() const { return frame_dt_; }
  const control::ArmKinematics& arm() const { return arm_; }
  const render::Intrinsics& intrinsics() const { return camera_.intrinsics(); }

 private:
  // the step's trajectory row, the checks that end the episode, then the physics step
  std::optional<EpisodeResult> end_step(bool frame) {
    if (log_ && (frame || options_.log_steps)) {
      const auto tl = Clock::now();
      write_trajectory_row(*log_, world_, to_string(phase()), camera_.last(), cmd_, truth_);
      log_->end_row();
      timing_.logging_s += seconds_since(tl);
    }
    if (auto end = after_step(truth_)) return end;
    const auto tp = Clock::now();
    world_.step();
    timing_.physics_s += seconds_since(tp);
    ++timing_.steps;
    ++step_;
    return std::nullopt;
  }

  void record_setup() {
    result_.extra["cube_start_xy_m"] = {setup_.cube_start_xy.x(), setup_.cube_start_xy.y()};
    result_.extra["cube_yaw_rad"] = setup_.cube_yaw_rad;
    result_.extra["heading_rad"] = setup_.heading_rad;
    result_.extra["draws"] = setup_.draws;
    if (setup_.shuttle) result_.extra["shuttle_stroke_m"] = {setup_.shuttle_back_m, setup_.shuttle_forward_m};
    result_.extra["speed_mps"] = setup_.speed_mps;
    if (!setup_.clutter.empty()) {  // absent without clutter: results as they were
      nlohmann::ordered_json boxes = nlohmann::ordered_json::array();
      for (const ClutterBoxSetup& b : setup_.clutter)
        boxes.push_back({{"start_xy_m", {b.start_xy.x(), b.start_xy.y()}},
                         {"distance_m", (b.start_xy - setup_.cube_start_xy).norm()},
                         {"yaw_rad", b.yaw_rad},
                         {"heading_rad", b.heading_rad},
                         {"speed_mps", b.speed_mps}});
      result_.extra["clutter"] = boxes;
    }
    if (scenario_.scene.lighting == "lit") {
      constexpr double kToDeg = 180.0 / std::numbers::pi;
      result_.extra["light_elevation_deg"] = setup_.light.elevation_rad * kToDeg;
      result_.extra["light_azimuth_deg"] = setup_.light.azimuth_rad * kToDeg;
      result_.extra["light_intensity"] = setup_.light.intensity;
    }
  }

  // camera frame: render and perceive; the controller's input
  std::optional<EpisodeResult> capture() {
    const auto t0 = Clock::now();
    const CameraFrame* shot = nullptr;
    try {
      shot = &camera_.capture(world_);
    } catch (const std::exception& e) {
      return finish(EpisodeOutcome::kRenderFailed, e.what());
    }
    timing_.capture_s += seconds_since(t0);
    input_ = control::ControllerInput{};  // perception output and joint readings only
    input_.corners = shot->measurement;
    input_.joints.time_s = world_.time_s();
    input_.joints.q_rad = world_.joint_positions();
    input_.joints.qdot_radps = world_.joint_velocities();
    return std::nullopt;
  }

  // control on the captured frame, then the frame's records and exports
  std::optional<EpisodeResult> control_frame() {
    const CameraFrame* shot = &camera_.last();
    const StepTruth& truth = truth_;
    const auto t0 = Clock::now();
    const GraspPhase before = phase();
    if (ground_truth_) {
      cmd_ =
          ground_truth_->update(ground_truth_observation(world_, truth, scenario_.cube.size_m[2]), frame_dt_);
    } else {
      try {
        cmd_ = closed_loop_->update(input_);
      } catch (const RunInterrupted&) {
        throw;
      } catch (const ControllerError& e) {  // a user's controller failed: an outcome, the run goes on
        return finish(EpisodeOutcome::kControllerError, e.what());
      } catch (const std::exception& e) {
        if (!check_commands_) throw;  // a shipped controller's bug stops the run
        return finish(EpisodeOutcome::kControllerError, std::string("the controller threw: ") + e.what());
      }
      if (check_commands_) {
        if (auto bad = command_error(cmd_, arm_)) return finish(EpisodeOutcome::kControllerError, *bad);
      }
    }
    if (cmd_.failure) return finish(*cmd_.failure, cmd_.failure_reason);
    if (cmd_.mode == ControlCommand::Mode::kPosition) {
      world_.set_position_targets(cmd_.value);
    } else {
      world_.set_velocity_targets(cmd_.value);
    }
    if (cmd_.close_gripper) world_.close_gripper();
    timing_.control_s += seconds_since(t0);
    if (before != GraspPhase::kLift && phase() == GraspPhase::kLift)
      lift_start_cube_z_ = truth.cube_pose.translation().z();
    if (phase() == GraspPhase::kHold && !judge_)
      judge_.emplace(scenario_.judge, scenario_.grasp.lift_m, scenario_.grasp.hold_s);
    record_frame(*shot);
    ++frame_index_;
    return std::nullopt;
  }

  // ground truth for the results only: whether a clutter box's top centre lies in the eye-in-hand image
  bool clutter_in_view(const CameraFrame& shot) const {
    const Eigen::Isometry3d optical_T_world = shot.camera.world_T_optical.inverse();
    for (std::size_t i = 0; i < world_.clutter_count(); ++i) {
      const Eigen::Isometry3d box = world_.clutter_pose(i);
      const Eigen::Vector3d top = box * Eigen::Vector3d(0, 0, 0.5 * scenario_.clutter.size_m[2]);
      const auto px = project_optical(shot.camera.intrinsics, optical_T_world * top);
      if (px && in_image(shot.camera.intrinsics, *px)) return true;
    }
    return false;
  }

  void record_frame(const CameraFrame& shot) {
    if (options_.fig7) fig7_.observe(shot, cmd_);
    if (world_.clutter_count() > 0 && clutter_in_view(shot)) ++clutter_frames_in_view_;
    if (shot.detection.complete) ++detected_frames_;
    if (const auto err = detection_error_px(shot)) {
      det_err_sum_ += *err;
      ++det_err_count_;
    }
    const bool png = options_.frames_every > 0 && frame_index_ % options_.frames_every == 0;
    if (!png && !eye_video_) return;
    // the same overlaid images for the PNGs and the videos
    const auto te = Clock::now();
    const cv::Mat eye = eye_frame_image(shot, to_string(phase()), closed_loop_ ? &cmd_ : nullptr);
    const cv::Mat overview = overview_frame_image(camera_.overview(world_), to_string(phase()));
    if (png) {
      write_frame_png(episode_dir_ / "frames", "eye", frame_index_, eye);
      write_frame_png(episode_dir_ / "frames", "overview", frame_index_, overview);
    }
    if (eye_video_) {
      eye_video_->add(eye);
      overview_video_->add(overview);
    }
    timing_.export_s += seconds_since(te);
  }

  // what ends the episode after a physics step. The judge watches every step from the start of the hold;
  // only it declares success, after watching the whole hold (the controller may reach Done first)
  std::optional<EpisodeResult> after_step(const StepTruth& truth) {
    const bool holding = phase() == GraspPhase::kHold || phase() == GraspPhase::kDone;
    if (judge_ && holding) {
      const JudgeSample s = judge_sample(world_, truth, lift_start_cube_z_);
      if (auto f = judge_->observe(s)) return finish(f->outcome, f->reason);
      if (judge_->succeeded()) return finish(EpisodeOutcome::kSuccess, "");
    }
    if (phase() == GraspPhase::kDone && !judge_)
      return finish(EpisodeOutcome::kMissed,
                    "the controller ended the episode without a hold for the judge to watch");
    if (phase() == GraspPhase::kApproach || phase() == GraspPhase::kDescend) {
      if (auto hit = arm_collision(world_)) return finish(EpisodeOutcome::kCollision, *hit);
    }
    if (phase() == GraspPhase::kApproach || phase() == GraspPhase::kDescend ||
        phase() == GraspPhase::kClose) {
      if (auto hit = clutter_collision(world_)) return finish(EpisodeOutcome::kCollision, *hit);
    }
    if (world_.diverged()) return finish(EpisodeOutcome::kPhysicsDiverged, "non-finite or exploding state");
    if (world_.time_s() >= scenario_.episode_timeout_s)
      return finish(EpisodeOutcome::kTimeout, "phase " + to_string(phase()) + " at the timeout");
    return std::nullopt;
  }

  EpisodeResult finish(EpisodeOutcome outcome, const std::string& reason) {
    result_.outcome = outcome;
    result_.reason = reason;
    result_.sim_time_s = world_.time_s();
    result_.time_to_grasp_s = ground_truth_ ? ground_truth_->grasp_time_s() : closed_loop_->grasp_time_s();
    result_.max_slip_m = judge_ ? judge_->max_slip_m() : 0.0;
    result_.extra["camera_frames"] = frame_index_;
    result_.extra["frames_with_face"] = detected_frames_;
    result_.extra["mean_detection_error_px"] = det_err_count_ ? det_err_sum_ / det_err_count_ : kNaN;
    if (world_.clutter_count() > 0) result_.extra["clutter_frames_in_view"] = clutter_frames_in_view_;
    if (log_) log_->close();  // a trajectory the disk could not take stops the run, it is no outcome
    if (eye_video_) {         // ffmpeg's failures throw (the run stops), they are no outcome
      const auto te = Clock::now();
      eye_video_->finish();
      overview_video_->finish();
      timing_.export_s += seconds_since(te);
    }
    if (options_.fig7 && fig7_.ready()) {
      const auto te = Clock::now();
      fig7_.write(episode_dir_ / "fig7.png", scenario_.name + ", " + options_.controller + ", episode " +
                                                 std::to_string(result_.episode));
      timing_.export_s += seconds_since(te);
    }
    if (closed_loop_) {
      const nlohmann::ordered_json metrics = closed_loop_->metrics();  // keep alive through the loop
      for (const auto& [key, value] : metrics.items()) result_.extra[key] = value;
    }
    result_.wall_s = std::chrono::duration<double>(Clock::now() - wall_start_).count();
    result_.timing = timing_json(result_, timing_, camera_.timing());  // not reproducible: timing.json only
    return result_;
  }

  const Scenario& scenario_;
  const RunOptions& options_;
  const std::filesystem::path episode_dir_;
  const Clock::time_point wall_start_;
  EpisodeTiming timing_;
  EpisodeResult result_;
  const EpisodeSetup setup_;
  sim::World world_;
  const control::ArmKinematics arm_;
  CameraRig camera_;
  std::unique_ptr<GroundTruthController> ground_truth_;
  std::unique_ptr<EpisodeController> closed_loop_;
  const int steps_per_frame_;
  const double frame_dt_;
  std::optional<VideoWriter> eye_video_, overview_video_;
  std::optional<CsvWriter> log_;
  Fig7Recorder fig7_;
  std::optional<HoldJudge> judge_;
  double lift_start_cube_z_ = 0;
  ControlCommand cmd_;
  bool check_commands_ = false;  // a user's controller: its commands are checked before they are applied
  StepTruth truth_;
  control::ControllerInput input_;
  std::int64_t step_ = 0;
  int frame_index_ = 0;
  int detected_frames_ = 0;
  double det_err_sum_ = 0;
  int det_err_count_ = 0;
  int clutter_frames_in_view_ = 0;  // camera frames with a clutter box's top centre in the image
};

Episode::Episode(const Scenario& scenario, const RunOptions& options, const EpisodeResources& resources,
                 int episode, std::uint64_t seed, const std::filesystem::path& episode_dir)
    : loop_(std::make_unique<EpisodeLoop>(scenario, options, resources, episode, seed, episode_dir)) {}

Episode::~Episode() = default;

std::optional<EpisodeResult> Episode::start() { return loop_->to_next_frame(); }
std::optional<EpisodeResult> Episode::advance() { return loop_->advance(); }
GraspPhase Episode::phase() const { return loop_->phase(); }
const CameraFrame& Episode::frame() const { return loop_->frame(); }
const control::ControllerInput& Episode::input() const { return loop_->input(); }
EpisodeTruth Episode::truth() const { return loop_->truth(); }
double Episode::frame_period_s() const { return loop_->frame_period_s(); }
const control::ArmKinematics& Episode::arm() const { return loop_->arm(); }
const render::Intrinsics& Episode::intrinsics() const { return loop_->intrinsics(); }

EpisodeResult run_episode(const Scenario& scenario, const RunOptions& options,
                          const EpisodeResources& resources, int episode, std::uint64_t seed,
                          const std::filesystem::path& episode_dir) {
  Episode e(scenario, options, resources, episode, seed, episode_dir);
  if (auto end = e.start()) return *end;
  for (;;) {
    if (auto end = e.advance()) return *end;
  }
}

}  // namespace vsgrasp::runs
