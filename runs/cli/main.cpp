// vsgrasp: the command-line entry point. Subcommands register themselves; errors in user input
// (vsgrasp::UserInputError) exit 2, other failures exit 1, each with one message on stderr.
#include <CLI/CLI.hpp>
#include <exception>
#include <iostream>

#include "common/provenance.h"
#include "common/user_input_error.h"
#include "runs/cli/config_command.h"
#include "runs/cli/critic_command.h"
#include "runs/cli/fig6_command.h"
#include "runs/cli/merge_command.h"
#include "runs/cli/run_command.h"
#include "runs/cli/sweep_command.h"
#include "runs/cli/train_command.h"

int main(int argc, char** argv) {
  CLI::App app{"vsgrasp: visual servoing and grasping of a moving cube with a simulated RV-M2"};
  app.require_subcommand(1);
  app.footer(
      "Exit codes: 0 success (also a run whose episodes failed to grasp: see summary.json), 1 runtime "
      "failure (EGL, I/O, a worker died, --video without a working ffmpeg), 2 bad input (a file, key, value "
      "or flag; the message names it "
      "and the fix); a signal gives 128 + its number (130 Ctrl-C, 137 kill -9).");
  vsgrasp::remember_command_line(argc, argv);
  vsgrasp::runs::add_run_command(app);
  vsgrasp::runs::add_train_command(app);
  vsgrasp::runs::add_fig6_command(app);
  vsgrasp::runs::add_critic_command(app);
  vsgrasp::runs::add_config_command(app);
  vsgrasp::runs::add_merge_command(app);
  vsgrasp::runs::add_sweep_command(app);
  // CLI11 answers an unknown first word with "A subcommand is required"; name it and the choices instead
  bool known = false;
  std::string names;
  for (CLI::App* c : app.get_subcommands({})) {
    known = known || (argc > 1 && c->check_name(argv[1]));
    names += (names.empty() ? "" : ", ") + c->get_name();
  }
  if (argc > 1 && argv[1][0] != '-' && !known) {
    std::cerr << "vsgrasp: unknown subcommand '" << argv[1] << "' (one of: " << names
              << "; vsgrasp --help lists them)\n";
    return 2;
  }
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    return app.exit(e) == 0 ? 0 : 2;
  } catch (const vsgrasp::UserInputError& e) {  // a bad file, key, value or flag
    std::cerr << "vsgrasp: " << e.message() << "\n";
    return 2;
  } catch (const std::exception& e) {
    std::cerr << "vsgrasp: " << e.what() << "\n";
    return 1;
  }
  return 0;
}
