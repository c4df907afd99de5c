// The vsgrasp command line as a function, so that a program with its own controllers (registered with
// register_controller_kind before the call) offers the same subcommands, flags, outputs and exit codes.
#pragma once

#include <string>

namespace vsgrasp::runs {

/// Parses argv and runs the subcommand; returns the exit code (0 success, 1 runtime failure, 2 bad input).
int run_cli(int argc, char** argv, const std::string& program_name = "vsgrasp");

}  // namespace vsgrasp::runs
