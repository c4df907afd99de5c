// Where a result came from: the command line, the source commit (and whether the tree was dirty) and a
// hash of an input file, for the provenance files beside shipped weights and in training summaries.
#pragma once

#include <filesystem>
#include <string>
#include <string_view>

namespace vsgrasp {

/// The program's arguments joined with spaces (as given).
std::string command_line(int argc, const char* const* argv);
/// Remembers argv for later command_line() calls from subcommands.
void remember_command_line(int argc, const char* const* argv);
const std::string& remembered_command_line();

/// `git rev-parse HEAD` of the source tree (VSGRASP_SOURCE_DIR), with "-dirty" when `git status
/// --porcelain` lists changes to tracked files (outside `exclude`, a path relative to the source tree, when
/// given); "unknown" when git or the repository is not there.
std::string source_commit(const std::string& exclude = "");

/// FNV-1a 64-bit hash of some bytes, as 16 hex digits.
std::string text_hash(std::string_view bytes);
/// FNV-1a 64-bit hash of a file's bytes, as 16 hex digits ("" for an empty path).
std::string file_hash(const std::filesystem::path& path);

}  // namespace vsgrasp
