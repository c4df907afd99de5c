// vsgrasp: the command-line entry point. Subcommands register themselves; errors in user input exit 2,
// other failures exit 1, each with one message on stderr.
#include <CLI/CLI.hpp>
#include <exception>
#include <iostream>

#include "control/arm_types.h"
#include "learning/fuzzy_critic.h"
#include "runs/provenance.h"
#include "runs/run_command.h"
#include "runs/scenario_error.h"
#include "runs/train_command.h"
#include "sim/urdf_model.h"

#if __has_include("runs/critic_command.h")
#include "runs/critic_command.h"
#define VSGRASP_HAS_CRITIC 1
#endif

int main(int argc, char** argv) {
  CLI::App app{"vsgrasp: visual servoing and grasping of a moving cube with a simulated RV-M2"};
  app.require_subcommand(1);
  vsgrasp::runs::remember_command_line(argc, argv);
  vsgrasp::runs::add_run_command(app);
  vsgrasp::runs::add_train_command(app);
#ifdef VSGRASP_HAS_CRITIC
  vsgrasp::runs::add_critic_command(app);
#endif
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    return app.exit(e) == 0 ? 0 : 2;
  } catch (const vsgrasp::sim::UrdfError& e) {  // a bad --urdf is bad user input too
    std::cerr << "vsgrasp: " << e.what() << "\n";
    return 2;
  } catch (const vsgrasp::control::KinematicsError& e) {
    std::cerr << "vsgrasp: " << e.what() << "\n";
    return 2;
  } catch (const vsgrasp::learning::FllError& e) {  // a bad --rules file
    std::cerr << "vsgrasp: " << e.what() << "\n";
    return 2;
  } catch (const vsgrasp::runs::ScenarioError& e) {
    std::cerr << "vsgrasp: " << e.what() << "\n";
    return 2;
  } catch (const std::exception& e) {
    std::cerr << "vsgrasp: " << e.what() << "\n";
    return 1;
  }
  return 0;
}
