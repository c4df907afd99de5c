// Fuzzy critic: hand-computed Mamdani max-min / centroid cases, an independent re-implementation of the
// asset's inference, FLL round trip, malformed FLL errors with line and reason.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <random>
#include <string>

#include "learning/fuzzy_critic.h"

namespace vsgrasp::learning {
namespace {

const std::string kAsset = std::string(VSGRASP_ASSETS_DIR) + "/critic/firl_critic.fll";

// One input e ∈ [0, 10] (LOW falls 1→0, HIGH rises 0→1), one output r ∈ [0, 1] (BAD falls, GOOD rises).
std::string one_input_engine(int resolution) {
  return "Engine: hand\n"
         "InputVariable: e\n  enabled: true\n  range: 0 10\n"
         "  term: LOW Triangle 0 0 10\n  term: HIGH Triangle 0 10 10\n"
         "OutputVariable: r\n  enabled: true\n  range: 0 1\n  aggregation: Maximum\n"
         "  defuzzifier: Centroid " +
         std::to_string(resolution) +
         "\n  default: nan\n"
         "  term: BAD Triangle 0 0 1\n  term: GOOD Triangle 0 1 1\n"
         "RuleBlock: rb\n  conjunction: Minimum\n  implication: Minimum\n  activation: General\n"
         "  rule: if e is LOW then r is GOOD\n  rule: if e is HIGH then r is BAD\n";
}

TEST(FuzzyCritic, HandComputedMidpointCentroidResolution4) {
  // e = 2: LOW = 0.8, HIGH = 0.2. Samples x = 0.125, 0.375, 0.625, 0.875 (midpoints of 4 intervals).
  // GOOD clipped at 0.8: 0.125 0.375 0.625 0.8; BAD clipped at 0.2: 0.2 0.2 0.2 0.125.
  // max: 0.2 0.375 0.625 0.8 → Σμ = 2.0, Σxμ = 0.025 + 0.140625 + 0.390625 + 0.7 = 1.25625.
  FuzzyCritic critic = FuzzyCritic::from_string(one_input_engine(4));
  EXPECT_NEAR(critic.evaluate(std::vector<double>{2.0}), 1.25625 / 2.0, 1e-12);
}

TEST(FuzzyCritic, HandComputedContinuousCentroid) {
  // Same engine, e = 2, fine resolution → the continuous centre of area.
  // μ(x) = 0.2 on [0, 0.2], x on [0.2, 0.8], 0.8 on [0.8, 1]:
  // area = 0.04 + 0.30 + 0.16 = 0.5; moment = 0.004 + 0.168 + 0.144 = 0.316 → 0.632.
  FuzzyCritic critic = FuzzyCritic::from_string(one_input_engine(100000));
  EXPECT_NEAR(critic.evaluate(std::vector<double>{2.0}), 0.632, 1e-6);
  // e = 5: both terms 0.5, the aggregate is symmetric about 0.5.
  EXPECT_NEAR(critic.evaluate(std::vector<double>{5.0}), 0.5, 1e-9);
  // e = 10: only HIGH (1.0) fires → BAD unclipped, centroid of Triangle(0, 0, 1) = 1/3.
  EXPECT_NEAR(critic.evaluate(std::vector<double>{10.0}), 1.0 / 3.0, 1e-6);
}

TEST(FuzzyCritic, HandComputedTwoInputsMinConjunctionMaxAggregation) {
  const std::string fll =
      "Engine: two\n"
      "InputVariable: a\n  range: 0 10\n  term: LO Triangle 0 0 10\n  term: HI Triangle 0 10 10\n"
      "InputVariable: b\n  range: 0 10\n  term: LO Triangle 0 0 10\n  term: HI Triangle 0 10 10\n"
      "OutputVariable: r\n  range: 0 1\n  aggregation: Maximum\n  defuzzifier: Centroid 100000\n"
      "  default: nan\n  term: BAD Triangle 0 0 1\n  term: GOOD Triangle 0 1 1\n"
      "RuleBlock: rb\n  conjunction: Minimum\n  implication: Minimum\n  activation: General\n"
      "  rule: if a is HI and b is HI then r is GOOD\n"
      "  rule: if a is LO then r is GOOD\n"
      "  rule: if b is LO then r is BAD\n";
  FuzzyCritic critic = FuzzyCritic::from_string(fll);
  // a = 3: LO 0.7, HI 0.3; b = 6: LO 0.4, HI 0.6. Rule 1: min(0.3, 0.6) = 0.3; rule 2: 0.7 → GOOD at
  // max(0.3, 0.7) = 0.7 (a sum would give 1.0); rule 3: BAD at 0.4.
  // μ = 0.4 on [0, 0.4], x on [0.4, 0.7], 0.7 on [0.7, 1]: area = 0.16 + 0.165 + 0.21 = 0.535,
  // moment = 0.032 + 0.093 + 0.1785 = 0.3035.
  EXPECT_NEAR(critic.evaluate(3.0, 6.0), 0.3035 / 0.535, 1e-6);
  // a = 0, b = 10: rule 2 alone (GOOD 1.0) → centroid of Triangle(0, 1, 1) = 2/3.
  EXPECT_NEAR(critic.evaluate(0.0, 10.0), 2.0 / 3.0, 1e-6);
}

TEST(FuzzyCritic, AssetHandCases) {
  FuzzyCritic critic = FuzzyCritic::from_file(kAsset);
  ASSERT_EQ(critic.inputs().size(), 2u);
  EXPECT_EQ(critic.inputs()[0].name, "e");
  EXPECT_EQ(critic.inputs()[1].name, "de");
  EXPECT_EQ(critic.output().name, "r");
  EXPECT_EQ(critic.rule_count(), 35);
  // e = 8 (SA 0.5, MM 0.5), de = -0.2 (NVS 0.5, ZE 0.5): SA·NVS→GD, SA·ZE→GD, MM·NVS→GD, MM·ZE→BD,
  // all at 0.5. GD and BD clipped at 0.5 are mirror images about 0 and the midpoint grid over [-1, 1] is
  // symmetric → r = 0.
  EXPECT_NEAR(critic.evaluate(8.0, -0.2), 0.0, 1e-9);
  // e = 4 (SA 1), de = -4 (NL 1): SA·NL → VG alone at 1: VG = Triangle(1/3, 1, 1) on 100 midpoints of
  // [-1, 1]: x_i = -1 + 0.02 (i + 0.5); compare with the sum written out.
  double area = 0, moment = 0;
  for (int i = 0; i < 100; ++i) {
    const double x = -1.0 + 0.02 * (i + 0.5);
    const double mu = x <= 1.0 / 3.0 ? 0.0 : (x - 1.0 / 3.0) / (2.0 / 3.0);
    area += mu;
    moment += x * mu;
  }
  EXPECT_NEAR(critic.evaluate(4.0, -4.0), moment / area, 1e-9);
  EXPECT_NEAR(critic.evaluate(4.0, -4.0), (1.0 / 3.0 + 1.0 + 1.0) / 3.0, 1e-3);  // continuous centroid
  // lock-range: e beyond 48 px is clamped to 48
  EXPECT_DOUBLE_EQ(critic.evaluate(500.0, 1.0), critic.evaluate(48.0, 1.0));
}

// Independent implementation of the asset's inference (triangles, min, min, max, midpoint centroid).
double tri(double x, double a, double b, double c) {
  if (x < a || x > c) return 0.0;
  if (x == b) return 1.0;
  return x < b ? (x - a) / (b - a) : (c - x) / (c - b);
}

TEST(FuzzyCritic, AssetMatchesIndependentMaxMinCentroid) {
  const double e_terms[5][3] = {{0, 0, 4}, {0, 4, 12}, {4, 12, 24}, {12, 24, 48}, {24, 48, 48}};
  const double de_terms[7][3] = {{-4, -4, -1.5}, {-4, -1.5, -0.4}, {-1.5, -0.4, 0}, {-0.4, 0, 0.4},
                                 {0, 0.4, 1.5},  {0.4, 1.5, 4},    {1.5, 4, 4}};
  const double t3 = 1.0 / 3.0;
  const double r_terms[4][3] = {{-1, -1, -t3}, {-1, -t3, t3}, {-t3, t3, 1}, {t3, 1, 1}};  // VB BD GD VG
  enum { VB, BD, GD, VG };
  const int table[5][7] = {{VG, VG, VG, VG, GD, GD, BD},
                           {VG, VG, GD, GD, GD, BD, BD},
                           {VG, GD, GD, BD, BD, BD, VB},
                           {GD, GD, BD, BD, VB, VB, VB},
                           {GD, BD, BD, VB, VB, VB, VB}};
  FuzzyCritic critic = FuzzyCritic::from_file(kAsset);
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> ue(0.0, 48.0), ude(-4.0, 4.0);
  for (int trial = 0; trial < 200; ++trial) {
    const double e = ue(rng), de = ude(rng);
    double act[4] = {0, 0, 0, 0};
    for (int i = 0; i < 5; ++i)
      for (int j = 0; j < 7; ++j) {
        const double w = std::min(tri(e, e_terms[i][0], e_terms[i][1], e_terms[i][2]),
                                  tri(de, de_terms[j][0], de_terms[j][1], de_terms[j][2]));
        act[table[i][j]] = std::max(act[table[i][j]], w);
      }
    double area = 0, moment = 0;
    for (int s = 0; s < 100; ++s) {
      const double x = -1.0 + 2.0 * (s + 0.5) / 100.0;
      double mu = 0;
      for (int t = 0; t < 4; ++t)
        mu = std::max(mu, std::min(act[t], tri(x, r_terms[t][0], r_terms[t][1], r_terms[t][2])));
      area += mu;
      moment += x * mu;
    }
    EXPECT_NEAR(critic.evaluate(e, de), moment / area, 1e-9) << "e=" << e << " de=" << de;
  }
}

TEST(FuzzyCritic, FllRoundTrip) {
  FuzzyCritic a = FuzzyCritic::from_file(kAsset);
  const std::string text = a.to_fll();
  FuzzyCritic b = FuzzyCritic::from_string(text);
  EXPECT_EQ(b.to_fll(), text);  // load → save → load gives the same engine, term for term
  const std::string path = (std::filesystem::temp_directory_path() / "vsgrasp_critic_roundtrip.fll").string();
  b.save(path);
  FuzzyCritic c = FuzzyCritic::from_file(path);
  EXPECT_EQ(c.to_fll(), text);
  for (double e = 0; e <= 48; e += 1.7)
    for (double de = -4; de <= 4; de += 0.37) EXPECT_EQ(a.evaluate(e, de), c.evaluate(e, de));
  // a breakpoint that 3 decimals would round survives (fuzzylite's own default)
  EXPECT_NE(text.find("0.33333333333333331"), std::string::npos);
  std::filesystem::remove(path);
}

struct Malformed {
  const char* name;
  std::string text;
  int line;
  const char* reason_part;
};

TEST(FuzzyCritic, MalformedFllReportsLineAndReason) {
  const std::string head = "Engine: bad\nInputVariable: e\n  range: 0 1\n";  // lines 1-3
  const std::string tail =
      "OutputVariable: r\n  range: 0 1\n  defuzzifier: Centroid 100\n  aggregation: Maximum\n"
      "  term: G Triangle 0 1 1\nRuleBlock: rb\n  conjunction: Minimum\n  implication: Minimum\n"
      "  rule: if e is A then r is G\n";
  const std::vector<Malformed> cases = {
      {"unknown term class", head + "  term: A Triangel 0 0 1\n" + tail, 4, "Triangel"},
      {"too few parameters", head + "  term: A Triangle 0 1\n" + tail, 4, "requires <3> parameters"},
      {"not a number", head + "  term: A Triangle 0 x 1\n" + tail, 4, "<x>"},
      {"unknown key", head + "  term: A Triangle 0 0 1\n  rnage: 0 1\n" + tail, 5, "rnage"},
      {"rule with unknown term",
       head + "  term: A Triangle 0 0 1\n" + tail + "  rule: if e is C then r is G\n", 14, "<C>"},
  };
  for (const Malformed& m : cases) {
    try {
      FuzzyCritic::from_string(m.text, "bad.fll");
      ADD_FAILURE() << m.name << ": no error";
    } catch (const FllError& ex) {
      EXPECT_EQ(ex.line(), m.line) << m.name << ": " << ex.what();
      EXPECT_NE(ex.reason().find(m.reason_part), std::string::npos) << m.name << ": " << ex.what();
      EXPECT_EQ(std::string(ex.what()).rfind("bad.fll:" + std::to_string(m.line) + ": ", 0), 0u) << ex.what();
    }
  }
}

TEST(FuzzyCritic, MissingFileAndStructuralErrors) {
  try {
    FuzzyCritic::from_file("/nonexistent/rules.fll");
    ADD_FAILURE() << "no error";
  } catch (const FllError& ex) {
    EXPECT_NE(std::string(ex.what()).find("/nonexistent/rules.fll"), std::string::npos);
  }
  // no output variable
  EXPECT_THROW(
      FuzzyCritic::from_string("Engine: x\nInputVariable: e\n  range: 0 1\n  term: A Triangle 0 0 1\n"),
      FllError);
  FuzzyCritic critic = FuzzyCritic::from_file(kAsset);
  EXPECT_THROW(critic.evaluate(std::vector<double>{1.0}), std::invalid_argument);
}

}  // namespace
}  // namespace vsgrasp::learning
