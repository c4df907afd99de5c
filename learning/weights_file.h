#pragma once
/// \file
/// FIRL weights files: what a trained learner hands to the next run (`assets/firl/*.weights`).
///
/// At an episode boundary the learner's dynamic state (y, μ, h, Z, eq. 8 sums) is reset by
/// begin_episode(), so the weights W, the SRV baseline r̄ and the step count are all a learner carries
/// from one episode to the next; this file holds exactly those (1 140 numbers for 30/8/5 instead of the
/// ≈1 M of a full checkpoint.h file). Format (text, numbers as C99 hex floats, bit-exact round trip):
///   vsgrasp-firl-weights 2
///   rule paper|srv
///   activation tanh|logistic
///   input_coupling weighted|direct
///   n_units N
///   n_inputs M
///   n_outputs K
///   step_count <integer>
///   baseline <hex>
///   adapter A          then A lines "<name> <hex>": the settings of the code that maps the net to a plant
///                      (runs/controllers/firl_settings.h), so that a run can refuse weights trained under
///                      others
///   weights N Q        then N lines of Q values
///   end
/// Version 1 files (no adapter block) still load, with an empty `adapter`.
#include <map>
#include <string>
#include "common/user_input_error.h"

#include "learning/firl_learner.h"

namespace vsgrasp::learning {

/// The shape a weights file or a learner has: rule, activation, input coupling, N, M, K.
struct NetShape {
  LearningRule rule = LearningRule::kPaper;
  DrnnConfig net;
  bool operator==(const NetShape& o) const;
};
/// "rule srv, tanh, weighted inputs, 30 units, 8 inputs, 5 outputs".
std::string describe(const NetShape& shape);
NetShape shape_of(const FirlLearner& learner);

/// What a weights file holds.
struct FirlWeights {
  NetShape shape;
  long long step_count = 0;
  double baseline = 0.0;
  Eigen::MatrixXd weights;  ///< N×Q
  /// Named settings of the net's adapter recorded at training (empty: a version 1 file, not recorded).
  std::map<std::string, double> adapter;
};

/// Thrown for a missing, malformed or mismatched weights file; what() names the file (and line).
class WeightsFileError : public std::runtime_error, public UserInputError {
 public:
  using std::runtime_error::runtime_error;
};

/// The learner's weights, baseline and step count (call between episodes); `adapter` is left empty.
FirlWeights weights_of(const FirlLearner& learner);
/// Writes atomically (temporary file + rename); throws WeightsFileError naming the path.
void save_weights(const FirlWeights& weights, const std::string& path);
/// Reads and checks a file; throws WeightsFileError "<path>:<line>: <reason>".
FirlWeights load_weights(const std::string& path);
/// Puts the weights into `learner` (state reset as by begin_episode()). Throws WeightsFileError naming
/// both shapes when the file's shape differs from the learner's; `source` names the file in the message.
void apply_weights(const FirlWeights& weights, FirlLearner& learner, const std::string& source);

}  // namespace vsgrasp::learning
