#pragma once
/// \file
/// The line-oriented text format shared by checkpoint.h and weights_file.h: "key value" lines, numbers as
/// C99 hexadecimal floats ("%a", bit-exact through strtod), matrices as a "name rows cols" line followed by
/// one line per row. Reader errors are std::runtime_error "<path>:<line>: <reason>".
#include <Eigen/Dense>
#include <istream>
#include <ostream>
#include <string>
#include <vector>

namespace vsgrasp::learning::text {

std::string hex(double v);
void write_matrix(std::ostream& out, const char* name, const Eigen::MatrixXd& m);
void write_vector(std::ostream& out, const char* name, const Eigen::VectorXd& v);

class Reader {
 public:
  Reader(std::istream& in, std::string path) : in_(in), path_(std::move(path)) {}
  [[noreturn]] void fail(const std::string& reason) const;
  std::string next_line();
  /// Fails unless only blank lines are left.
  void expect_end();
  /// "key value..." -> the value text (rest of the line); fails unless the line starts with `key`.
  std::string field(const std::string& key);
  long long integer(const std::string& key);
  double number(const std::string& key);
  double parse_double(const std::string& text, const std::string& what);
  std::vector<double> values(Eigen::Index expected, const std::string& what);
  Eigen::MatrixXd matrix(const std::string& key, Eigen::Index rows, Eigen::Index cols);
  Eigen::VectorXd vector(const std::string& key, Eigen::Index size);

 private:
  std::istream& in_;
  std::string path_;
  int line_no_ = 0;
};

}  // namespace vsgrasp::learning::text
