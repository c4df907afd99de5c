// The message of a failed file operation: what could not be done to which file, the system's reason
// (errno), and for a full disk or a read-only file system what to do about it, so that "cannot write
// out/r.partial/episode_0003/plot.png" never leaves the user guessing why.
#pragma once

#include <string>

namespace vsgrasp {

/// "<action>: <strerror(error)>", plus "(the disk is full: free space there)" for ENOSPC and EDQUOT or
/// "(the file system is read-only: ...)" for EROFS, "(no permission: ...)" for EACCES and EPERM; error 0 (a
/// library that does not set errno) says only that the reason is unknown.
std::string io_failure(const std::string& action, int error);

/// io_failure(action, errno) as a std::runtime_error.
[[noreturn]] void throw_io_failure(const std::string& action);

}  // namespace vsgrasp
