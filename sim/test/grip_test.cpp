// The parallel grip against Coulomb friction, on the grip rig (sim/test/grip_rig.h): the hand frozen in
// free space or moved along a path, the cube squeezed by F_n per jaw. A rigid two-finger grip holds a
// load L while L <= 2 mu F_n; every assertion is on the ratio L / (2 mu F_n), not on chosen outcomes.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <vector>

#include "sim/test/grip_rig.h"

namespace vsgrasp::sim::test {
namespace {

constexpr double kG = 9.81;
const double kSqueezes[] = {5.0, 15.0, 30.0};  // F_n per jaw [N]
const double kMus[] = {0.5, 1.0, 2.0};
const double kMasses[] = {0.1, 0.5, 1.0, 2.0};  // [kg]

// the grasp stage's lift (control/grasp_stage.h defaults): 50 mm at 50 mm/s, a new target every camera
// frame (5 physics steps). Its start asks the cube to reach the lift speed within one frame:
// a_lift = v / T_frame = 2.4 m/s^2.
constexpr double kLiftSpeed = 0.05, kFrameS = 5.0 / 240.0;
constexpr double kLiftAccel = kLiftSpeed / kFrameS;

// Slip load (a vertical pull ramped until the cube moved 1 mm relative to the TCP) over 2 mu F_n, on the
// grid F_n x mu x mass; and each jaw pressing with its commanded F_n.
TEST(Grip, SlipLoadMatchesCoulombOnTheGrid) {
  std::printf("F_n[N]  mu   mass[kg]  slip load[N]  2 mu F_n[N]  ratio  pad N left/right [N]\n");
  for (double fn : kSqueezes)
    for (double mu : kMus)
      for (double m : kMasses) {
        const GripResult r = measure_slip({fn, mu, m});
        std::printf("%5.0f  %4.1f  %7.1f  %12.2f  %11.1f  %5.3f  %.2f / %.2f\n", fn, mu, m, r.slip_load_n,
                    r.coulomb_n, r.ratio, r.settled.pad_normal_n[0], r.settled.pad_normal_n[1]);
        SCOPED_TRACE(testing::Message() << "F_n " << fn << " N, mu " << mu << ", mass " << m << " kg");
        EXPECT_FALSE(r.diverged);
        EXPECT_TRUE(r.slipped);
        EXPECT_GE(r.ratio, 0.85);
        EXPECT_LE(r.ratio, 1.15);
        for (int f = 0; f < 2; ++f) EXPECT_NEAR(r.settled.pad_normal_n[f] / fn, 1.0, 0.05) << "jaw " << f;
      }
}

// The grasp stage's lift: where m (g + a_lift) <= 0.85 x 2 mu F_n the cube stays within 1 mm of the TCP;
// where m g >= 1.15 x 2 mu F_n (Coulomb cannot even carry the weight) it falls out.
TEST(Grip, LiftAtTheGraspStageSpeedHoldsWhereCoulombAllows) {
  LiftOptions lift;
  lift.speed_mps = kLiftSpeed;
  lift.hold_s = 0.5;
  int held = 0, dropped = 0;
  for (double fn : kSqueezes)
    for (double mu : kMus)
      for (double m : kMasses) {
        const double capacity = 2 * mu * fn;
        const double need_lift = m * (kG + kLiftAccel) / capacity, need_weight = m * kG / capacity;
        if (need_lift > 0.85 && need_weight < 1.15) continue;  // near the limit: no claim
        const MotionResult r = measure_lift({fn, mu, m}, {}, lift);
        SCOPED_TRACE(testing::Message() << "F_n " << fn << " N, mu " << mu << ", mass " << m
                                        << " kg, m (g + a) / (2 mu F_n) " << need_lift);
        if (need_lift <= 0.85) {
          EXPECT_LT(r.max_slip_m, 0.001);
          EXPECT_FALSE(r.dropped);
          ++held;
        } else {
          EXPECT_GT(r.max_slip_m, 0.02);
          ++dropped;
        }
      }
  std::printf("lift: %d cases held as Coulomb says, %d dropped as it says\n", held, dropped);
  EXPECT_GE(held, 20);
  EXPECT_GE(dropped, 4);
}

// The TCP's acceleration during the lift: smooth between camera frames (no pulse at each new target);
// the jolts are the start and the stop, one step each.
TEST(Grip, LiftIsSmoothBetweenCameraFrames) {
  LiftOptions lift;
  lift.speed_mps = kLiftSpeed;
  const MotionResult r = measure_lift({15, 1, 1.0}, {}, lift);
  const int frames = static_cast<int>(std::lround(lift.lift_m / kLiftSpeed / kFrameS));
  double cruise = 0;  // from the second frame to the one before the top
  for (int i = 2 * lift.command_every; i < (frames - 1) * lift.command_every; ++i)
    cruise = std::max(cruise, r.accel_mps2[static_cast<size_t>(i)]);
  std::printf(
      "lift: peak TCP acceleration %.2f m/s^2 at the start/stop, %.3f m/s^2 between; cube slip %.4f mm\n",
      r.peak_accel_mps2, cruise, r.max_slip_m * 1000);
  EXPECT_LT(cruise, 0.5);
  EXPECT_LT(r.max_slip_m, 0.001);
}

// A held cube shaken along the pads (world x, tangential) at 1 Hz: the friction cone must carry
// m sqrt(g^2 + a^2). Below 0.8 of 2 mu F_n it holds within 1 mm; above 1.2 the cube slides.
TEST(Grip, HeldCubeUnderLateralShake) {
  struct Shake {
    double amplitude_m, freq_hz;
  };
  // x = A (1 - cos wt): starts at rest; peak acceleration A w^2 = 0.8, 3.9 and 15.8 m/s^2 at peak speeds
  // A w of 0.06-0.13 m/s, which the arm follows within its Table 1 speeds
  const Shake shakes[] = {{0.005, 2.0}, {0.004, 5.0}, {0.001, 20.0}};
  int held = 0, slid = 0;
  for (double fn : {5.0, 15.0})
    for (double m : {0.5, 1.0, 2.0})
      for (const Shake& s : shakes) {
        const double w = 2 * M_PI * s.freq_hz, a = s.amplitude_m * w * w;
        const double need = m * std::hypot(kG, a) / (2 * 1.0 * fn);
        if (need > 0.8 && need < 1.2) continue;  // near the limit: no claim
        const HandPath path = [&](double t) {
          return Eigen::Vector3d(s.amplitude_m * (1 - std::cos(w * t)), 0, 0);
        };
        const MotionResult r = measure_motion({fn, 1.0, m}, {}, path, 1.0, 1);
        std::printf(
            "shake %2.0f mm at %2.0f Hz (%4.1f m/s^2, TCP peak %4.1f), F_n %2.0f N, %.1f kg: "
            "m |g + a| / (2 mu F_n) %.2f, slip %.3f mm\n",
            s.amplitude_m * 1000, s.freq_hz, a, r.peak_accel_mps2, fn, m, need, r.max_slip_m * 1000);
        SCOPED_TRACE(testing::Message()
                     << "F_n " << fn << " N, " << m << " kg, shake " << a << " m/s^2, need " << need);
        if (need <= 0.8) {
          EXPECT_LT(r.max_slip_m, 0.001);
          ++held;
        } else {
          EXPECT_GT(r.max_slip_m, 0.002);
          ++slid;
        }
      }
  EXPECT_GE(held, 8);
  EXPECT_GE(slid, 3);
}

// The cube rides the moving tray: after 3 s at 10-100 mm/s it is where the tray carried it (no creep).
TEST(Grip, CubeRidesTheMovingTrayWithoutCreep) {
  for (double v : {0.01, 0.05, 0.1}) {
    WorldConfig cfg;
    cfg.tray.motion = TrayMotion::line({0.45, -0.15}, {0, 1}, v);
    World w(cfg);
    const Eigen::Vector3d start = w.cube_pose().translation() - w.tray_pose().translation();
    double worst = 0;
    for (int i = 0; i < 720; ++i) {
      w.step();
      worst = std::max(worst, (w.cube_pose().translation() - w.tray_pose().translation() - start).norm());
    }
    std::printf("tray %.0f mm/s for 3 s: cube creep %.3g mm\n", v * 1000, worst * 1000);
    EXPECT_LT(worst, 1e-5) << "tray at " << v << " m/s";
  }
}

}  // namespace
}  // namespace vsgrasp::sim::test
