// A grip test rig without the controller in the way: the arm frozen top-down in free space, the cube
// teleported between the jaws, the jaws squeezing it with F_n each, then a vertical load on the cube
// (an external force, the cube's weight cancelled at the start) ramped slowly until the cube slips
// (moves more than 1 mm relative to the TCP). Coulomb says a rigid two-finger grip holds a load up to
// 2 mu F_n; the rig reports the load at slip and the contact and drive forces just before it.
#pragma once

#include <Eigen/Core>
#include <functional>
#include <iosfwd>
#include <string>
#include <vector>

#include "sim/world.h"

namespace vsgrasp::sim::test {

struct GripCase {
  double squeeze_n = 15;  // finger force F_n, each [N]
  double mu = 1;          // pad-cube friction coefficient (the pads keep 1, the cube gets mu)
  double mass_kg = 0.1;
};

struct RigOptions {
  double settle_s = 0.3;  // squeeze with the weight cancelled before the ramp
  // the load rises to fast_to x 2 mu F_n in fast_s, then slowly to ramp_to x 2 mu F_n in ramp_s
  double fast_s = 0.5, fast_to = 0.7;
  double ramp_s = 3.0, ramp_to = 1.4;
  double slip_m = 0.001;  // slip threshold: cube displacement relative to the TCP
  Eigen::Vector3d load_dir = -Eigen::Vector3d::UnitZ();  // direction of the load on the cube (world)
  /// Applied to the world config before the world is built (solver or pad settings under test).
  void (*tweak)(WorldConfig&) = nullptr;
};

/// One contact point between the cube and a pad as the rig logs it.
struct PadPoint {
  double normal_n = 0;    // normal force [N]
  double friction_n = 0;  // |friction force| [N]
  double limit_n = 0;     // mu N [N]
  Eigen::Vector3d friction_dir1 = Eigen::Vector3d::Zero();
  double distance_m = 0;
};

/// The state of the grip at one step.
struct GripSnapshot {
  double load_n = 0;             // vertical load on the grip (weight + pull) [N]
  std::vector<PadPoint> pad[2];  // left, right (points within 1 mm)
  double pad_normal_n[2] = {0, 0};
  double pad_friction_n[2] = {0, 0};
  /// Friction force along the load direction, both pads [N] (what carries the load).
  double friction_along_load_n = 0;
  GripperDrive drive;
  double opening_m = 0;
  Eigen::Vector3d cube_in_tcp_m = Eigen::Vector3d::Zero();
};

struct GripResult {
  double slip_load_n = 0;  // load at which the cube moved slip_m relative to the TCP (ramp end if never)
  double coulomb_n = 0;    // 2 mu F_n
  double ratio = 0;        // slip_load_n / coulomb_n
  bool slipped = false;
  bool diverged = false;
  GripSnapshot settled;      // at the end of the settle phase (no load)
  GripSnapshot before_slip;  // the last step before the slip
  SolverSettings solver;
};

/// The world the rig builds (a stationary tray, finger effort raised to the squeeze if needed).
WorldConfig rig_config(const GripCase& c, const RigOptions& o);

/// The RV-M2 with the finger effort raised to the case's squeeze where the URDF's 15 N is less.
RobotModel rig_robot(const WorldConfig& cfg, const GripCase& c);

/// Runs one case; if log is given, prints a line per snapshot every log_every steps.
GripResult measure_slip(const GripCase& c, const RigOptions& o = {}, std::ostream* log = nullptr,
                        int log_every = 0);

struct LiftOptions {
  double speed_mps = 0.05;  // TCP speed of the lift (the grasp stage's lift_speed_mps)
  double lift_m = 0.05;
  int command_every = 5;  // new IK target every this many physics steps (the camera frame)
  double hold_s = 1.0;    // after the lift
};

struct MotionResult {
  double max_slip_m = 0;  // largest cube displacement relative to the TCP
  double final_slip_m = 0;
  bool dropped = false;            // no finger contact at the end
  double peak_accel_mps2 = 0;      // largest |TCP acceleration| (second difference over one step)
  std::vector<double> accel_mps2;  // |TCP acceleration| at each step of the motion
  GripSnapshot mid;                // half way through
};

/// The TCP's offset from the rig's hand pose at time t [s] since the motion began [m].
using HandPath = std::function<Eigen::Vector3d(double t_s)>;

/// The rig's cube held under gravity (no external load), then the hand moved along path for
/// duration_s, a new IK target every command_every steps (the one due command_every steps later).
MotionResult measure_motion(const GripCase& c, const RigOptions& o, const HandPath& path, double duration_s,
                            int command_every, std::ostream* log = nullptr, int log_every = 0);

/// measure_motion with the grasp stage's lift: straight up at speed_mps, targets every command_every
/// steps, then held.
MotionResult measure_lift(const GripCase& c, const RigOptions& o, const LiftOptions& l,
                          std::ostream* log = nullptr, int log_every = 0);

/// Snapshot of the grip in a world (the cube and both pads).
GripSnapshot snapshot(const World& w, const Eigen::Vector3d& load_dir, double load_n);

std::string describe(const SolverSettings& s);
std::string describe(const GripSnapshot& s);

}  // namespace vsgrasp::sim::test
