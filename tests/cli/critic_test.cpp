// `vsgrasp critic` evaluates the FIRL critic's rule base on an N x N grid: the CSV's header names the
// FLL's two input variables and its output (e,de,r for assets/critic/firl_critic.fll), the grid spans
// both input ranges end to end, every value lies in the output range, and a PNG is written beside it.
#include <gtest/gtest.h>

#include <cmath>
#include <set>
#include <sstream>

#include "tests/support/cli_runner.h"

namespace vsgrasp::tests {
namespace {
namespace fs = std::filesystem;

struct FllVariable {
  std::string name;
  double minimum = NAN, maximum = NAN;
};

/// InputVariable/OutputVariable names and ranges, in file order, from the FLL text.
void parse_fll(const fs::path& path, std::vector<FllVariable>* inputs, std::vector<FllVariable>* outputs) {
  std::vector<FllVariable>* current = nullptr;
  for (const auto& raw : read_lines(path)) {
    std::istringstream line(raw);
    std::string key;
    line >> key;
    if (key == "InputVariable:" || key == "OutputVariable:") {
      current = key == "InputVariable:" ? inputs : outputs;
      current->push_back({});
      line >> current->back().name;
    } else if (key == "range:" && current) {
      line >> current->back().minimum >> current->back().maximum;
    } else if (!key.empty() && key.back() == ':' && raw.front() != ' ') {
      current = nullptr;  // another top-level section: RuleBlock:, Engine:, ...
    }
  }
}

TEST(CliCritic, WritesElevenByElevenGridCsvAndPngBeside) {
  ScratchDir dir("critic");
  const fs::path rules = fs::path(VSGRASP_ASSETS_DIR) / "critic" / "firl_critic.fll";
  std::vector<FllVariable> in, out;
  parse_fll(rules, &in, &out);
  ASSERT_EQ(in.size(), 2u) << rules;
  ASSERT_EQ(out.size(), 1u) << rules;
  const CliResult r =
      run_cli(dir.path(), {"critic", "--rules", rules.string(), "--grid", "11", "--out", "X.csv"});
  ASSERT_EQ(r.exit_code, 0) << r.describe();

  const auto lines = read_lines(dir / "X.csv");
  ASSERT_FALSE(lines.empty());
  EXPECT_EQ(lines[0], in[0].name + "," + in[1].name + "," + out[0].name) << "header vs the FLL's variables";
  EXPECT_EQ(lines[0], "e,de,r") << "the documented header of the shipped critic";
  ASSERT_EQ(lines.size(), 1u + 121u) << "expected a header and 11 x 11 rows";
  std::set<double> es, des;
  for (size_t i = 1; i < lines.size(); ++i) {
    const auto f = split_csv(lines[i]);
    ASSERT_EQ(f.size(), 3u) << "row " << i << ": " << lines[i];
    const double e = std::stod(f[0]), de = std::stod(f[1]), v = std::stod(f[2]);
    ASSERT_TRUE(std::isfinite(e) && std::isfinite(de) && std::isfinite(v)) << "row " << i << ": " << lines[i];
    EXPECT_GE(e, in[0].minimum - 1e-9);
    EXPECT_LE(e, in[0].maximum + 1e-9);
    EXPECT_GE(de, in[1].minimum - 1e-9);
    EXPECT_LE(de, in[1].maximum + 1e-9);
    EXPECT_GE(v, out[0].minimum - 1e-9) << "row " << i;
    EXPECT_LE(v, out[0].maximum + 1e-9) << "row " << i;
    es.insert(e);
    des.insert(de);
  }
  ASSERT_EQ(es.size(), 11u) << "11 distinct " << in[0].name << " values";
  ASSERT_EQ(des.size(), 11u) << "11 distinct " << in[1].name << " values";
  EXPECT_NEAR(*es.begin(), in[0].minimum, 1e-9);
  EXPECT_NEAR(*es.rbegin(), in[0].maximum, 1e-9);
  EXPECT_NEAR(*des.begin(), in[1].minimum, 1e-9);
  EXPECT_NEAR(*des.rbegin(), in[1].maximum, 1e-9);

  ASSERT_TRUE(fs::exists(dir / "X.png")) << "no PNG beside X.csv";
  const std::string png = read_file(dir / "X.png");
  ASSERT_GT(png.size(), 8u);
  EXPECT_EQ(png.substr(0, 8), std::string("\x89PNG\r\n\x1a\n", 8)) << "X.png is not a PNG";
}

}  // namespace
}  // namespace vsgrasp::tests
