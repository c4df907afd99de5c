// The tool's version (CMake's project version) and the source commit the build was made from.
#pragma once

#include <string>

namespace vsgrasp {

/// The project version, e.g. "0.9.0".
std::string tool_version();
/// The short commit of the sources at build time, "-dirty" appended when tracked files differed;
/// "unknown" outside a git checkout.
std::string build_commit();
/// "vsgrasp 0.9.0 (commit 1a2b3c4d5e6f)": what --version prints.
std::string version_line();

}  // namespace vsgrasp
