#pragma once
/// \file
/// The FIRL critic (paper §3.2, Fig. 2): a Mamdani fuzzy inference engine read from a fuzzylite FLL file.
///
/// Semantics are fuzzylite 6.0's, unchanged (it is the FLL reference implementation): term shapes as
/// fuzzylite defines them, rule activation = conjunction T-norm over the antecedents (max-min inference:
/// `conjunction: Minimum`), implication T-norm clips each consequent (`implication: Minimum`), the output
/// aggregates with its S-norm (`aggregation: Maximum`), and `defuzzifier: Centroid R` is the centre of
/// area computed with the midpoint rule on R equal intervals of the output range:
///   x_i = min + (i + ½)·(max − min)/R,  centroid = Σ x_i μ(x_i) / Σ μ(x_i),  i = 0 … R−1.
/// When no rule fires the output takes the variable's `default` value (FLL `default: nan` gives NaN).
#include <memory>
#include <stdexcept>
#include <string>
#include <vector>
#include "common/user_input_error.h"

namespace fl {
class Engine;
}

namespace vsgrasp::learning {

/// Thrown for an FLL text that cannot be loaded. what() reads "<source>:<line>: <reason>" when a line
/// is known (line() > 0), otherwise "<source>: <reason>".
class FllError : public std::runtime_error, public UserInputError {
 public:
  FllError(std::string source, int line, std::string reason);
  /// Name of the file (or "<string>") the text came from.
  const std::string& source() const { return source_; }
  /// 1-based line of the offending text; 0 when the problem is not tied to one line.
  int line() const { return line_; }
  /// The reason alone, without source and line.
  const std::string& reason() const { return reason_; }

 private:
  std::string source_;
  int line_;
  std::string reason_;
};

/// An input or output variable's name and range as the FLL file declares them.
struct FuzzyVariableInfo {
  std::string name;
  double minimum = 0.0;
  double maximum = 0.0;
  std::vector<std::string> terms;  ///< term names, file order
};

/// A loaded, validated Mamdani engine with any number of inputs and exactly one output.
///
/// Not thread-safe: evaluation writes the engine's input values (fuzzylite keeps state in the engine).
class FuzzyCritic {
 public:
  /// Parses FLL text. `source_name` appears in error messages.
  /// Throws FllError (line + reason) for syntax errors, unknown keys/terms/norms, wrong parameter counts,
  /// rules naming unknown variables or terms, an engine fuzzylite reports as not ready, or a number of
  /// output variables other than one.
  static FuzzyCritic from_string(const std::string& fll, const std::string& source_name = "<string>");
  /// Reads and parses an FLL file. Throws FllError (also when the file cannot be read).
  static FuzzyCritic from_file(const std::string& path);

  FuzzyCritic(FuzzyCritic&&) noexcept;
  FuzzyCritic& operator=(FuzzyCritic&&) noexcept;
  FuzzyCritic(const FuzzyCritic& other);
  FuzzyCritic& operator=(const FuzzyCritic& other);
  ~FuzzyCritic();

  /// Evaluates the output for `inputs` (one value per input variable, file order, in the variables'
  /// units). Inputs outside a range are clamped when the file says `lock-range: true`, as fuzzylite does.
  /// Throws std::invalid_argument when inputs.size() != number of inputs.
  double evaluate(const std::vector<double>& inputs);
  /// Two-input convenience (e, Δe) for the FIRL critic. Throws std::invalid_argument unless 2 inputs.
  double evaluate(double in0, double in1);

  /// Variables as declared (file order).
  std::vector<FuzzyVariableInfo> inputs() const;
  FuzzyVariableInfo output() const;
  /// Number of rules (all rule blocks).
  int rule_count() const;

  /// The engine as FLL text, numbers written with 17 significant digits so that from_string(to_fll())
  /// reproduces the engine exactly (fuzzylite's own exporter rounds to 3 decimals by default).
  std::string to_fll() const;
  /// Writes to_fll() to `path` atomically (temporary file + rename). Throws std::runtime_error on failure.
  void save(const std::string& path) const;

  /// The underlying fuzzylite engine (read-only use).
  const fl::Engine& engine() const { return *engine_; }

 private:
  explicit FuzzyCritic(std::unique_ptr<fl::Engine> engine);
  std::unique_ptr<fl::Engine> engine_;
};

}  // namespace vsgrasp::learning
