#include "learning/weights_file.h"

#include <cmath>
#include <fstream>
#include <sstream>

#include "common/atomic_file.h"
#include "learning/hex_text.h"

namespace vsgrasp::learning {
namespace {

constexpr const char* kMagic = "vsgrasp-firl-weights";
constexpr int kVersion = 2;
constexpr int kOldestVersion = 1;  // no adapter block

void read_adapter(text::Reader& rd, std::map<std::string, double>& adapter) {
  const long long count = rd.integer("adapter");
  if (count < 0 || count > 100) rd.fail("adapter " + std::to_string(count) + " out of range 0..100");
  for (long long i = 0; i < count; ++i) {
    const std::string line = rd.next_line();
    const auto space = line.find(' ');
    const std::string name = line.substr(0, space);
    if (space == std::string::npos || name.empty()) rd.fail("adapter setting: expected '<name> <number>'");
    const double value = rd.parse_double(line.substr(space + 1), name);
    if (!std::isfinite(value)) rd.fail("adapter setting " + name + " is not finite");
    if (!adapter.emplace(name, value).second) rd.fail("adapter setting " + name + " given twice");
  }
}

}  // namespace

bool NetShape::operator==(const NetShape& o) const {
  return rule == o.rule && net.activation == o.net.activation && net.input_coupling == o.net.input_coupling &&
         net.n_units == o.net.n_units && net.n_inputs == o.net.n_inputs && net.n_outputs == o.net.n_outputs;
}

std::string describe(const NetShape& s) {
  std::ostringstream o;
  o << "rule " << to_string(s.rule) << ", " << to_string(s.net.activation) << ", "
    << to_string(s.net.input_coupling) << " inputs, " << s.net.n_units << " units, " << s.net.n_inputs
    << " inputs, " << s.net.n_outputs << " outputs";
  return o.str();
}

NetShape shape_of(const FirlLearner& learner) { return {learner.config().rule, learner.drnn().config()}; }

FirlWeights weights_of(const FirlLearner& learner) {
  const FirlLearnerState s = learner.state();
  FirlWeights w;
  w.shape = shape_of(learner);
  w.step_count = s.step_count;
  w.baseline = s.baseline;
  w.weights = s.weights;
  return w;
}

void save_weights(const FirlWeights& w, const std::string& path) {
  std::ostringstream out;
  out << kMagic << ' ' << kVersion << '\n'
      << "rule " << to_string(w.shape.rule) << '\n'
      << "activation " << to_string(w.shape.net.activation) << '\n'
      << "input_coupling " << to_string(w.shape.net.input_coupling) << '\n'
      << "n_units " << w.shape.net.n_units << '\n'
      << "n_inputs " << w.shape.net.n_inputs << '\n'
      << "n_outputs " << w.shape.net.n_outputs << '\n'
      << "step_count " << w.step_count << '\n'
      << "baseline " << text::hex(w.baseline) << '\n'
      << "adapter " << w.adapter.size() << '\n';
  for (const auto& [name, value] : w.adapter) out << name << ' ' << text::hex(value) << '\n';
  text::write_matrix(out, "weights", w.weights);
  out << "end\n";
  try {
    write_file_atomically(path, out.str());
  } catch (const std::runtime_error& e) {
    throw WeightsFileError(std::string("save_weights: ") + e.what());
  }
}

FirlWeights load_weights(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw WeightsFileError("weights file " + path + ": cannot open it (check the path)");
  text::Reader rd(in, path);
  try {
    const std::string version = rd.field(kMagic);
    int v = 0;
    for (int known = kOldestVersion; known <= kVersion; ++known)
      if (version == std::to_string(known)) v = known;
    if (v == 0)
      rd.fail("unsupported weights file version '" + version + "', expected " +
              std::to_string(kOldestVersion) + ".." + std::to_string(kVersion) +
              " (written by a newer vsgrasp?)");
    FirlWeights w;
    try {
      w.shape.rule = learning_rule_from_string(rd.field("rule"));
      w.shape.net.activation = activation_from_string(rd.field("activation"));
      w.shape.net.input_coupling = input_coupling_from_string(rd.field("input_coupling"));
    } catch (const std::invalid_argument& e) {
      rd.fail(e.what());
    }
    const auto count = [&](const char* key, long long lo, long long hi) {
      const long long v = rd.integer(key);
      if (v < lo || v > hi)
        rd.fail(std::string(key) + " " + std::to_string(v) + " out of range " + std::to_string(lo) + ".." +
                std::to_string(hi));
      return static_cast<int>(v);
    };
    w.shape.net.n_units = count("n_units", 1, 1000);
    w.shape.net.n_inputs = count("n_inputs", 0, 1000);
    w.shape.net.n_outputs = count("n_outputs", 1, w.shape.net.n_units);
    w.step_count = rd.integer("step_count");
    w.baseline = rd.number("baseline");
    if (v >= 2) read_adapter(rd, w.adapter);
    const int n = w.shape.net.n_units;
    const int q = w.shape.net.input_coupling == InputCoupling::kWeighted ? n + w.shape.net.n_inputs : n;
    w.weights = rd.matrix("weights", n, q);
    if (!w.weights.allFinite() || !std::isfinite(w.baseline)) rd.fail("non-finite weight or baseline");
    rd.field("end");
    rd.expect_end();
    return w;
  } catch (const WeightsFileError&) {
    throw;
  } catch (const std::runtime_error& e) {
    throw WeightsFileError(std::string("weights file ") + e.what());
  }
}

void apply_weights(const FirlWeights& w, FirlLearner& learner, const std::string& source) {
  const NetShape mine = shape_of(learner);
  if (!(w.shape == mine)) {
    throw WeightsFileError("weights file " + source + " holds a net of " + describe(w.shape) +
                           "; this controller is configured for " + describe(mine) +
                           " (train weights for it with `vsgrasp train`, or set controller.firl to match)");
  }
  learner.begin_episode();
  FirlLearnerState s = learner.state();
  s.weights = w.weights;
  s.baseline = w.baseline;
  s.step_count = w.step_count;
  s.status = LearnerStatus::kOk;
  s.divergence_reason.clear();
  learner.restore(s);
}

}  // namespace vsgrasp::learning
