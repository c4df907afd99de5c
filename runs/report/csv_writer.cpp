#include "runs/report/csv_writer.h"

#include <charconv>
#include <stdexcept>

namespace vsgrasp::runs {

CsvWriter::CsvWriter(const std::filesystem::path& path, std::vector<std::string> columns)
    : out_(path, std::ios::binary | std::ios::trunc), columns_(std::move(columns)) {
  if (!out_) throw std::runtime_error("cannot write " + path.string());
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
  out_ << row_ << '\n';
  row_.clear();
  in_row_ = 0;
}

}  // namespace vsgrasp::runs
