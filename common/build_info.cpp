#include "common/build_info.h"

namespace vsgrasp {

extern const char kBuildCommit[];  // build/generated/build_commit.cpp

std::string tool_version() { return VSGRASP_VERSION; }
std::string build_commit() { return kBuildCommit; }
std::string version_line() { return "vsgrasp " + tool_version() + " (commit " + build_commit() + ")"; }

}  // namespace vsgrasp
