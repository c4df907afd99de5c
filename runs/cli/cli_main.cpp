// The vsgrasp command line: the subcommands, --version, and the exit codes; errors in user input
// (vsgrasp::UserInputError) exit 2, other failures exit 1, each with one message on stderr.
#include "runs/cli/cli_main.h"

#include <CLI/CLI.hpp>
#include <exception>
#include <iostream>

#include "common/build_info.h"
#include "common/provenance.h"
#include "common/user_input_error.h"
#include "runs/batch/interrupt_notice.h"
#include "runs/cli/bench_command.h"
#include "runs/cli/config_command.h"
#include "runs/cli/critic_command.h"
#include "runs/cli/fig6_command.h"
#include "runs/cli/fig6_episode_command.h"
#include "runs/cli/merge_command.h"
#include "runs/cli/record_command.h"
#include "runs/cli/report_command.h"
#include "runs/cli/run_command.h"
#include "runs/cli/sweep_command.h"
#include "runs/cli/train_command.h"

namespace vsgrasp::runs {

int run_cli(int argc, char** argv, const std::string& program_name) {
  CLI::App app{program_name + ": visual servoing and grasping of a moving cube with a simulated RV-M2"};
  app.require_subcommand(1);
  app.footer(
      "Exit codes: 0 success (also a run whose episodes failed to grasp: see summary.json), 1 runtime "
      "failure (EGL, I/O, a worker died, --video without a working ffmpeg), 2 bad input (a file, key, value "
      "or flag; the message names it "
      "and the fix); a signal gives 128 + its number (130 Ctrl-C, 137 kill -9).");
  app.set_version_flag("--version", version_line(), "print the version and the source commit, then exit");
  remember_command_line(argc, argv);
  install_interrupt_notice();  // SIGINT / SIGTERM say what is kept and how to continue
  add_run_command(app);
  add_train_command(app);
  add_fig6_command(app);
  add_fig6_episode_command(app);
  add_critic_command(app);
  add_config_command(app);
  add_merge_command(app);
  add_sweep_command(app);
  add_bench_command(app);
  add_report_command(app);
  add_record_command(app);
  // CLI11 answers an unknown first word with "A subcommand is required"; name it and the choices instead
  bool known = false;
  std::string names;
  for (CLI::App* c : app.get_subcommands({})) {
    known = known || (argc > 1 && c->check_name(argv[1]));
    names += (names.empty() ? "" : ", ") + c->get_name();
  }
  if (argc > 1 && argv[1][0] != '-' && !known) {
    std::cerr << program_name << ": unknown subcommand '" << argv[1] << "' (one of: " << names << "; "
              << program_name << " --help lists them)\n";
    return 2;
  }
  try {
    app.parse(argc, argv);
  } catch (const CLI::RuntimeError& e) {  // a subcommand's exit status, already explained (report)
    return e.get_exit_code();
  } catch (const CLI::ParseError& e) {
    return app.exit(e) == 0 ? 0 : 2;
  } catch (const UserInputError& e) {  // a bad file, key, value or flag
    std::cerr << program_name << ": " << e.message() << "\n";
    return 2;
  } catch (const std::exception& e) {
    std::cerr << program_name << ": " << e.what() << "\n";
    return 1;
  }
  return 0;
}

}  // namespace vsgrasp::runs
