// The vsgrasp command line as a function, so that a program with its own controllers (registered through
// runs/api/user_controllers.h before the call) offers the same subcommands, flags, outputs and exit codes.
// The one header of runs/cli for programs outside the tree (`#include <vsgrasp/runs/cli/cli_main.h>`).
#pragma once

#include <string>

namespace vsgrasp::runs {

/// Parses argv and runs the subcommand; returns the exit code (0 success, 1 runtime failure, 2 bad input).
int run_cli(int argc, char** argv, const std::string& program_name = "vsgrasp");

}  // namespace vsgrasp::runs

namespace vsgrasp {
using runs::run_cli;
}
