// The suite file: what it refuses, and the golden of every cell's first episode in both splits of
// assets/suites/v1.yaml, so a change in how episodes are drawn (or in the suite) fails loudly.
#include "runs/bench/suite.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "common/assets_dir.h"
#include "runs/scenario/episode_setup.h"
#include "runs/scenario/seeding.h"

namespace vsgrasp::runs {
namespace {

namespace fs = std::filesystem;
using Json = nlohmann::ordered_json;

const std::string kSuite = assets_dir() + "/suites/v1.yaml";
const fs::path kGolden = fs::path(assets_dir()).parent_path() / "tests/golden/suite_v1_first_episodes.json";

Json first_episodes(const Suite& suite) {
  Json j;
  j["suite"] = suite.name;
  j["hash"] = suite.hash;
  for (const auto& split : suite.splits)
    for (const auto& cell : suite.cells) {
      const EpisodeSetup s = draw_episode_setup(cell.resolved, episode_seed(cell_seed(cell, split), 0));
      j[split.name][cell.name] = {{"seed", s.seed},
                                  {"cube_start_xy_m", {s.cube_start_xy.x(), s.cube_start_xy.y()}},
                                  {"cube_yaw_rad", s.cube_yaw_rad},
                                  {"heading_rad", s.heading_rad},
                                  {"speed_mps", s.speed_mps},
                                  {"draws", s.draws}};
      for (const auto& box : s.clutter)
        j[split.name][cell.name]["clutter"].push_back({{"start_xy_m", {box.start_xy.x(), box.start_xy.y()}},
                                                       {"yaw_rad", box.yaw_rad},
                                                       {"heading_rad", box.heading_rad},
                                                       {"speed_mps", box.speed_mps}});
    }
  return j;
}

TEST(Suite, FirstEpisodeOfEveryCellIsTheGolden) {
  const Json now = first_episodes(load_suite(kSuite));
  if (std::getenv("VSGRASP_REGENERATE_GOLDEN")) {
    std::ofstream(kGolden) << now.dump(2) << "\n";
    GTEST_SKIP() << "wrote " << kGolden;
  }
  std::ifstream in(kGolden);
  ASSERT_TRUE(in) << kGolden << " missing; VSGRASP_REGENERATE_GOLDEN=1 writes it";
  const Json golden = Json::parse(in);
  for (const auto& [split, cells] : golden.items()) {
    if (!cells.is_object()) continue;
    for (const auto& [cell, setup] : cells.items())
      EXPECT_EQ(now[split][cell].dump(), setup.dump()) << "split " << split << ", cell " << cell;
  }
  EXPECT_EQ(now["hash"], golden["hash"])
      << "the suite hash moved: a cell, seed, count, scenario or the judge changed; "
         "raise the suite's version and regenerate (VSGRASP_REGENERATE_GOLDEN=1)";
}

TEST(Suite, CellsKeepTheirSeedsAndSplitsDiffer) {
  const Suite suite = load_suite(kSuite);
  const SuiteSplit& dev = find_split(suite, "dev");
  const SuiteSplit& test = find_split(suite, "test");
  EXPECT_EQ(test.episodes, 50);
  EXPECT_NE(cell_seed(suite.cells[0], dev), cell_seed(suite.cells[0], test));
  EXPECT_NE(cell_seed(suite.cells[0], test), cell_seed(suite.cells[1], test));
  EXPECT_EQ(load_suite(kSuite).hash, suite.hash);
}

class SuiteFile : public ::testing::Test {
 protected:
  fs::path dir = fs::temp_directory_path() / ("vsgrasp_suite_test_" + std::to_string(::getpid()));
  void SetUp() override { fs::create_directories(dir); }
  void TearDown() override { fs::remove_all(dir); }
  std::string write(const std::string& text) {
    const fs::path p = dir / "suite.yaml";
    std::ofstream(p) << text;
    return p.string();
  }
  std::string refusal(const std::string& text) {
    try {
      load_suite(write(text));
    } catch (const ScenarioError& e) {
      return e.what();
    }
    return "(accepted)";
  }
  std::string cell(const std::string& extra) {
    return "name: s\nsplits:\n  test: {seed: 1, episodes: 5}\ncells:\n  - name: a\n    scenario: " +
           assets_dir() + "/scenarios/paper.yaml\n" + extra;
  }
};

TEST_F(SuiteFile, RefusalsNameTheFileTheCellAndTheKey) {
  EXPECT_NE(refusal(cell("    colour: red\n")).find("key 'cells[0].colour': unknown key"), std::string::npos)
      << refusal(cell("    colour: red\n"));
  const std::string bad_set = refusal(cell("    set: [motion.speed_mps=7]\n"));
  EXPECT_NE(bad_set.find("cell 'a'"), std::string::npos) << bad_set;
  EXPECT_NE(bad_set.find("motion.speed_mps"), std::string::npos) << bad_set;
  EXPECT_NE(refusal(cell("  - name: a\n    scenario: x.yaml\n")).find("appears twice"), std::string::npos);
  EXPECT_NE(refusal("name: s\nsplits:\n  holdout: {seed: 1, episodes: 5}\ncells: []\n")
                .find("allowed here: dev, test"),
            std::string::npos);
  EXPECT_NE(refusal("name: s\nsplits:\n  test: {seed: 1}\n").find("'splits.test.episodes': missing"),
            std::string::npos);
  EXPECT_NE(refusal(": [").find("not valid YAML"), std::string::npos);
  const Suite ok = load_suite(write(cell("")));
  EXPECT_THROW(find_split(ok, "dev"), ScenarioError);
}

}  // namespace
}  // namespace vsgrasp::runs
