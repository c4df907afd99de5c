#include "learning/fuzzy_critic.h"

#include "common/atomic_file.h"

#include <fl/Headers.h>

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <sstream>
#include <utility>

namespace vsgrasp::learning {
namespace {

std::string format_message(const std::string& source, int line, const std::string& reason) {
  if (line > 0) return source + ":" + std::to_string(line) + ": " + reason;
  return source + ": " + reason;
}

// fuzzylite appends "{at ::function() [line:N]}" naming its own source line; that N is not a line of
// the user's file, so drop it and keep the first line of the message.
std::string clean_reason(const std::string& what) {
  std::string reason = what.substr(0, what.find('\n'));
  const auto brace = reason.find("{at ");
  if (brace != std::string::npos) reason = reason.substr(0, brace);
  while (!reason.empty() && (reason.back() == ' ' || reason.back() == '\r')) reason.pop_back();
  return reason;
}

std::vector<std::string> split_lines(const std::string& text) {
  std::vector<std::string> lines;
  std::istringstream in(text);
  for (std::string line; std::getline(in, line);) lines.push_back(line);
  return lines;
}

std::string join_lines(const std::vector<std::string>& lines, std::size_t count) {
  std::string out;
  for (std::size_t i = 0; i < count && i < lines.size(); ++i) out += lines[i] + "\n";
  return out;
}

std::unique_ptr<fl::Engine> import(const std::string& text) {
  return std::unique_ptr<fl::Engine>(fl::FllImporter().fromString(text));
}

// 1-based line numbers of the "rule:" lines, file order (comments after '#' ignored, as fuzzylite does).
std::vector<int> rule_lines(const std::vector<std::string>& lines) {
  std::vector<int> out;
  for (std::size_t i = 0; i < lines.size(); ++i) {
    std::string s = lines[i].substr(0, lines[i].find('#'));
    const auto first = s.find_first_not_of(" \t");
    if (first != std::string::npos && s.compare(first, 5, "rule:") == 0)
      out.push_back(static_cast<int>(i) + 1);
  }
  return out;
}

class DecimalsGuard {
 public:
  DecimalsGuard() : decimals_(fl::fuzzylite::decimals()), format_(fl::fuzzylite::scalarFormat()) {}
  ~DecimalsGuard() {
    fl::fuzzylite::setDecimals(decimals_);
    fl::fuzzylite::setScalarFormat(format_);
  }

