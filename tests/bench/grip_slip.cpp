// grip_slip: the grip rig (sim/test/grip_rig.h) on the grid F_n x mu x mass; prints the load at slip
// against Coulomb's 2 mu F_n. `grip_slip --log F_n mu mass` prints the contact and drive forces of one
// case every 48 steps of the ramp, and the solver settings.
#include <cstdlib>
#include <cstring>
#include <iostream>

#include "sim/test/grip_rig.h"

using vsgrasp::sim::test::describe;
using vsgrasp::sim::test::GripCase;
using vsgrasp::sim::test::measure_slip;

namespace {
vsgrasp::sim::test::RigOptions options() {
  vsgrasp::sim::test::RigOptions o;
  o.tweak = [](vsgrasp::sim::WorldConfig& c) {
    if (const char* k = std::getenv("PAD_K")) c.gripper.pad_contact_stiffness = std::atof(k);
    if (const char* d = std::getenv("PAD_C")) c.gripper.pad_contact_damping = std::atof(d);
    if (const char* n = std::getenv("ITER")) c.physics.solver_iterations = std::atoi(n);
  };
  return o;
}
}  // namespace

int main(int argc, char** argv) {
  if (argc == 5 && std::strcmp(argv[1], "--log") == 0) {
    const GripCase c{std::atof(argv[2]), std::atof(argv[3]), std::atof(argv[4])};
    const auto r = measure_slip(c, options(), &std::cout, 48);
    std::cout << "solver: " << describe(r.solver) << "\nslip load " << r.slip_load_n << " N, 2 mu F_n "
              << r.coulomb_n << " N, ratio " << r.ratio << (r.slipped ? "" : " (no slip)") << "\n";
    return 0;
  }
  if (argc == 5 && std::strcmp(argv[1], "--lift") == 0) {
    const GripCase c{std::atof(argv[2]), std::atof(argv[3]), std::atof(argv[4])};
    vsgrasp::sim::test::LiftOptions lo;
    if (std::getenv("COMMAND_EVERY")) lo.command_every = std::atoi(std::getenv("COMMAND_EVERY"));
    const auto r = vsgrasp::sim::test::measure_lift(
        c, options(), lo, &std::cout, std::getenv("EVERY") ? std::atoi(std::getenv("EVERY")) : 12);
    std::cout << "max slip " << r.max_slip_m * 1000 << " mm, final " << r.final_slip_m * 1000 << " mm"
              << (r.dropped ? ", dropped" : "") << "\n";
    return 0;
  }
  if (argc == 2 && std::strcmp(argv[1], "--lift-grid") == 0) {
    vsgrasp::sim::test::LiftOptions lo;
    if (std::getenv("COMMAND_EVERY")) lo.command_every = std::atoi(std::getenv("COMMAND_EVERY"));
    std::cout << "F_n[N] mu mass[kg] m*g/(2muF_n) max_slip[mm] peak_accel[m/s2] dropped\n";
    for (double fn : {5.0, 15.0, 30.0})
      for (double mu : {0.5, 1.0, 2.0})
        for (double m : {0.1, 0.5, 1.0, 2.0}) {
          const auto r = vsgrasp::sim::test::measure_lift({fn, mu, m}, options(), lo);
          std::cout << fn << " " << mu << " " << m << " " << m * 9.81 / (2 * mu * fn) << " "
                    << r.max_slip_m * 1000 << " " << r.peak_accel_mps2 << (r.dropped ? " dropped" : "")
                    << "\n";
        }
    return 0;
  }
  std::cout << "F_n[N] mu  mass[kg]  slip_load[N]  2muF_n[N]  ratio\n";
  for (double fn : {5.0, 15.0, 30.0})
    for (double mu : {0.5, 1.0, 2.0})
      for (double m : {0.1, 0.5, 1.0, 2.0}) {
        const auto r = measure_slip({fn, mu, m}, options());
        std::cout << fn << " " << mu << " " << m << " " << r.slip_load_n << " " << r.coulomb_n << " "
                  << r.ratio << (r.slipped ? "" : " no-slip") << (r.diverged ? " diverged" : "") << "\n";
      }
  return 0;
}
