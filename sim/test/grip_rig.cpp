#include "sim/test/grip_rig.h"

#include <algorithm>
#include <cmath>
#include <ostream>
#include <sstream>

#include "sim/test/rvm2_analytic.h"

namespace vsgrasp::sim::test {
namespace {

// the frozen hand: TCP 0.22 m high, 0.45 m out, jaws along world y (cube centre on the TCP, so the pads
// overlap the cube's side faces over 25 of its 30 mm, as in the grasp stage)
const Eigen::Vector3d kHandTcp(0.45, 0.0, 0.22);

// the hand at kHandTcp with the jaws open to the cube's width, the cube centred on the TCP, the jaws
// closing; returns the hand's joint positions
Eigen::VectorXd place_cube_in_closing_hand(World& w, const WorldConfig& cfg) {
  Eigen::VectorXd q;
  top_down_ik(kHandTcp, 0.0, q);
  w.set_joint_positions(q);
  w.set_gripper_opening(cfg.cube.size_m.y());
  Eigen::Isometry3d cube = Eigen::Isometry3d::Identity();
  cube.translation() = w.frame_pose("tcp").translation();
  w.set_cube_state(cube);
  w.close_gripper();
  return q;
}

}  // namespace

WorldConfig rig_config(const GripCase& c, const RigOptions& o) {
  WorldConfig cfg;
  cfg.tray.motion = TrayMotion::stationary({0.45, 0.0});
  cfg.gripper.force_n = c.squeeze_n;
  cfg.cube.mass_kg = c.mass_kg;
  cfg.cube.friction = c.mu;  // combined with the pads' 1.0: mu
  if (o.tweak) o.tweak(cfg);
  return cfg;
}

GripSnapshot snapshot(const World& w, const Eigen::Vector3d& load_dir, double load_n) {
  GripSnapshot s;
  s.load_n = load_n;
  for (int f = 0; f < 2; ++f) {
    for (const Contact& c : w.cube_finger_contacts(f == 0 ? Finger::kLeft : Finger::kRight)) {
      if (c.distance_m > 0.001) continue;
      PadPoint p;
      p.normal_n = c.normal_force_n;
      p.friction_n = c.friction_force_n.norm();
      p.limit_n = c.friction_coefficient * c.normal_force_n;
      p.friction_dir1 = c.friction_dir1;
      p.distance_m = c.distance_m;
      s.pad[f].push_back(p);
      s.pad_normal_n[f] += p.normal_n;
      s.pad_friction_n[f] += p.friction_n;
      // force on the cube against the load
      s.friction_along_load_n -= c.friction_force_n.dot(load_dir);
    }
  }
  s.drive = w.gripper_drive();
  s.opening_m = w.gripper_opening_m();
  s.cube_in_tcp_m = w.frame_pose("tcp").inverse() * w.cube_pose().translation();
  return s;
}

RobotModel rig_robot(const WorldConfig& cfg, const GripCase& c) {
  RobotModel robot = load_urdf(default_urdf_path());
  for (const std::string& n : {cfg.names.finger_left_joint, cfg.names.finger_right_joint}) {
    JointSpec& j = robot.links[static_cast<size_t>(robot.joint_link_index(n))].joint;
    j.effort = std::max(j.effort, c.squeeze_n);
  }
  return robot;
}

GripResult measure_slip(const GripCase& c, const RigOptions& o, std::ostream* log, int log_every) {
  const WorldConfig cfg = rig_config(c, o);
  World w(cfg, rig_robot(cfg, c));
  Eigen::VectorXd q = place_cube_in_closing_hand(w, cfg);

  const double weight = c.mass_kg * cfg.physics.gravity_mps2;
  GripResult r;
  r.coulomb_n = 2 * c.mu * c.squeeze_n;
  r.solver = w.solver_settings();
  auto apply_load = [&](double load) {
    w.set_cube_external_force(Eigen::Vector3d(0, 0, weight) + load * o.load_dir);
  };
  auto step = [&] {
    w.set_position_targets(q);
    w.step();
  };

  apply_load(0);
  const int settle = static_cast<int>(std::lround(o.settle_s / w.dt_s()));
  for (int i = 0; i < settle; ++i) step();
  r.settled = snapshot(w, o.load_dir, 0);
  if (log) *log << "settled: " << describe(r.settled) << "\n";

  const Eigen::Vector3d ref = r.settled.cube_in_tcp_m;
  const int fast = static_cast<int>(std::lround(o.fast_s / w.dt_s()));
  const int ramp = fast + static_cast<int>(std::lround(o.ramp_s / w.dt_s()));
  const double knee = o.fast_to * r.coulomb_n, top = o.ramp_to * r.coulomb_n;
  r.before_slip = r.settled;
  r.slip_load_n = top;
  for (int i = 1; i <= ramp; ++i) {
    const double load = i <= fast ? knee * i / fast : knee + (top - knee) * (i - fast) / (ramp - fast);
    apply_load(load);
    step();
    GripSnapshot s = snapshot(w, o.load_dir, load);
    if (w.diverged()) {
      r.diverged = true;
      break;
    }
    if ((s.cube_in_tcp_m - ref).norm() > o.slip_m) {
      r.slipped = true;
      r.slip_load_n = load;
      if (log) *log << "slip at step " << i << ": " << describe(s) << "\n";
      break;
    }
    if (log && log_every > 0 && i % log_every == 0) *log << "step " << i << ": " << describe(s) << "\n";
    r.before_slip = std::move(s);
  }
  r.ratio = r.slip_load_n / r.coulomb_n;
  return r;
}

MotionResult measure_motion(const GripCase& c, const RigOptions& o, const HandPath& path, double duration_s,
                            int command_every, std::ostream* log, int log_every) {
  const WorldConfig cfg = rig_config(c, o);
  World w(cfg, rig_robot(cfg, c));
  Eigen::VectorXd q = place_cube_in_closing_hand(w, cfg);
  const double weight = c.mass_kg * cfg.physics.gravity_mps2;
  // squeeze with the weight cancelled, then let gravity act and settle
  w.set_cube_external_force(Eigen::Vector3d(0, 0, weight));
  const int settle = static_cast<int>(std::lround(o.settle_s / w.dt_s()));
  for (int i = 0; i < 2 * settle; ++i) {
    if (i == settle) w.set_cube_external_force(Eigen::Vector3d::Zero());
    if (i % command_every == 0) w.set_position_targets(q);
    w.step();
  }
  MotionResult r;
  const Eigen::Vector3d ref = w.frame_pose("tcp").inverse() * w.cube_pose().translation();
  const int total = static_cast<int>(std::lround(duration_s / w.dt_s()));
  Eigen::Vector3d p1 = w.frame_pose("tcp").translation(), p0 = p1;
  for (int i = 0; i < total; ++i) {
    if (i % command_every == 0) {
      // the target due when the next one comes, as a controller running every command_every steps sends
      top_down_ik(kHandTcp + path((i + command_every) * w.dt_s()), 0.0, q);
      w.set_position_targets(q);
    }
    w.step();
    const Eigen::Vector3d p2 = w.frame_pose("tcp").translation();
    const double accel = i >= 1 ? (p2 - 2 * p1 + p0).norm() / (w.dt_s() * w.dt_s()) : 0.0;
    r.accel_mps2.push_back(accel);
    r.peak_accel_mps2 = std::max(r.peak_accel_mps2, accel);
    p0 = p1;
    p1 = p2;
    GripSnapshot s = snapshot(w, -Eigen::Vector3d::UnitZ(), weight);
    const double slip = (s.cube_in_tcp_m - ref).norm();
    r.max_slip_m = std::max(r.max_slip_m, slip);
    r.final_slip_m = slip;
    if (i == total / 2) r.mid = s;
    if (log && log_every > 0 && i % log_every == 0)
      *log << "step " << i << " tcp " << p2.transpose() << " slip " << slip * 1000 << " mm: " << describe(s)
           << "\n";
    if (i == total - 1) r.dropped = s.pad[0].empty() || s.pad[1].empty();
  }
  return r;
}

MotionResult measure_lift(const GripCase& c, const RigOptions& o, const LiftOptions& l, std::ostream* log,
                          int log_every) {
  const HandPath up = [&](double t) { return Eigen::Vector3d(0, 0, std::min(l.lift_m, l.speed_mps * t)); };
  return measure_motion(c, o, up, l.lift_m / l.speed_mps + l.hold_s, l.command_every, log, log_every);
}

std::string describe(const SolverSettings& s) {
  std::ostringstream o;
  o << "iterations " << s.iterations << ", erp " << s.erp << ", erp2 " << s.erp2 << ", friction erp "
    << s.friction_erp << ", cfm " << s.global_cfm << ", friction cfm " << s.friction_cfm << ", split impulse "
    << s.split_impulse << " (threshold " << s.split_impulse_threshold_m << " m), warmstarting "
    << s.warmstarting << " (" << s.warmstarting_factor << "), articulated warmstarting "
    << s.articulated_warmstarting << " (" << s.articulated_warmstarting_factor << "), 2 friction directions "
    << s.two_friction_directions << ", cone " << s.cone_friction << ", mode " << s.solver_mode;
  return o.str();
}

std::string describe(const GripSnapshot& s) {
  std::ostringstream o;
  o.precision(4);
  o << "load " << s.load_n << " N, friction along load " << s.friction_along_load_n << " N, opening "
    << s.opening_m * 1000 << " mm, cube in tcp " << s.cube_in_tcp_m.transpose() * 1000 << " mm";
  for (int f = 0; f < 2; ++f) {
    o << "\n  " << (f == 0 ? "left " : "right") << ": " << s.pad[f].size() << " points, N "
      << s.pad_normal_n[f] << " N, |f| " << s.pad_friction_n[f] << " N; motor " << s.drive.motor_force_n[f]
      << " N, gear " << s.drive.gear_force_n[f] << " N, limit " << s.drive.limit_force_n[f] << " N, damping "
      << s.drive.damping_force_n[f] << " N";
    for (const PadPoint& p : s.pad[f]) {
      o << "\n    N " << p.normal_n << ", |f| " << p.friction_n << " (limit " << p.limit_n << "), dir1 "
        << p.friction_dir1.transpose() << ", d " << p.distance_m * 1000 << " mm";
    }
  }
  return o.str();
}

}  // namespace vsgrasp::sim::test
