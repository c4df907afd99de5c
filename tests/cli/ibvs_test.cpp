// The closed loop end to end: `vsgrasp run --controller ibvs` on the paper scenario grasps from images
// (2 episodes keep CI fast; the 50-episode figure is in docs/closed_loop.md), logs the controller's
// features, exports frames with overlays and writes the per-episode plot; the search covers a wide
// workspace; the default look (lit, shadows, model detector) grasps; a shuttle's reversal is followed.
#include <gtest/gtest.h>

#include <cmath>
#include <nlohmann/json.hpp>

#include "tests/support/cli_runner.h"

namespace vsgrasp::tests {
namespace {
namespace fs = std::filesystem;

TEST(CliIbvs, PaperScenarioTwoEpisodesGraspedWithFeaturesFramesAndPlot) {
  ScratchDir dir("ibvs");
  const std::string scenario = std::string(VSGRASP_ASSETS_DIR) + "/scenarios/paper.yaml";
  const CliResult r =
      run_cli(dir.path(), {"run", "--controller", "ibvs", "--scenario", scenario, "--episodes", "2", "--seed",
                           "1", "--frames", "100", "--out", "out"});
  ASSERT_EQ(r.exit_code, 0) << r.describe();
  const fs::path out = dir / "out";
  const auto summary = nlohmann::json::parse(read_file(out / "summary.json"));
  EXPECT_EQ(summary["controller"], "ibvs");
  EXPECT_EQ(summary["successes"], 2) << read_file(out / "results.jsonl");
  ASSERT_TRUE(summary.contains("median_tracking_err_px")) << summary.dump(2);
  EXPECT_LT(summary["median_tracking_err_px"].get<double>(), 2.0) << summary.dump(2);

  for (const char* episode : {"episode_0000", "episode_0001"}) {
    const fs::path ep = out / episode;
    EXPECT_TRUE(fs::exists(ep / "plot.png")) << episode;
    EXPECT_TRUE(fs::exists(ep / "frames" / "eye_000100.png")) << episode;
    EXPECT_TRUE(fs::exists(ep / "frames" / "overview_000100.png")) << episode;
    // the controller's image error and reference corners are logged while it tracks
    const auto lines = read_lines(ep / "trajectory.csv");
    const auto header = split_csv(lines.at(0));
    const auto column = [&](const std::string& name) {
      const auto it = std::find(header.begin(), header.end(), name);
      EXPECT_NE(it, header.end()) << name;
      return static_cast<size_t>(it - header.begin());
    };
    const size_t err = column("image_err_px"), ref = column("ref_u0");
    int tracked = 0;
    for (size_t i = 1; i < lines.size(); ++i) {
      const auto row = split_csv(lines[i]);
      if (std::isfinite(std::stod(row.at(err))) && std::isfinite(std::stod(row.at(ref)))) ++tracked;
    }
    EXPECT_GT(tracked, 20) << episode << ": too few frames with features logged";
  }
}

// The search covers the scenario's workspace: a cube starting at 105-115 degrees of azimuth (far outside
// the shipped start band the old fixed +-40 degree sweep was tuned to) is found and grasped.
TEST(CliIbvs, SearchFindsACubeAtTheEdgeOfAWideWorkspace) {
  ScratchDir dir("ibvs_wide");
  const CliResult r = run_cli(dir.path(), {"run", "--controller", "ibvs", "--scenario",
                                           std::string(VSGRASP_ASSETS_DIR) + "/scenarios/wide.yaml", "--set",
                                           "workspace.start_azimuth_deg={min: 105, max: 115}", "--episodes",
                                           "2", "--seed", "3", "--quiet", "--out", "out"});
  ASSERT_EQ(r.exit_code, 0) << r.describe();
  const auto summary = nlohmann::json::parse(read_file(dir / "out" / "summary.json"));
  EXPECT_EQ(summary["successes"], 2) << read_file(dir / "out" / "results.jsonl");
}

// A scenario that says nothing about the look (the built-in one here) gets a lit scene with shadows, a
// one-colour cube and the model detector, and the closed loop grasps in it.
TEST(CliIbvs, DefaultLookLitWithShadowsAndTheModelDetectorGrasps) {
  ScratchDir dir("ibvs_default_look");
  const CliResult r = run_cli(dir.path(), {"run", "--controller", "ibvs", "--episodes", "2", "--seed", "3",
                                           "--quiet", "--out", "out"});
  ASSERT_EQ(r.exit_code, 0) << r.describe();
  const auto summary = nlohmann::json::parse(read_file(dir / "out" / "summary.json"));
  EXPECT_EQ(summary["successes"], 2) << read_file(dir / "out" / "results.jsonl");
  EXPECT_LT(summary["median_tracking_err_px"].get<double>(), 2.0) << summary.dump(2);
  const auto first = nlohmann::json::parse(read_lines(dir / "out" / "results.jsonl").at(0));
  EXPECT_TRUE(first.contains("light_elevation_deg")) << first.dump(2);  // lit: the light drawn per episode
  EXPECT_GT(first["frames_with_face"].get<int>(), 100) << first.dump(2);
}

// The default lit scene with shadows and a green top found by the top-colour detector: before the lit-scene
// options (whitened top colour, grey-only occluder test) no face was ever found (target_lost).
TEST(CliIbvs, LitSceneWithATopColourGrasps) {
  ScratchDir dir("ibvs_lit_top_colour");
  const CliResult r = run_cli(dir.path(), {"run", "--controller", "ibvs", "--episodes", "2", "--seed", "4",
                                           "--set", "scene.cube_top_rgb=[0.1, 0.8, 0.2]", "--set",
                                           "perception.method=top_colour", "--quiet", "--out", "out"});
  ASSERT_EQ(r.exit_code, 0) << r.describe();
  const auto summary = nlohmann::json::parse(read_file(dir / "out" / "summary.json"));
  EXPECT_EQ(summary["successes"], 2) << read_file(dir / "out" / "results.jsonl");
  const auto first = nlohmann::json::parse(read_lines(dir / "out" / "results.jsonl").at(0));
  EXPECT_TRUE(first.contains("light_elevation_deg")) << first.dump(2);
  EXPECT_GT(first["frames_with_face"].get<int>(), 100) << first.dump(2);
}

// A shuttle table turning back while the hand descends blind: in seed 5's episode 2 the tray turns at the
// reach band's inner edge just before the face is lost. Without the grasp stage's fold-back at the band's
// edge the hand goes on along the old motion and closes 4 cm beside the cube (outcome `dropped`: checked
// by switching the fold off); with it the cube is grasped.
TEST(CliIbvs, TheBlindDescentFollowsAShuttleReversal) {
  ScratchDir dir("ibvs_shuttle");
  const CliResult r =
      run_cli(dir.path(), {"run", "--controller", "ibvs", "--scenario",
                           std::string(VSGRASP_ASSETS_DIR) + "/scenarios/shuttle.yaml", "--episodes", "1",
                           "--first-episode", "2", "--seed", "5", "--quiet", "--out", "out"});
  ASSERT_EQ(r.exit_code, 0) << r.describe();
  const auto summary = nlohmann::json::parse(read_file(dir / "out" / "summary.json"));
  EXPECT_EQ(summary["successes"], 1) << read_file(dir / "out" / "results.jsonl");
}

}  // namespace
}  // namespace vsgrasp::tests
