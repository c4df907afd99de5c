// A small CSV writer with a fixed header; numbers in shortest round-trip form (std::to_chars), so the
// same values always give the same bytes.
#pragma once

#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

namespace vsgrasp::runs {

class CsvWriter {
 public:
  /// Opens `path` for writing and writes the header. Throws std::runtime_error (io_failure.h) if it cannot;
  /// so do end_row() and close() when the file cannot take the row.
  CsvWriter(const std::filesystem::path& path, std::vector<std::string> columns);

  CsvWriter& add(double value);
  CsvWriter& add(long long value);
  CsvWriter& add(const std::string& text);  // must not contain commas or newlines
  /// Ends the row; throws std::logic_error if it does not have one value per column.
  void end_row();
  /// Writes what is buffered and closes the file; throws std::runtime_error (io_failure.h) if the file
  /// could not take all of it. Rows after close() are an error.
  void close();

  std::size_t columns() const { return columns_.size(); }

 private:
  std::filesystem::path path_;
  std::ofstream out_;
  std::vector<std::string> columns_;
  std::string row_;
  std::size_t in_row_ = 0;
};

}  // namespace vsgrasp::runs
