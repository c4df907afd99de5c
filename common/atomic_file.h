// Writing a file so that no half-written file is ever left under its final name: the bytes go to
// `path`.tmp, are flushed, and the temporary file is renamed onto `path` (atomic on one file system).
#pragma once

#include <filesystem>
#include <string_view>

namespace vsgrasp {

/// Throws std::runtime_error naming the file (and removes the temporary file) when it cannot write.
void write_file_atomically(const std::filesystem::path& path, std::string_view bytes);

}  // namespace vsgrasp
