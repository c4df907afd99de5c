// Writing all of a buffer to a file descriptor (results.jsonl, the worker pipes): write() may write less
// than asked or be interrupted; this loops until done.
#pragma once

#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <stdexcept>
#include <string>
#include <string_view>

#include "common/io_failure.h"

namespace vsgrasp {

/// Throws std::runtime_error "<what>: <strerror>" when the descriptor refuses the bytes.
inline void write_all(int fd, std::string_view bytes, const std::string& what) {
  std::size_t done = 0;
  while (done < bytes.size()) {
    const ssize_t n = ::write(fd, bytes.data() + done, bytes.size() - done);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) throw std::runtime_error(io_failure(what, n < 0 ? errno : ENOSPC));
    done += static_cast<std::size_t>(n);
  }
}

}  // namespace vsgrasp
