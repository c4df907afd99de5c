// The published scenario and its srv learner, built once per process: what the weights and checkpoint
// targets load their inputs into (the learner's critic is not their input).
#pragma once

#include "learning/firl_learner.h"
#include "runs/scenario/scenario.h"

namespace vsgrasp::fuzz {

const runs::Scenario& paper_scenario();
learning::FirlLearner& paper_srv_learner();

}  // namespace vsgrasp::fuzz
