#include "common/io_failure.h"

#include <cerrno>
#include <cstring>
#include <stdexcept>

namespace vsgrasp {

std::string io_failure(const std::string& action, int error) {
  if (error == 0) return action + " (no reason given by the system; is the disk full or read-only?)";
  std::string text = action + ": " + std::strerror(error);
  if (error == ENOSPC || error == EDQUOT) text += " (the disk is full: free space on it)";
  if (error == EROFS) text += " (the file system is read-only: remount it writable or write elsewhere)";
  if (error == EACCES || error == EPERM)
    text += " (no permission: make the folder writable or write elsewhere)";
  return text;
}

void throw_io_failure(const std::string& action) { throw std::runtime_error(io_failure(action, errno)); }

}  // namespace vsgrasp
