#pragma once
/// \file
/// FIRL learner checkpoints: weights, RTRL state, eq. (8) sums, baseline and status, bit-exact.
///
/// Format (text, UTF-8, one item per line, numbers as C99 hexadecimal floats "%a" so that a save → load
/// round trip is bit-exact; strtod reads them back):
///   vsgrasp-firl-checkpoint 1
///   rule paper|srv
///   activation tanh|logistic
///   input_coupling weighted|direct
///   n_units N
///   n_inputs M
///   n_outputs K
///   step_count <integer>
///   status ok|diverged
///   divergence_reason <rest of the line, may be empty>
///   has_previous_action 0|1
///   positive_sum <hex>        (eq. 8 S⁺)
///   negative_sum <hex>        (eq. 8 S⁻)
///   baseline <hex>            (SRV r̄)
///   last_sigma <hex>
///   weights N Q               then N lines of Q values: row p holds w_p0 … w_p,Q−1
///   y N                       then 1 line of N values (likewise mu, h)
///   mu N
///   h N
///   sensitivities N NQ        then N lines: row k holds z^k at flat index p + q·N
///   end
/// The header fields rule/activation/input_coupling/N/M/K must match the learner it is loaded into.
#include <stdexcept>
#include <string>

#include "common/user_input_error.h"
#include "learning/firl_learner.h"

namespace vsgrasp::learning {

/// A checkpoint file that cannot be read, is malformed or belongs to another learner; what() names the
/// file and line.
class CheckpointError : public std::runtime_error, public UserInputError {
 public:
  using std::runtime_error::runtime_error;
};

/// Writes the learner's state to `path` atomically (temporary file + rename).
/// Throws std::runtime_error naming the path when it cannot be written.
void save_checkpoint(const FirlLearner& learner, const std::string& path);

/// Reads `path` into `learner`. Throws CheckpointError "<path>:<line>: <reason>" for a missing or malformed
/// file or one whose header does not match the learner's configuration; the learner is unchanged then.
void load_checkpoint(FirlLearner& learner, const std::string& path);

}  // namespace vsgrasp::learning