 private:
  int decimals_;
  std::ios_base::fmtflags format_;
};

}  // namespace

FllError::FllError(std::string source, int line, std::string reason)
    : std::runtime_error(format_message(source, line, reason)),
      source_(std::move(source)),
      line_(line),
      reason_(std::move(reason)) {}

FuzzyCritic::FuzzyCritic(std::unique_ptr<fl::Engine> engine) : engine_(std::move(engine)) {}
FuzzyCritic::FuzzyCritic(FuzzyCritic&&) noexcept = default;
FuzzyCritic& FuzzyCritic::operator=(FuzzyCritic&&) noexcept = default;
FuzzyCritic::~FuzzyCritic() = default;
FuzzyCritic::FuzzyCritic(const FuzzyCritic& other) : engine_(other.engine_->clone()) {}
FuzzyCritic& FuzzyCritic::operator=(const FuzzyCritic& other) {
  if (this != &other) engine_.reset(other.engine_->clone());
  return *this;
}

namespace {

/// fuzzylite accepts "nan" and "inf" as numbers: every range and term parameter must be finite.
void check_finite(const fl::Engine& engine, const std::string& source) {
  std::vector<const fl::Variable*> vars;
  for (std::size_t i = 0; i < engine.numberOfInputVariables(); ++i)
    vars.push_back(engine.getInputVariable(i));
  for (std::size_t i = 0; i < engine.numberOfOutputVariables(); ++i)
    vars.push_back(engine.getOutputVariable(i));
  for (const fl::Variable* v : vars) {
    if (!(std::isfinite(v->getMinimum()) && std::isfinite(v->getMaximum()) &&
          v->getMinimum() < v->getMaximum()))
      throw FllError(source, 0, "variable " + v->getName() + ": range must be finite with min < max");
    if (const auto* out = dynamic_cast<const fl::OutputVariable*>(v)) {
      const auto* integral = dynamic_cast<const fl::IntegralDefuzzifier*>(out->getDefuzzifier());
      // the load evaluates the engine 81 times (0.27 s at 10^5 here; 10^6 took 2.7 s)
      if (integral && !(integral->getResolution() >= 2 && integral->getResolution() <= 1e5))
        throw FllError(source, 0,
                       "variable " + v->getName() + ": defuzzifier resolution " +
                           std::to_string(integral->getResolution()) + " must be an integer in 2..100000");
    }
    for (std::size_t t = 0; t < v->numberOfTerms(); ++t) {
      const fl::Term* term = v->getTerm(t);
      std::istringstream params(term->parameters());
      for (std::string token; params >> token;) {
        char* end = nullptr;
        const double x = std::strtod(token.c_str(), &end);
        if (*end != '\0' || !std::isfinite(x) || std::abs(x) > 1e6)
          throw FllError(source, 0,
                         "variable " + v->getName() + ", term " + term->getName() + ": parameter '" + token +
                             "' must be a finite number within +-1e6");
      }
    }
  }
}

// The engine fuzzylite imports from `fll`; where it fails, an FllError naming the culprit line. fuzzylite
// reports no line: find by bisection a prefix of the file that imports while the prefix one line longer
// fails; that line is the culprit (FLL blocks are line based, so a prefix is itself a well-formed FLL
// text). log2(lines) imports, where a linear search took seconds on a long file.
std::unique_ptr<fl::Engine> import_or_locate_error(const std::string& fll,
                                                   const std::vector<std::string>& lines,
                                                   const std::string& source_name) {
  try {
    return import(fll);
  } catch (const std::exception& whole) {
    std::size_t good = 0, bad = lines.size() + 1;  // prefix lengths: `good` imports, `bad` fails
    std::string bad_reason = whole.what();
    while (bad - good > 1) {
      const std::size_t mid = good + (bad - good) / 2;
      try {
        import(join_lines(lines, mid));
        good = mid;
      } catch (const std::exception& ex) {
        bad = mid;
        bad_reason = ex.what();
      }
    }
    throw FllError(source_name, bad <= lines.size() ? static_cast<int>(bad) : 0, clean_reason(bad_reason));
  }
}

// fuzzylite keeps a rule it cannot load (unknown variable or term) and only logs it: reject it here, at
// its line. Returns the number of rules.
std::size_t check_rules_loaded(fl::Engine& engine, const std::vector<std::string>& lines,
                               const std::string& source_name) {
  const std::vector<int> rule_line = rule_lines(lines);
  std::size_t rule_index = 0;
  for (std::size_t b = 0; b < engine.numberOfRuleBlocks(); ++b) {
    fl::RuleBlock* block = engine.getRuleBlock(b);
    for (std::size_t r = 0; r < block->numberOfRules(); ++r, ++rule_index) {
      fl::Rule* rule = block->getRule(r);
      if (rule->isLoaded()) continue;
      const int line = rule_index < rule_line.size() ? rule_line[rule_index] : 0;
      try {
        rule->load(&engine);
      } catch (const std::exception& ex) {
        throw FllError(source_name, line, "rule <" + rule->getText() + ">: " + clean_reason(ex.what()));
      }
      throw FllError(source_name, line, "rule <" + rule->getText() + "> could not be loaded");
    }
  }
  return rule_index;
}

// One output, at least one input, some rules, and an engine fuzzylite calls ready.
void check_engine_shape(fl::Engine& engine, std::size_t rule_count, const std::string& source_name) {
  if (engine.numberOfOutputVariables() != 1) {
    throw FllError(
        source_name, 0,
        "expected exactly 1 OutputVariable, got " + std::to_string(engine.numberOfOutputVariables()));
  }
  if (engine.numberOfInputVariables() < 1)
    throw FllError(source_name, 0, "expected at least 1 InputVariable");
  if (rule_count == 0)
    throw FllError(source_name, 0, "the file has no rules (add a RuleBlock with rule: lines)");
  std::string status;
  if (!engine.isReady(&status)) throw FllError(source_name, 0, "engine not ready: " + clean_reason(status));
}

// The whole input box must give a finite reinforcement (a 9-point grid per input, corners included).
void check_finite_over_inputs(FuzzyCritic& critic, const std::string& source_name) {
  if (const std::vector<FuzzyVariableInfo> inputs = critic.inputs(); inputs.size() == 2) {
    const FuzzyVariableInfo& a = inputs[0];  // a copy: inputs() returns by value
    const FuzzyVariableInfo& b = inputs[1];
    for (int i = 0; i <= 8; ++i)
      for (int k = 0; k <= 8; ++k) {
        const double x = a.minimum + (a.maximum - a.minimum) * i / 8.0,
                     y = b.minimum + (b.maximum - b.minimum) * k / 8.0;
        if (!std::isfinite(critic.evaluate(x, y)))
          throw FllError(source_name, 0,
                         "the rules give a non-finite output at (" + std::to_string(x) + ", " +
                             std::to_string(y) + "): check the terms and the defuzzifier");
      }
  }
}

}  // namespace

// Import (locating a failure's line), then the checks fuzzylite leaves out: every rule loaded, the
// engine's shape, finite parameters, finite output over the input box.
FuzzyCritic FuzzyCritic::from_string(const std::string& fll, const std::string& source_name) {
  fl::fuzzylite::setLogging(false);  // we report problems ourselves, with line numbers
  const std::vector<std::string> lines = split_lines(fll);
  std::unique_ptr<fl::Engine> engine = import_or_locate_error(fll, lines, source_name);
  const std::size_t rule_count = check_rules_loaded(*engine, lines, source_name);
  check_engine_shape(*engine, rule_count, source_name);
  check_finite(*engine, source_name);
  FuzzyCritic critic(std::move(engine));
  check_finite_over_inputs(critic, source_name);
  return critic;
}

FuzzyCritic FuzzyCritic::from_file(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw FllError(path, 0, "cannot open the rules file (check the path)");
  std::stringstream buffer;
  buffer << in.rdbuf();
  return from_string(buffer.str(), path);
}

double FuzzyCritic::evaluate(const std::vector<double>& inputs) {
  if (inputs.size() != engine_->numberOfInputVariables()) {
    throw std::invalid_argument("FuzzyCritic::evaluate: expected " +
                                std::to_string(engine_->numberOfInputVariables()) + " inputs, got " +
                                std::to_string(inputs.size()));
  }
  for (std::size_t i = 0; i < inputs.size(); ++i) engine_->getInputVariable(i)->setValue(inputs[i]);
  engine_->process();
  return engine_->getOutputVariable(0)->getValue();
}

double FuzzyCritic::evaluate(double in0, double in1) {
  if (engine_->numberOfInputVariables() != 2) {
    throw std::invalid_argument("FuzzyCritic::evaluate(in0, in1): expected an engine with 2 inputs, got " +
                                std::to_string(engine_->numberOfInputVariables()));
  }
  engine_->getInputVariable(0)->setValue(in0);
  engine_->getInputVariable(1)->setValue(in1);
  engine_->process();
  return engine_->getOutputVariable(0)->getValue();
}

namespace {
FuzzyVariableInfo info_of(const fl::Variable& v) {
  FuzzyVariableInfo info{v.getName(), v.getMinimum(), v.getMaximum(), {}};
  for (std::size_t t = 0; t < v.numberOfTerms(); ++t) info.terms.push_back(v.getTerm(t)->getName());
  return info;
}
}  // namespace

std::vector<FuzzyVariableInfo> FuzzyCritic::inputs() const {
  std::vector<FuzzyVariableInfo> out;
  for (std::size_t i = 0; i < engine_->numberOfInputVariables(); ++i)
    out.push_back(info_of(*engine_->getInputVariable(i)));
  return out;
}

FuzzyVariableInfo FuzzyCritic::output() const { return info_of(*engine_->getOutputVariable(0)); }

int FuzzyCritic::rule_count() const {
  int n = 0;
  for (std::size_t b = 0; b < engine_->numberOfRuleBlocks(); ++b)
    n += static_cast<int>(engine_->getRuleBlock(b)->numberOfRules());
  return n;
}

std::string FuzzyCritic::to_fll() const {
  DecimalsGuard guard;
  // 17 significant digits round-trip every double; the default float field avoids trailing zeros.
  fl::fuzzylite::setDecimals(17);
  fl::fuzzylite::setScalarFormat(std::ios_base::fmtflags(0));
  return fl::FllExporter().toString(engine_.get()) + "\n";
}

void FuzzyCritic::save(const std::string& path) const {
  const std::string text = to_fll();
  try {
    write_file_atomically(path, text);
  } catch (const std::runtime_error& e) {
    throw std::runtime_error(std::string("FuzzyCritic::save: ") + e.what());
  }
}

}  // namespace vsgrasp::learning
