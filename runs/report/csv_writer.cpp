#include "runs/report/csv_writer.h"

#include <cerrno>
#include <charconv>
#include <stdexcept>

#include "common/io_failure.h"

namespace vsgrasp::runs {

CsvWriter::CsvWriter(const std::filesystem::path& path, std::vector<std::string> columns)
    : path_(path), columns_(std::move(columns)) {
  errno = 0;
  out_.open(path, std::ios::binary | std::ios::trunc);
  if (!out_) throw_io_failure("cannot create " + path.string());
  std::string header;
  for (const auto& c : columns_) header += (header.empty() ? "" : ",") + c;
  out_ << header << "\n";
}

CsvWriter& CsvWriter::add(double value) {
  char buffer[32];
  const auto result = std::to_chars(buffer, buffer + sizeof buffer, value);
  return add(std::string(buffer, result.ptr));
}

CsvWriter& CsvWriter::add(long long value) { return add(std::to_string(value)); }

CsvWriter& CsvWriter::add(const std::string& text) {
  if (in_row_++) row_ += ',';
  row_ += text;
  return *this;
}

void CsvWriter::end_row() {
  if (in_row_ != columns_.size()) {
    throw std::logic_error("CSV row has " + std::to_string(in_row_) + " values, expected " +
                           std::to_string(columns_.size()));
  }
  errno = 0;
  out_ << row_ << '\n';
  if (!out_) throw_io_failure("cannot write " + path_.string());
  row_.clear();
  in_row_ = 0;
}

void CsvWriter::close() {
  if (!out_.is_open()) return;
  errno = 0;
  out_.close();
  if (!out_) throw_io_failure("cannot write " + path_.string());
}

}  // namespace vsgrasp::runs
