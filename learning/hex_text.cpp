#include "learning/hex_text.h"

#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <sstream>
#include <stdexcept>

namespace vsgrasp::learning::text {
namespace {

/// `text` fit for a message: non-printable bytes as '?', at most 40 characters (a binary file's bytes
/// would otherwise reach the terminal).
std::string shown(const std::string& text) {
  std::string out;
  for (const char c : text.substr(0, 40)) out += (c >= 32 && c < 127) ? c : '?';
  return text.size() > 40 ? out + "..." : out;
}

}  // namespace

std::string hex(double v) {
  char buf[64];
  std::snprintf(buf, sizeof(buf), "%a", v);
  return buf;
}

void write_matrix(std::ostream& out, const char* name, const Eigen::MatrixXd& m) {
  out << name << ' ' << m.rows() << ' ' << m.cols() << '\n';
  for (Eigen::Index i = 0; i < m.rows(); ++i) {
    for (Eigen::Index j = 0; j < m.cols(); ++j) out << (j ? " " : "") << hex(m(i, j));
    out << '\n';
  }
}

void write_vector(std::ostream& out, const char* name, const Eigen::VectorXd& v) {
  out << name << ' ' << v.size() << '\n';
  for (Eigen::Index i = 0; i < v.size(); ++i) out << (i ? " " : "") << hex(v(i));
  out << '\n';
}

void Reader::fail(const std::string& reason) const {
  throw std::runtime_error(path_ + ":" + std::to_string(line_no_) + ": " + reason);
}

std::string Reader::next_line() {
  std::string line;
  if (!std::getline(in_, line)) {
    ++line_no_;
    fail("unexpected end of file (truncated checkpoint?)");
  }
  ++line_no_;
  return line;
}

void Reader::expect_end() {
  for (std::string line; std::getline(in_, line);) {
    ++line_no_;
    if (line.find_first_not_of(" \t\r") != std::string::npos)
      fail("unexpected text after the end: '" + shown(line) + "' (a damaged or concatenated file?)");
  }
}

std::string Reader::field(const std::string& key) {
  const std::string line = next_line();
  const auto space = line.find(' ');
  const std::string got = line.substr(0, space);
  if (got != key) fail("expected '" + key + "', got '" + shown(got) + "'");
  return space == std::string::npos ? "" : line.substr(space + 1);
}

long long Reader::integer(const std::string& key) {
  const std::string text = field(key);
  char* end = nullptr;
  const long long v = std::strtoll(text.c_str(), &end, 10);
  if (text.empty() || *end != '\0') fail("'" + key + "' needs an integer, got '" + shown(text) + "'");
  return v;
}

double Reader::number(const std::string& key) {
  const std::string text = field(key);
  return parse_double(text, key);
}

double Reader::parse_double(const std::string& text, const std::string& what) {
  char* end = nullptr;
  const double v = std::strtod(text.c_str(), &end);
  if (text.empty() || *end != '\0') fail("'" + what + "' needs a number, got '" + shown(text) + "'");
  return v;
}

std::vector<double> Reader::values(Eigen::Index expected, const std::string& what) {
  const std::string line = next_line();
  std::istringstream s(line);
  std::vector<double> out;
  out.reserve(static_cast<std::size_t>(expected));
  for (std::string token; s >> token;) out.push_back(parse_double(token, what));
  if (static_cast<Eigen::Index>(out.size()) != expected)
    fail(what + ": expected " + std::to_string(expected) + " values, got " + std::to_string(out.size()));
  return out;
}

Eigen::MatrixXd Reader::matrix(const std::string& key, Eigen::Index rows, Eigen::Index cols) {
  std::istringstream s(field(key));
  Eigen::Index r = -1, c = -1;
  s >> r >> c;
  if (r != rows || c != cols) {
    fail(key + ": expected " + std::to_string(rows) + "x" + std::to_string(cols) + ", got " +
         std::to_string(r) + "x" + std::to_string(c));
  }
  Eigen::MatrixXd m(rows, cols);
  for (Eigen::Index i = 0; i < rows; ++i) {
    const std::vector<double> row = values(cols, key);
    for (Eigen::Index j = 0; j < cols; ++j) m(i, j) = row[static_cast<std::size_t>(j)];
  }
  return m;
}

Eigen::VectorXd Reader::vector(const std::string& key, Eigen::Index size) {
  const long long n = std::strtoll(field(key).c_str(), nullptr, 10);
  if (n != size) fail(key + ": expected " + std::to_string(size) + " values, got " + std::to_string(n));
  const std::vector<double> v = values(size, key);
  return Eigen::Map<const Eigen::VectorXd>(v.data(), size);
}

}  // namespace vsgrasp::learning::text
