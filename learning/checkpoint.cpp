#include "learning/checkpoint.h"

#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <sstream>
#include <stdexcept>
#include <vector>

namespace vsgrasp::learning {
namespace {

constexpr const char* kMagic = "vsgrasp-firl-checkpoint";
constexpr int kVersion = 1;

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

class Reader {
 public:
  Reader(std::istream& in, std::string path) : in_(in), path_(std::move(path)) {}

  [[noreturn]] void fail(const std::string& reason) const {
    throw std::runtime_error(path_ + ":" + std::to_string(line_no_) + ": " + reason);
  }

  std::string next_line() {
    std::string line;
    if (!std::getline(in_, line)) {
      ++line_no_;
      fail("unexpected end of file (truncated checkpoint?)");
    }
    ++line_no_;
    return line;
  }

  // "key value..." → value text (rest of the line)
  std::string field(const std::string& key) {
    const std::string line = next_line();
    const auto space = line.find(' ');
    const std::string got = line.substr(0, space);
    if (got != key) fail("expected '" + key + "', got '" + got + "'");
    return space == std::string::npos ? "" : line.substr(space + 1);
  }

  long long integer(const std::string& key) {
    const std::string text = field(key);
    char* end = nullptr;
    const long long v = std::strtoll(text.c_str(), &end, 10);
    if (text.empty() || *end != '\0') fail("'" + key + "' needs an integer, got '" + text + "'");
    return v;
  }

  double number(const std::string& key) {
    const std::string text = field(key);
    return parse_double(text, key);
  }

  double parse_double(const std::string& text, const std::string& what) {
    char* end = nullptr;
    const double v = std::strtod(text.c_str(), &end);
    if (text.empty() || *end != '\0') fail("'" + what + "' needs a number, got '" + text + "'");
    return v;
  }

  std::vector<double> values(Eigen::Index expected, const std::string& what) {
    const std::string line = next_line();
    std::istringstream s(line);
    std::vector<double> out;
    out.reserve(static_cast<std::size_t>(expected));
    for (std::string token; s >> token;) out.push_back(parse_double(token, what));
    if (static_cast<Eigen::Index>(out.size()) != expected)
      fail(what + ": expected " + std::to_string(expected) + " values, got " + std::to_string(out.size()));
    return out;
  }

  Eigen::MatrixXd matrix(const std::string& key, Eigen::Index rows, Eigen::Index cols) {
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

  Eigen::VectorXd vector(const std::string& key, Eigen::Index size) {
    const long long n = std::strtoll(field(key).c_str(), nullptr, 10);
    if (n != size) fail(key + ": expected " + std::to_string(size) + " values, got " + std::to_string(n));
    const std::vector<double> v = values(size, key);
    return Eigen::Map<const Eigen::VectorXd>(v.data(), size);
  }

 private:
  std::istream& in_;
  std::string path_;
  int line_no_ = 0;
};

}  // namespace

void save_checkpoint(const FirlLearner& learner, const std::string& path) {
  const FirlLearnerState s = learner.state();
  const DrnnConfig& net = learner.drnn().config();
  std::ostringstream out;
  out << kMagic << ' ' << kVersion << '\n'
      << "rule " << to_string(learner.config().rule) << '\n'
      << "activation " << to_string(net.activation) << '\n'
      << "input_coupling " << to_string(net.input_coupling) << '\n'
      << "n_units " << net.n_units << '\n'
      << "n_inputs " << net.n_inputs << '\n'
      << "n_outputs " << net.n_outputs << '\n'
      << "step_count " << s.step_count << '\n'
      << "status " << (s.status == LearnerStatus::kOk ? "ok" : "diverged") << '\n';
  std::string reason = s.divergence_reason;
  for (char& c : reason)
    if (c == '\n' || c == '\r') c = ' ';
  out << "divergence_reason " << reason << '\n'
      << "has_previous_action " << (s.has_previous_action ? 1 : 0) << '\n'
      << "positive_sum " << hex(s.positive_sum) << '\n'
      << "negative_sum " << hex(s.negative_sum) << '\n'
      << "baseline " << hex(s.baseline) << '\n'
      << "last_sigma " << hex(s.last_sigma) << '\n';
  write_matrix(out, "weights", s.weights);
  write_vector(out, "y", s.y);
  write_vector(out, "mu", s.mu);
  write_vector(out, "h", s.h);
  write_matrix(out, "sensitivities", s.sensitivities);
  out << "end\n";

  const std::string tmp = path + ".tmp";
  {
    std::ofstream file(tmp, std::ios::binary | std::ios::trunc);
    file << out.str();
    file.flush();
    if (!file) {
      std::remove(tmp.c_str());
      throw std::runtime_error("save_checkpoint: cannot write " + tmp +
                               " (check the folder exists and is writable)");
    }
  }
  if (std::rename(tmp.c_str(), path.c_str()) != 0) {
    std::remove(tmp.c_str());
    throw std::runtime_error("save_checkpoint: cannot rename " + tmp + " to " + path);
  }
}

void load_checkpoint(FirlLearner& learner, const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw std::runtime_error("load_checkpoint: cannot open " + path + " (check the path)");
  Reader rd(in, path);
  const DrnnConfig& net = learner.drnn().config();
  auto expect_text = [&](const std::string& key, const std::string& want) {
    const std::string got = rd.field(key);
    if (got != want) rd.fail(key + " '" + got + "' does not match the learner's '" + want + "'");
  };
  auto expect_int = [&](const std::string& key, long long want) {
    const long long got = rd.integer(key);
    if (got != want)
      rd.fail(key + " " + std::to_string(got) + " does not match the learner's " + std::to_string(want));
  };
  const std::string magic = rd.field(kMagic);
  if (magic != std::to_string(kVersion))
    rd.fail("unsupported checkpoint version '" + magic + "', expected 1");
  expect_text("rule", to_string(learner.config().rule));
  expect_text("activation", to_string(net.activation));
  expect_text("input_coupling", to_string(net.input_coupling));
  expect_int("n_units", net.n_units);
  expect_int("n_inputs", net.n_inputs);
  expect_int("n_outputs", net.n_outputs);

  FirlLearnerState s;
  s.step_count = rd.integer("step_count");
  const std::string status = rd.field("status");
  if (status != "ok" && status != "diverged") rd.fail("status must be ok or diverged, got '" + status + "'");
  s.status = status == "ok" ? LearnerStatus::kOk : LearnerStatus::kDiverged;
  s.divergence_reason = rd.field("divergence_reason");
  s.has_previous_action = rd.integer("has_previous_action") != 0;
  s.positive_sum = rd.number("positive_sum");
  s.negative_sum = rd.number("negative_sum");
  s.baseline = rd.number("baseline");
  s.last_sigma = rd.number("last_sigma");
  const Eigen::Index n = net.n_units, q = learner.drnn().n_columns();
  s.weights = rd.matrix("weights", n, q);
  s.y = rd.vector("y", n);
  s.mu = rd.vector("mu", n);
  s.h = rd.vector("h", n);
  s.sensitivities = rd.matrix("sensitivities", n, n * q);
  rd.field("end");
  learner.restore(s);
}

}  // namespace vsgrasp::learning
