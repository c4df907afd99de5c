#include "tests/fuzz/paper_learner.h"

#include "common/assets_dir.h"
#include "runs/controllers/firl_settings.h"

namespace vsgrasp::fuzz {

const runs::Scenario& paper_scenario() {
  static const runs::Scenario paper = runs::load_scenario(assets_dir() + "/scenarios/paper.yaml");
  return paper;
}

learning::FirlLearner& paper_srv_learner() {
  static const auto learner = [] {
    runs::RunOptions options;
    options.controller = "firl";
    options.rule = "srv";
    return runs::make_firl_learner(paper_scenario(), options, 1);
  }();
  return *learner;
}

}  // namespace vsgrasp::fuzz
