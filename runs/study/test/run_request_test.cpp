// A request's fields are checked on their own, each refusal naming the field, its value and what it may be,
// before anything is read or written.
#include "runs/study/run_request.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <functional>

#include "runs/scenario/scenario_error.h"
#include "runs/study/run_batch.h"
#include "runs/study/training.h"

namespace vsgrasp::runs {
namespace {

std::string refusal(const std::function<void()>& f) {
  try {
    f();
  } catch (const ScenarioError& e) {
    return e.what();
  }
  return "";
}

TEST(RunRequest, TheDefaultsPass) { EXPECT_NO_THROW(check_request_fields(RunRequest{})); }

TEST(RunRequest, EachBadFieldIsNamedWithItsValueAndRange) {
  const std::vector<std::pair<std::function<void(RunRequest&)>, std::string>> cases = {
      {[](RunRequest& r) { r.episodes = 0; }, "episodes = 0: must be from 1 to 100000"},
      {[](RunRequest& r) { r.jobs = 300; }, "jobs = 300: must be from 0 to 256"},
      {[](RunRequest& r) { r.first_episode = -1; }, "first_episode = -1"},
      {[](RunRequest& r) { r.options.frames_every = -2; }, "frames = -2"},
      {[](RunRequest& r) { r.speed_mps = 0.5; }, "speed_mps = 0.500000: must be from 0 to 0.2"},
      {[](RunRequest& r) { r.speed_mps = std::nan(""); }, "speed_mps = nan"},
      {[](RunRequest& r) { r.options.controller = "ibvz"; }, "controller = 'ibvz': must be one of"},
      {[](RunRequest& r) { r.options.predictor = "kalmann"; },
       "predictor = 'kalmann': must be one of none, kalman"},
      {[](RunRequest& r) { r.options.rule = "srvv"; }, "rule = 'srvv'"},
      {[](RunRequest& r) { r.scenario_file = "no/such.yaml"; }, "scenario: 'no/such.yaml': not found"},
      {[](RunRequest& r) { r.urdf_path = std::filesystem::temp_directory_path().string(); },
       "' is a folder, not a file"},
      {[](RunRequest& r) { r.options.weights = "no.weights"; }, "weights: 'no.weights': not found"},
  };
  for (const auto& [change, message] : cases) {
    RunRequest r;
    change(r);
    EXPECT_NE(refusal([&] { check_request_fields(r); }).find(message), std::string::npos) << message;
  }
  RunRequest untrained;
  untrained.options.weights = "untrained";
  EXPECT_NO_THROW(check_request_fields(untrained));
}

TEST(RunRequest, ABadRequestWritesNothing) {
  const std::filesystem::path out = std::filesystem::temp_directory_path() / "vsgrasp_study_refused";
  std::filesystem::remove_all(out);
  RunRequest r;
  r.out_dir = out.string();
  r.episodes = 0;
  EXPECT_NE(refusal([&] { run_batch(r); }).find("episodes = 0"), std::string::npos);
  EXPECT_FALSE(std::filesystem::exists(out));
  EXPECT_FALSE(std::filesystem::exists(out.string() + ".partial"));
}

TEST(TrainRequest, EachBadFieldIsNamed) {
  TrainRequest t;
  t.out_dir = (std::filesystem::temp_directory_path() / "vsgrasp_study_train_refused").string();
  t.eval_episodes = 0;
  EXPECT_NE(refusal([&] { train(t); }).find("eval_episodes = 0: must be from 1 to 10000"), std::string::npos);
  t.eval_episodes = 10;
  t.rule = "fuzzy";
  EXPECT_NE(refusal([&] { train(t); }).find("rule = 'fuzzy'"), std::string::npos);
  t.rule = "";
  t.init_weights = "missing.weights";
  EXPECT_NE(refusal([&] { train(t); }).find("init: 'missing.weights': not found"), std::string::npos);
  EXPECT_FALSE(std::filesystem::exists(t.out_dir));
}

}  // namespace
}  // namespace vsgrasp::runs
