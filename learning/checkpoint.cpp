#include "learning/checkpoint.h"

#include "common/atomic_file.h"
#include "learning/hex_text.h"

#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <sstream>
#include <stdexcept>
#include <vector>

namespace vsgrasp::learning {
namespace {

using text::hex;
using text::Reader;
using text::write_matrix;
using text::write_vector;

constexpr const char* kMagic = "vsgrasp-firl-checkpoint";
constexpr int kVersion = 1;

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
      << "status " << to_name(kLearnerStatusNames, s.status) << '\n';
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

  try {
    write_file_atomically(path, out.str());
  } catch (const std::runtime_error& e) {
    throw std::runtime_error(std::string("save_checkpoint: ") + e.what());
  }
}

void load_checkpoint(FirlLearner& learner, const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw CheckpointError("load_checkpoint: cannot open " + path + " (check the path)");
  FirlLearnerState s;
  try {  // the reader's errors are the file's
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

    s.step_count = rd.integer("step_count");
    const std::string status = rd.field("status");
    try {
      s.status = from_name(kLearnerStatusNames, status);
    } catch (const std::invalid_argument&) {
      rd.fail("status must be " + names_text(kLearnerStatusNames) + ", got '" + status + "'");
    }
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
    rd.expect_end();
  } catch (const CheckpointError&) {
    throw;
  } catch (const std::runtime_error& e) {
    throw CheckpointError(e.what());
  }
  learner.restore(s);
}

}  // namespace vsgrasp::learning
