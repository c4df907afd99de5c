// `vsgrasp critic`: CSV (header from the FLL names, one row per grid point) and PNG beside it; errors.
#include <gtest/gtest.h>

#include <CLI/CLI.hpp>
#include <opencv2/imgcodecs.hpp>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "learning/fuzzy_critic.h"
#include "runs/cli/critic_command.h"
#include "runs/scenario/scenario_error.h"

namespace vsgrasp::runs {
namespace {

namespace fs = std::filesystem;
const std::string kAsset = std::string(VSGRASP_ASSETS_DIR) + "/critic/firl_critic.fll";

fs::path fresh_dir(const std::string& name) {
  const fs::path dir = fs::temp_directory_path() / name;
  fs::remove_all(dir);
  fs::create_directories(dir);
  return dir;
}

TEST(CriticCommand, WritesCsvAndPngThroughTheCli) {
  const fs::path dir = fresh_dir("vsgrasp_critic_cmd");
  const std::string csv = (dir / "surface.csv").string();
  CLI::App app("test");
  add_critic_command(app);
  std::vector<std::string> args = {"critic", "--rules", kAsset, "--grid", "21", "--out", csv};
  std::reverse(args.begin(), args.end());  // CLI11 takes the arguments reversed
  app.parse(args);

  std::ifstream in(csv);
  std::string header;
  std::getline(in, header);
  EXPECT_EQ(header, "e,de,r");
  learning::FuzzyCritic critic = learning::FuzzyCritic::from_file(kAsset);
  int rows = 0;
  for (std::string line; std::getline(in, line); ++rows) {
    std::stringstream s(line);
    double e, de, r;
    char c1, c2;
    ASSERT_TRUE(s >> e >> c1 >> de >> c2 >> r) << line;
    EXPECT_DOUBLE_EQ(r, critic.evaluate(e, de)) << line;
    if (rows == 0) {
      EXPECT_DOUBLE_EQ(e, 0.0);
      EXPECT_DOUBLE_EQ(de, -4.0);
    }
    if (rows == 21 * 21 - 1) {
      EXPECT_DOUBLE_EQ(e, 48.0);
      EXPECT_DOUBLE_EQ(de, 4.0);
    }
  }
  EXPECT_EQ(rows, 21 * 21);

  const cv::Mat png = cv::imread((dir / "surface.png").string());
  ASSERT_FALSE(png.empty());
  EXPECT_GT(png.cols, 400);
  EXPECT_GT(png.rows, 400);
  EXPECT_FALSE(fs::exists(csv + ".tmp"));
  fs::remove_all(dir);
}

TEST(CriticCommand, ArgumentAndFileErrors) {
  const fs::path dir = fresh_dir("vsgrasp_critic_err");
  const std::string csv = (dir / "s.csv").string();
  {
    CLI::App app("test");
    add_critic_command(app);
    std::vector<std::string> args = {"critic", "--grid", "1", "--out", csv};
    std::reverse(args.begin(), args.end());
    EXPECT_THROW(app.parse(args), CLI::ValidationError);
  }
  {
    CLI::App app("test");
    add_critic_command(app);
    std::vector<std::string> args = {"critic", "--rules", "/nonexistent.fll", "--out", csv};
    std::reverse(args.begin(), args.end());
    EXPECT_THROW(app.parse(args), CLI::ValidationError);
  }
  const std::string bad = (dir / "bad.fll").string();
  std::ofstream(bad) << "Engine: x\nInputVariable: e\n  range: 0 1\n  term: A Blob 1\n";
  try {
    write_critic_surface({bad, 5, csv});
    ADD_FAILURE() << "no error";
  } catch (const learning::FllError& ex) {
    EXPECT_EQ(ex.line(), 4) << ex.what();
    EXPECT_NE(std::string(ex.what()).find(bad), std::string::npos);
  }
  EXPECT_THROW(write_critic_surface({kAsset, 1, csv}), std::invalid_argument);
  // the output's folder is created when missing, but not below a regular file: bad input (exit 2)
  std::ofstream(dir / "a_file") << "x";
  EXPECT_THROW(write_critic_surface({kAsset, 5, (dir / "a_file" / "s.csv").string()}), ScenarioError);
  EXPECT_FALSE(fs::exists(csv));  // nothing half-written
  EXPECT_EQ(critic_png_path("a/b.csv"), "a/b.png");
  EXPECT_EQ(critic_png_path("a/b"), "a/b.png");
  fs::remove_all(dir);
}

}  // namespace
}  // namespace vsgrasp::runs
