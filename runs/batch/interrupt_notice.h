// What the command line prints when SIGINT (Ctrl-C) or SIGTERM (a scheduler's kill) ends a run or a
// training: the signal, what is kept and the command that continues it. The handler writes a text made
// beforehand (write(2) only: async-signal-safe), then dies of the same signal, so the exit status stays
// 128 + n and nothing else changes: the workers go with their parent, the folder stays DIR.partial.
#pragma once

#include <string>

namespace vsgrasp::runs {

/// Installs the handler for SIGINT and SIGTERM (the `vsgrasp` program; a library user keeps its own).
void install_interrupt_notice();

/// The text after "vsgrasp: interrupted by SIGINT; " from now on (empty: that line alone).
void set_interrupt_notice(const std::string& text);

}  // namespace vsgrasp::runs
