// `vsgrasp train` and `vsgrasp run --controller firl` end to end: training is reproducible byte for byte,
// a training killed with SIGKILL resumes to the same weights, the net does the servoing (net_share in
// results.jsonl), Fig. 7 is written, and bad weights files, rules and controller.firl values exit 2
// naming the file or key with nothing written. Short episodes (episode_timeout_s 6) keep CI fast.
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdlib>
#include <fstream>
#include <map>
#include <nlohmann/json.hpp>
#include <sstream>

#include "tests/support/cli_runner.h"

namespace vsgrasp::tests {
namespace {
namespace fs = std::filesystem;

/// paper.yaml's motion with short episodes.
fs::path short_scenario(const ScratchDir& dir, const std::string& extra = "") {
  const fs::path p = dir / "short.yaml";
  write_file(p, "name: short\nepisode_timeout_s: 6\nmotion: {speed_mps: 0.01}\n" + extra);
  return p;
}

/// A short srv training; `held_out`: evaluated on one held-out episode after every episode, else never.
std::vector<std::string> train_args(const fs::path& scenario, const std::string& out, int episodes,
                                    bool held_out = false) {
  std::vector<std::string> a = {
      "train",  "--scenario", scenario.string(), "--rule", "srv", "--episodes", std::to_string(episodes),
      "--seed", "3",          "--out",           out};
  if (held_out)
    a.insert(a.end(), {"--eval-every", "1", "--eval-episodes", "1"});
  else
    a.insert(a.end(), {"--eval-every", "0"});
  return a;
}

TEST(CliFirl, TrainIsReproducibleAndResumesAfterKillToTheSameWeights) {
  ScratchDir dir("firl_train");
  const fs::path scenario = short_scenario(dir);
  for (const char* out : {"a", "b"}) {
    const CliResult r = run_cli(dir.path(), train_args(scenario, out, 3, true));
    ASSERT_EQ(r.exit_code, 0) << r.describe();
    EXPECT_NE(r.err.find("ETA"), std::string::npos) << "no progress with ETA on stderr\n" << r.err;
  }
  for (const char* f : {"weights.ckpt", "learning_curve.csv", "results.jsonl", "fig6.png", "summary.json",
                        "held_out.csv", "learning_curve.png"})
    ASSERT_TRUE(fs::exists(dir / "a" / f)) << f;
  EXPECT_EQ(read_file(dir / "a" / "weights.ckpt"), read_file(dir / "b" / "weights.ckpt"));
  EXPECT_EQ(read_file(dir / "a" / "learning_curve.csv"), read_file(dir / "b" / "learning_curve.csv"));
  EXPECT_EQ(read_file(dir / "a" / "held_out.csv"), read_file(dir / "b" / "held_out.csv"));
  // held-out evaluations before the first episode, after each and none twice; the frozen net's steps are
  // not the training's: the learning steps of each row are the training's so far
  const auto held_out = read_lines(dir / "a" / "held_out.csv");
  ASSERT_EQ(held_out.size(), 5u) << read_file(dir / "a" / "held_out.csv");
  EXPECT_EQ(held_out[0], "after_episodes,learning_steps,episodes,grasped,mean_e_px,servo_steps");
  EXPECT_EQ(held_out[1].substr(0, 6), "0,0,1,");
  const auto summary = nlohmann::json::parse(read_file(dir / "a" / "summary.json"));
  EXPECT_EQ(summary["held_out"]["final"]["learning_steps"], summary["learning_steps"]) << summary.dump(2);
  EXPECT_EQ(summary["held_out"]["seed"], 9000);
  // the evaluation does not touch the training: the same weights and curve without it
  const CliResult plain = run_cli(dir.path(), train_args(scenario, "no_eval", 3));
  ASSERT_EQ(plain.exit_code, 0) << plain.describe();
  EXPECT_EQ(read_file(dir / "a" / "weights.ckpt"), read_file(dir / "no_eval" / "weights.ckpt"));
  EXPECT_EQ(read_file(dir / "a" / "learning_curve.csv"), read_file(dir / "no_eval" / "learning_curve.csv"));
  EXPECT_FALSE(fs::exists(dir / "no_eval" / "held_out.csv"));
  const auto curve = read_lines(dir / "a" / "learning_curve.csv");
  EXPECT_EQ(curve.at(0), "step,episode,time_s,e_px,de_px,r,sigma,max_abs_w");
  EXPECT_GT(curve.size(), 50u);
  // the weights record the adapter settings; results' mean_servo_err_px is the mean e of the learning steps
  EXPECT_NE(read_file(dir / "a" / "weights.ckpt").find("\ninput_scale_px 0x1p+1\n"), std::string::npos);
  std::map<int, std::pair<double, int>> curve_err;  // episode -> (sum of e, steps)
  for (std::size_t i = 1; i < curve.size(); ++i) {
    std::istringstream row(curve[i]);
    std::string step, episode, time, e;
    std::getline(row, step, ',');
    std::getline(row, episode, ',');
    std::getline(row, time, ',');
    std::getline(row, e, ',');
    auto& [sum, n] = curve_err[std::stoi(episode)];
    sum += std::stod(e);
    ++n;
  }
  for (const auto& text : read_lines(dir / "a" / "results.jsonl")) {
    const auto r = nlohmann::json::parse(text);
    const auto it = curve_err.find(r["episode"].get<int>());
    if (it == curve_err.end()) continue;
    ASSERT_TRUE(r["mean_servo_err_px"].is_number()) << text;
    const double from_curve = it->second.first / it->second.second;
    EXPECT_NEAR(r["mean_servo_err_px"].get<double>(), from_curve, 0.05 * from_curve) << text;
  }

  // kill -9 once the first checkpoint exists, then resume
  std::string cmd = "cd ";
  cmd += shell_quote(dir.path().string());
  cmd += " && (";
  cmd += shell_quote(cli_path());
  for (const auto& a : train_args(scenario, "c", 3, true)) {
    cmd += ' ';
    cmd += shell_quote(a);
  }
  cmd +=
      " 2>/dev/null & pid=$!; for i in $(seq 600); do [ -f c.partial/train_state.json ] && break; "
      "sleep 0.05; done; kill -9 $pid; wait $pid) >/dev/null 2>&1";
  std::system(cmd.c_str());
  ASSERT_TRUE(fs::exists(dir / "c.partial" / "train_state.json")) << "the training was not interrupted";
  ASSERT_FALSE(fs::exists(dir / "c")) << "the training finished before the kill";
  const auto state = nlohmann::json::parse(read_file(dir / "c.partial" / "train_state.json"));
  EXPECT_LT(state["next_episode"].get<int>(), 3);
  std::vector<std::string> resume = train_args(scenario, "c", 3, true);
  resume.push_back("--resume");
  const CliResult r = run_cli(dir.path(), resume);
  ASSERT_EQ(r.exit_code, 0) << r.describe();
  EXPECT_EQ(read_file(dir / "a" / "weights.ckpt"), read_file(dir / "c" / "weights.ckpt"));
  EXPECT_EQ(read_file(dir / "a" / "held_out.csv"), read_file(dir / "c" / "held_out.csv"));
  EXPECT_EQ(read_file(dir / "a" / "learning_curve.csv"), read_file(dir / "c" / "learning_curve.csv"));
  EXPECT_EQ(read_file(dir / "a" / "results.jsonl"), read_file(dir / "c" / "results.jsonl"));

  // the trained weights drive `run`; the net does the servoing; Fig. 7 is written
  const CliResult run =
      run_cli(dir.path(), {"run", "--controller", "firl", "--weights", "a/weights.ckpt", "--scenario",
                           scenario.string(), "--episodes", "1", "--seed", "9", "--fig7", "--out", "run"});
  ASSERT_EQ(run.exit_code, 0) << run.describe();
  const auto line = nlohmann::json::parse(read_lines(dir / "run" / "results.jsonl").at(0));
  ASSERT_TRUE(line.contains("net_share")) << line.dump();
  EXPECT_GT(line["servo_frames"].get<int>(), 0) << line.dump();
  EXPECT_GT(line["net_share"].get<double>(), 0.5) << line.dump();
  EXPECT_EQ(line["rule"], "srv");
  EXPECT_TRUE(fs::exists(dir / "run" / "episode_0000" / "fig7.png"));
}

// A learner that diverges ends its episode `learner_diverged` with the reason; the run goes on.
TEST(CliFirl, DivergedLearnerEndsTheEpisodeAndTheRunGoesOn) {
  ScratchDir dir("firl_diverge");
  const fs::path scenario = short_scenario(dir, "controller: {firl: {max_abs_weight: 0.001}}\n");
  const CliResult r =
      run_cli(dir.path(), {"run", "--controller", "firl", "--weights", "untrained", "--scenario",
                           scenario.string(), "--episodes", "2", "--seed", "4", "--out", "out"});
  ASSERT_EQ(r.exit_code, 0) << r.describe();
  const auto lines = read_lines(dir / "out" / "results.jsonl");
  ASSERT_EQ(lines.size(), 2u);
  for (const auto& l : lines) {
    const auto j = nlohmann::json::parse(l);
    EXPECT_EQ(j["outcome"], "learner_diverged") << l;
    EXPECT_NE(j["reason"].get<std::string>().find("max_abs_weight"), std::string::npos) << l;
  }
}

// `train --set` trains under the overridden key: the weights and summary.json record it, and a resume
// with other overrides is refused (it would mix two configurations in one training): the identity holds
// the resolved scenario's hash.
TEST(CliFirl, TrainSetOverridesAKeyAndResumeRefusesOtherOverrides) {
  ScratchDir dir("firl_train_set");
  const fs::path scenario = short_scenario(dir);
  std::vector<std::string> args = train_args(scenario, "a", 1);
  args.insert(args.end(), {"--set", "controller.firl.input_scale_px=5"});
  const CliResult r = run_cli(dir.path(), args);
  ASSERT_EQ(r.exit_code, 0) << r.describe();
  EXPECT_NE(read_file(dir / "a" / "weights.ckpt").find("\ninput_scale_px 0x1.4p+2\n"), std::string::npos);
  const auto summary = nlohmann::json::parse(read_file(dir / "a" / "summary.json"));
  EXPECT_EQ(summary["scenario_resolved"]["controller"]["firl"]["input_scale_px"].get<double>(), 5.0);
  EXPECT_EQ(summary["identity"]["scenario_resolved_hash"], summary["scenario_resolved_hash"]);
  EXPECT_EQ(summary["sets"], nlohmann::json::array({"controller.firl.input_scale_px=5"})) << summary.dump(2);
  // the resolved-scenario hash is the one `vsgrasp config` prints for the same overrides
  const CliResult config =
      run_cli(dir.path(), {"config", scenario.string(), "--set", "controller.firl.input_scale_px=5"});
  ASSERT_EQ(config.exit_code, 0) << config.describe();
  EXPECT_NE(config.out.find("hash " + summary["scenario_resolved_hash"].get<std::string>()),
            std::string::npos)
      << config.out.substr(0, 200);

  // a checkpoint of that training, resumed with another --set
  fs::create_directories(dir / "b.partial");
  nlohmann::json state = {{"identity", summary["identity"]},
                          {"scenario_resolved", summary["scenario_resolved"]},
                          {"next_episode", 0}};
  write_file(dir / "b.partial" / "train_state.json", state.dump());
  std::vector<std::string> other = train_args(scenario, "b", 1);
  other.insert(other.end(), {"--set", "controller.firl.input_scale_px=4", "--resume"});
  const CliResult refused = run_cli(dir.path(), other);
  EXPECT_EQ(refused.exit_code, 2) << refused.describe();
  EXPECT_NE(refused.err.find("other settings"), std::string::npos) << refused.describe();
  EXPECT_NE(refused.err.find("scenario_resolved_hash"), std::string::npos) << refused.describe();
  EXPECT_NE(
      refused.err.find("scenario key controller.firl.input_scale_px: 5.0 in b.partial, 4.0 in this command"),
      std::string::npos)
      << refused.describe();
}

// `train --resume` works as the first start too (a Slurm requeue runs one command line), and on a finished
// training it does nothing; a folder that is not a training is refused, untouched.
TEST(CliFirl, TrainResumeStartsANewTrainingAndLeavesAFinishedOneAlone) {
  ScratchDir dir("firl_train_resume");
  const fs::path scenario = short_scenario(dir);
  std::vector<std::string> resume = train_args(scenario, "a", 1);
  resume.push_back("--resume");
  const CliResult first = run_cli(dir.path(), resume);
  ASSERT_EQ(first.exit_code, 0) << first.describe();
  EXPECT_NE(first.err.find("nothing to resume"), std::string::npos) << first.describe();
  const CliResult plain = run_cli(dir.path(), train_args(scenario, "b", 1));
  ASSERT_EQ(plain.exit_code, 0) << plain.describe();
  EXPECT_EQ(read_file(dir / "a" / "weights.ckpt"), read_file(dir / "b" / "weights.ckpt"));
  const std::string before = read_file(dir / "a" / "summary.json");
  const CliResult again = run_cli(dir.path(), resume);
  ASSERT_EQ(again.exit_code, 0) << again.describe();
  EXPECT_NE(again.err.find("nothing to do"), std::string::npos) << again.describe();
  EXPECT_EQ(read_file(dir / "a" / "summary.json"), before);
  // a .partial folder of the user's: refused with and without --resume and with --overwrite, untouched
  fs::create_directories(dir / "mine.partial");
  write_file(dir / "mine.partial" / "notes.txt", "mine\n");
  for (const auto& extra : std::vector<std::vector<std::string>>{{"--resume"}, {}, {"--overwrite"}}) {
    std::vector<std::string> args = train_args(scenario, "mine", 1);
    args.insert(args.end(), extra.begin(), extra.end());
    const CliResult r = run_cli(dir.path(), args);
    EXPECT_EQ(r.exit_code, 2) << r.describe();
    EXPECT_EQ(read_file(dir / "mine.partial" / "notes.txt"), "mine\n");
  }
}

// `vsgrasp fig6-episode`: one servo run from the first full view, learning on. The net's first learning
// step is on the first camera frame with the whole face in view (no coarse approach before it), the curve
// is the episode's learning steps, and the figure, Fig. 7 and summary.json are written; an existing folder
// is refused without --overwrite.
TEST(CliFirl, Fig6EpisodeServoesFromTheFirstFullView) {
  ScratchDir dir("firl_fig6_episode");
  const fs::path scenario = short_scenario(dir);
  const std::vector<std::string> args = {"fig6-episode", "--scenario", scenario.string(), "--seed", "5",
                                         "--out",        "f"};
  const CliResult r = run_cli(dir.path(), args);
  ASSERT_EQ(r.exit_code, 0) << r.describe();
  for (const char* f : {"fig6_episode.png", "fig6_episode.csv", "summary.json", "episode_0000/fig7.png",
                        "episode_0000/trajectory.csv"})
    EXPECT_TRUE(fs::exists(dir / "f" / f)) << f;
  const auto summary = nlohmann::json::parse(read_file(dir / "f" / "summary.json"));
  const auto curve = read_lines(dir / "f" / "fig6_episode.csv");
  ASSERT_GT(curve.size(), 10u);
  EXPECT_EQ(summary["learning_steps"].get<std::size_t>(), curve.size() - 1);
  // the first learning step's time is the first trajectory row with all four corners detected
  const auto trajectory = read_lines(dir / "f" / "episode_0000" / "trajectory.csv");
  std::vector<std::string> header;
  {
    std::istringstream h(trajectory.at(0));
    for (std::string c; std::getline(h, c, ',');) header.push_back(c);
  }
  const auto column = [&](const std::string& name) {
    return static_cast<std::size_t>(std::find(header.begin(), header.end(), name) - header.begin());
  };
  std::string first_full_view_t;
  for (std::size_t i = 1; i < trajectory.size() && first_full_view_t.empty(); ++i) {
    std::vector<std::string> cells;
    std::istringstream row(trajectory[i]);
    for (std::string c; std::getline(row, c, ',');) cells.push_back(c);
    bool all = true;
    for (const char* c : {"det_u0", "det_u1", "det_u2", "det_u3"}) all = all && cells.at(column(c)) != "nan";
    if (all) first_full_view_t = cells.at(column("time_s"));
  }
  std::istringstream first_row(curve.at(1));
  std::string step, episode, time;
  std::getline(first_row, step, ',');
  std::getline(first_row, episode, ',');
  std::getline(first_row, time, ',');
  EXPECT_NEAR(std::stod(time), std::stod(first_full_view_t), 1e-9) << curve.at(1);
  EXPECT_GT(summary["first_e_px"].get<double>(), 20.0) << "the net did not start from the first view's error";
  EXPECT_EQ(summary["protocol_sets"][0], "controller.servo_from_first_view=true");
  const CliResult again = run_cli(dir.path(), args);
  EXPECT_EQ(again.exit_code, 2) << again.describe();
  EXPECT_NE(again.err.find("--overwrite"), std::string::npos) << again.describe();
}

struct BadFirl {
  std::string name;
  std::vector<std::string> args;  // after "run --controller firl --episodes 1" unless train
  std::string yaml_extra;         // appended to the short scenario
  std::vector<std::string> must_name;
  bool train = false;
};
void PrintTo(const BadFirl& c, std::ostream* os) { *os << c.name; }

/// A weights file of an srv net with `units` units, 8 inputs, 5 outputs and zero weights.
std::string zero_srv_weights(int units, const std::string& version, const std::string& adapter_block) {
  std::string text =
      "vsgrasp-firl-weights " + version + "\nrule srv\nactivation tanh\ninput_coupling weighted\nn_units " +
      std::to_string(units) + "\nn_inputs 8\nn_outputs 5\nstep_count 0\nbaseline 0x0p+0\n" + adapter_block +
      "weights " + std::to_string(units) + " " + std::to_string(units + 8) + "\n";
  for (int i = 0; i < units; ++i) {
    for (int j = 0; j < units + 8; ++j) text += j ? " 0x0p+0" : "0x0p+0";
    text += "\n";
  }
  return text + "end\n";
}

class CliFirlBadInput : public ::testing::TestWithParam<BadFirl> {};

TEST_P(CliFirlBadInput, ExitsTwoNamingTheProblemAndWritesNothing) {
  const BadFirl& c = GetParam();
  ScratchDir dir("firl_bad");
  const fs::path scenario = short_scenario(dir, c.yaml_extra);
  // a weights file of another shape (6 units), and one of the right shape trained with input_scale_px 5
  // (the scenario default is 2)
  write_file(dir / "small.weights", zero_srv_weights(6, "1", ""));
  write_file(dir / "other_scale.weights",
             zero_srv_weights(30, "2", "adapter 2\ninput_scale_px 0x1.4p+2\noutput_speed_fraction 0x1p-2\n"));
  std::vector<std::string> args;
  if (c.train) {
    args = {"train", "--scenario", scenario.string(), "--episodes", "1", "--out", "out"};
  } else {
    args = {"run", "--scenario", scenario.string(), "--episodes", "1", "--out", "out"};
    if (std::find(c.args.begin(), c.args.end(), "--controller") == c.args.end()) {
      args.push_back("--controller");
      args.push_back("firl");
    }
  }
  args.insert(args.end(), c.args.begin(), c.args.end());
  const CliResult r = run_cli(dir.path(), args);
  EXPECT_EQ(r.exit_code, 2) << r.describe();
  for (const auto& s : c.must_name) EXPECT_NE(r.err.find(s), std::string::npos) << s << "\n" << r.describe();
  EXPECT_FALSE(fs::exists(dir / "out")) << r.describe();
  EXPECT_FALSE(fs::exists(dir / "out.partial")) << r.describe();
}

INSTANTIATE_TEST_SUITE_P(
    Cases, CliFirlBadInput,
    ::testing::Values(
        BadFirl{"MissingWeights", {"--weights", "nope.weights"}, "", {"nope.weights", "cannot open"}},
        BadFirl{"OtherShape", {"--weights", "small.weights"}, "", {"small.weights", "6 units", "30 units"}},
        BadFirl{"OtherAdapterSettings",
                {"--weights", "other_scale.weights"},
                "",
                {"other_scale.weights", "controller.firl.input_scale_px: 5", "has 2"}},
        BadFirl{"TrainInitOtherAdapterSettings",
                {"--init", "other_scale.weights"},
                "",
                {"other_scale.weights", "controller.firl.input_scale_px: 5", "has 2"},
                true},
        BadFirl{"UnknownInputs",
                {"--weights", "untrained"},
                "controller: {firl: {inputs: pixels}}\n",
                {"controller.firl.inputs", "errors_and_velocity"}},
        BadFirl{"VelocityInputsWithAnEightInputNet",
                {"--weights", "other_scale.weights"},
                "controller: {firl: {inputs: errors_and_velocity}}\n",
                {"other_scale.weights", "8 inputs", "16 inputs"}},
        BadFirl{"VelocityInputsHaveNoShippedWeights",
                {},
                "controller: {firl: {inputs: errors_and_velocity}}\n",
                {"no shipped weights", "srv_velocity.weights", "vsgrasp train"}},
        BadFirl{"WeightsAboveMaxAbsWeight",
                {},
                "controller: {firl: {max_abs_weight: 0.001}}\n",
                {"srv.weights", "controller.firl.max_abs_weight 0.001"}},
        BadFirl{"UnknownRule", {"--rule", "adam"}, "", {"--rule", "adam"}},
        BadFirl{"RuleInScenario", {}, "controller: {firl: {rule: adam}}\n", {"controller.firl.rule", "srv"}},
        BadFirl{"NegativeLearningRate",
                {"--weights", "untrained"},
                "controller: {firl: {learning_rate: -1}}\n",
                {"controller.firl.learning_rate"}},
        BadFirl{"SigmaBounds",
                {"--weights", "untrained"},
                "controller: {firl: {sigma_min: 0.5, sigma_max: 0.1}}\n",
                {"controller.firl.sigma_min"}},
        BadFirl{"WeightsWithIbvs", {"--controller", "ibvs", "--weights", "untrained"}, "", {"--weights"}},
        BadFirl{"TrainSetUnknownKey",
                {"--set", "controller.firl.bogus=1"},
                "",
                {"controller.firl.bogus", "unknown key", "learning_rate"},
                true},
        BadFirl{"TrainInitMissing", {"--init", "nope.weights"}, "", {"nope.weights"}, true},
        BadFirl{"TrainEvalSeedIsTheSeed",
                {"--seed", "4", "--eval-every", "1", "--eval-seed", "4"},
                "",
                {"--eval-seed 4", "--seed", "trains on"},
                true},
        BadFirl{"CreditDelayZero",
                {"--weights", "untrained"},
                "controller: {firl: {credit_delay_steps: 0}}\n",
                {"controller.firl.credit_delay_steps", "0"}},
        BadFirl{"ReinforcementScaleZero",
                {"--weights", "untrained"},
                "controller: {firl: {reinforcement_scale: 0}}\n",
                {"controller.firl.reinforcement_scale"}},
        BadFirl{
            "TrainInitIsTheScenario", {"--init", "short.yaml"}, "", {"short.yaml", "weights file"}, true}));

}  // namespace
}  // namespace vsgrasp::tests
