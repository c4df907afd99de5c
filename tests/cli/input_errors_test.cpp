// Bad input to `vsgrasp run` fails early and cleanly: a bad scenario exits 2 naming the file, the key and
// the allowed range (docs/scenarios.md); an existing --out folder without --overwrite exits 2 and is left
// untouched; a bad --urdf exits non-zero naming the file and the problem; without a usable EGL the run
// stops with one message naming EGL and what to install or set. In every case no output folder (neither
// DIR nor DIR.partial) is created.
#include <gtest/gtest.h>

#include <algorithm>
#include <cctype>
#include <fstream>

#include "tests/support/cli_runner.h"

namespace vsgrasp::tests {
namespace {
namespace fs = std::filesystem;

std::string lower(std::string s) {
  std::transform(s.begin(), s.end(), s.begin(), [](unsigned char c) { return std::tolower(c); });
  return s;
}

bool contains_any(const std::string& text, const std::vector<std::string>& needles) {
  const std::string t = lower(text);
  return std::any_of(needles.begin(), needles.end(),
                     [&](const std::string& n) { return t.find(lower(n)) != std::string::npos; });
}

/// The scratch folder holds exactly `expected` (no output folder, no DIR.partial, nothing else).
void expect_only(const ScratchDir& dir, std::vector<std::string> expected, const CliResult& r) {
  std::vector<std::string> entries;
  for (const auto& e : fs::directory_iterator(dir.path())) entries.push_back(e.path().filename().string());
  std::sort(entries.begin(), entries.end());
  std::sort(expected.begin(), expected.end());
  EXPECT_EQ(entries, expected) << "the failed run left something behind\n" << r.describe();
}

void expect_no_crash(const CliResult& r) {
  ASSERT_TRUE(r.ran) << "could not start a shell";
  EXPECT_NE(r.exit_code, 124) << "timed out\n" << r.describe();
  EXPECT_LT(r.exit_code, 124) << "killed by a signal or timed out (crash?)\n" << r.describe();
}

// --- scenario files ----------------------------------------------------------------------------------

struct BadScenario {
  std::string name;  // test-case suffix
  std::string yaml;  // file contents ("" with missing = true: the file is not created)
  bool missing = false;
  std::vector<std::string> must_name;  // substrings stderr must contain besides the file name
};

/// ctest shows the case by this name (gtest_discover_tests puts the printed value in the test name).
void PrintTo(const BadScenario& c, std::ostream* os) { *os << c.name; }

class CliBadScenario : public ::testing::TestWithParam<BadScenario> {};

TEST_P(CliBadScenario, ExitsTwoNamingFileAndKeyAndCreatesNoOutput) {
  const BadScenario& c = GetParam();
  ScratchDir dir("scenario_" + c.name);
  const std::string file = "bad_" + c.name + ".yaml";
  if (!c.missing) write_file(dir / file, c.yaml);
  const CliResult r = run_cli(dir.path(), {"run", "--scenario", file, "--episodes", "1", "--out", "out"});
  expect_no_crash(r);
  EXPECT_EQ(r.exit_code, 2) << r.describe();
  EXPECT_NE(r.err.find(file), std::string::npos) << "stderr does not name the file\n" << r.describe();
  for (const auto& s : c.must_name)
    EXPECT_NE(r.err.find(s), std::string::npos) << "stderr lacks '" << s << "'\n" << r.describe();
  expect_only(dir, c.missing ? std::vector<std::string>{} : std::vector<std::string>{file}, r);
}

INSTANTIATE_TEST_SUITE_P(
    Cli, CliBadScenario,
    ::testing::Values(
        BadScenario{"unknown_key", "cube:\n  mass_kgg: 0.1\n", false, {"cube.mass_kgg", "mass_kg"}},
        BadScenario{
            "wrong_type", "cube:\n  mass_kg: heavy\n", false, {"cube.mass_kg", "[0.005, 2]", "heavy"}},
        BadScenario{"negative_speed",
                    "motion:\n  speed_mps: -0.01\n",
                    false,
                    {"motion.speed_mps", "[0, 0.2]", "-0.01"}},
        BadScenario{"nan", "cube:\n  friction: .nan\n", false, {"cube.friction", "[0.05, 3]"}},
        BadScenario{"nan_in_interval",
                    "workspace:\n  start_radius_m: {min: 0.45, max: .nan}\n",
                    false,
                    {"workspace.start_radius_m", "[0.3, 0.6]"}},
        BadScenario{"missing_file", "", true, {}}));

TEST(CliOutputFolder, ExistingFolderWithoutOverwriteExitsTwoAndIsUntouched) {
  ScratchDir dir("existing_out");
  fs::create_directories(dir / "out" / "episode_0000");
  write_file(dir / "out" / "results.jsonl", "previous run\n");
  write_file(dir / "out" / "episode_0000" / "trajectory.csv", "old,data\n");
  const auto before = list_files(dir / "out");
  const auto time_before = fs::last_write_time(dir / "out" / "results.jsonl");
  const CliResult r = run_cli(dir.path(), {"run", "--episodes", "1", "--out", "out"});
  expect_no_crash(r);
  EXPECT_EQ(r.exit_code, 2) << r.describe();
  EXPECT_NE(r.err.find("--overwrite"), std::string::npos) << "stderr should name the remedy\n"
                                                          << r.describe();
  EXPECT_NE(r.err.find("out"), std::string::npos) << r.describe();
  EXPECT_EQ(list_files(dir / "out"), before);
  EXPECT_EQ(read_file(dir / "out" / "results.jsonl"), "previous run\n");
  EXPECT_EQ(read_file(dir / "out" / "episode_0000" / "trajectory.csv"), "old,data\n");
  EXPECT_EQ(fs::last_write_time(dir / "out" / "results.jsonl"), time_before);
  expect_only(dir, {"out"}, r);
}

// --- robot descriptions ------------------------------------------------------------------------------

/// The project's URDF text ("" if unreadable: the cases that edit it then fail with a message).
std::string project_urdf() {
  try {
    return read_file(std::string(VSGRASP_ASSETS_DIR) + "/rvm2/rvm2.urdf");
  } catch (const std::exception&) {
    return "";
  }
}

/// The project's URDF with the first `from` after `anchor` replaced by `to` ("" if not found).
std::string urdf_edit(const std::string& anchor, const std::string& from, const std::string& to) {
  std::string s = project_urdf();
  const size_t a = s.find(anchor);
  const size_t at = a == std::string::npos ? a : s.find(from, a);
  if (at == std::string::npos) return "";
  return s.replace(at, from.size(), to);
}

/// The project's URDF without the <limit .../> of joint3_elbow.
std::string urdf_without_elbow_limit() {
  std::string s = project_urdf();
  const size_t joint = s.find("<joint name=\"joint3_elbow\"");
  const size_t limit = s.find("<limit", joint);
  const size_t end = s.find("/>", limit);
  if (joint == std::string::npos || limit == std::string::npos || end == std::string::npos) return "";
  return s.erase(limit, end + 2 - limit);
}

/// The project's URDF plus a joint that gives forearm_link a second parent (a loop: not a tree).
std::string urdf_with_loop() {
  std::string s = project_urdf();
  const size_t end = s.rfind("</robot>");
  if (end == std::string::npos) return "";
  return s.insert(end,
                  "  <joint name=\"loop_joint\" type=\"fixed\">\n    <parent link=\"hand_link\"/>\n"
                  "    <child link=\"forearm_link\"/>\n  </joint>\n");
}

struct BadUrdf {
  std::string name;
  std::string xml;  // "" and missing: not created
  bool missing = false;
  std::vector<std::string> problem;  // stderr must contain one of these (case-insensitive)
};

void PrintTo(const BadUrdf& c, std::ostream* os) { *os << c.name; }

class CliBadUrdf : public ::testing::TestWithParam<BadUrdf> {};

TEST_P(CliBadUrdf, FailsNamingFileAndProblemAndCreatesNoOutput) {
  const BadUrdf& c = GetParam();
  ScratchDir dir("urdf_" + c.name);
  const std::string file = "bad_" + c.name + ".urdf";
  if (!c.missing) {
    ASSERT_FALSE(c.xml.empty()) << "the project URDF no longer has the element this case edits";
    write_file(dir / file, c.xml);
  }
  const CliResult r = run_cli(dir.path(), {"run", "--urdf", file, "--episodes", "1", "--out", "out"});
  expect_no_crash(r);
  EXPECT_NE(r.exit_code, 0) << r.describe();
  EXPECT_NE(r.err.find(file), std::string::npos) << "stderr does not name the file\n" << r.describe();
  EXPECT_TRUE(contains_any(r.err, c.problem))
      << "stderr does not name the problem (one of: " << ::testing::PrintToString(c.problem) << ")\n"
      << r.describe();
  expect_only(dir, c.missing ? std::vector<std::string>{} : std::vector<std::string>{file}, r);
}

INSTANTIATE_TEST_SUITE_P(
    Cli, CliBadUrdf,
    ::testing::Values(
        BadUrdf{"missing_file", "", true, {"cannot open", "not found", "no such file", "does not exist"}},
        BadUrdf{"malformed_xml",
                project_urdf().substr(0, std::min<size_t>(3000, project_urdf().size() / 2)),
                false,
                {"xml"}},
        BadUrdf{"revolute_without_limit", urdf_without_elbow_limit(), false, {"<limit>", "limit"}},
        BadUrdf{"not_a_tree", urdf_with_loop(), false, {"not a tree", "two parent"}},
        // urdfdom cannot parse it, logs, drops the collision element and goes on: an error here
        BadUrdf{"collision_box_inf",
                urdf_edit("<link name=\"hand_link\">", "0.09 0.04\"/></geometry>\n    </collision>",
                          "inf 0.04\"/></geometry>\n    </collision>"),
                false,
                {"could not parse", "collision"}},
        BadUrdf{"origin_3e39",
                urdf_edit("<joint name=\"joint3_elbow\"", "<origin xyz=\"", "<origin xyz=\"3.4e39 "),
                false,
                {"joint3_elbow", "xyz"}},
        BadUrdf{"negative_damping",
                urdf_edit("<joint name=\"joint3_elbow\"", "damping=\"", "damping=\"-1e308 "),
                false,
                {"damping"}},
        BadUrdf{"upper_limit_1e308",
                urdf_edit("<joint name=\"joint3_elbow\"", "upper=\"", "upper=\"1e308"),
                false,
                {"upper"}}));

// --- strict flags and scenario keys ----------------------------------------------------------------------

struct BadArgs {
  std::string name;
  std::vector<std::string> args;
  std::string yaml;  // written to s.yaml when not empty (pass "s.yaml" in args)
  std::vector<std::string> must_name;
};
void PrintTo(const BadArgs& c, std::ostream* os) { *os << c.name; }

class CliStrictInput : public ::testing::TestWithParam<BadArgs> {};

TEST_P(CliStrictInput, ExitsTwoNamingTheProblem) {
  const BadArgs& c = GetParam();
  ScratchDir dir("strict_" + c.name);
  if (!c.yaml.empty()) write_file(dir / "s.yaml", c.yaml);
  const CliResult r = run_cli(dir.path(), c.args);
  expect_no_crash(r);
  EXPECT_EQ(r.exit_code, 2) << r.describe();
  for (const auto& s : c.must_name)
    EXPECT_NE(r.err.find(s), std::string::npos) << "stderr lacks '" << s << "'\n" << r.describe();
  EXPECT_FALSE(fs::exists(dir / "out")) << r.describe();
  EXPECT_FALSE(fs::exists(dir / "out.partial")) << r.describe();
}

INSTANTIATE_TEST_SUITE_P(
    Cli, CliStrictInput,
    ::testing::Values(BadArgs{"hold_s_zero",
                              {"run", "--scenario", "s.yaml", "--episodes", "1", "--out", "out"},
                              "grasp:\n  hold_s: 0\n",
                              {"grasp.hold_s", "[0.5, 30]"}},
                      BadArgs{"duplicate_key",
                              {"run", "--scenario", "s.yaml", "--episodes", "1", "--out", "out"},
                              "motion: {speed_mps: 0.01, speed_mps: 0.02}\n",
                              {"motion.speed_mps", "appears twice", "lines 1 and 1"}},
                      BadArgs{"duplicate_section",
                              {"run", "--scenario", "s.yaml", "--episodes", "1", "--out", "out"},
                              "cube:\n  mass_kg: 0.1\ncube:\n  mass_kg: 0.2\n",
                              {"'cube' appears twice (lines 1 and 3)"}},
                      BadArgs{"speed_nan",
                              {"run", "--speed-mps", "nan", "--episodes", "1", "--out", "out"},
                              "",
                              {"--speed-mps", "nan"}},
                      BadArgs{"speed_inf",
                              {"run", "--speed-mps", "inf", "--episodes", "1", "--out", "out"},
                              "",
                              {"--speed-mps"}},
                      BadArgs{"negative_seed",
                              {"run", "--seed", "-5", "--episodes", "1", "--out", "out"},
                              "",
                              {"--seed", "whole number from 0 to 18446744073709551615"}},
                      BadArgs{"seed_above_64_bits",
                              {"train", "--seed", "18446744073709551616", "--episodes", "1", "--out", "out"},
                              "",
                              {"--seed", "'18446744073709551616' is not a seed"}},
                      BadArgs{"unknown_subcommand",
                              {"evalx", "--out", "out"},
                              "",
                              {"unknown subcommand 'evalx'", "run, train"}},
                      BadArgs{"critic_bad_rules",
                              {"critic", "--rules", "s.yaml", "--out", "out/c.csv"},
                              "Engine: broken\nInputVariable: e\n  range: 0 nan\n",
                              {"s.yaml"}}));

// --- no usable EGL -----------------------------------------------------------------------------------

struct NoEgl {
  std::string name;
  std::string env;  // prefix for the shell command
};

void PrintTo(const NoEgl& c, std::ostream* os) { *os << c.name; }

class CliNoEgl : public ::testing::TestWithParam<NoEgl> {};

TEST_P(CliNoEgl, FailsWithOneEglMessageNoCrashNoOutput) {
  ScratchDir dir("no_egl_" + GetParam().name);
  const CliResult r = run_cli(dir.path(), {"run", "--episodes", "1", "--out", "out"}, GetParam().env, 60);
  expect_no_crash(r);
  EXPECT_NE(r.exit_code, 0) << "the run started without EGL?\n" << r.describe();
  // one message from vsgrasp (Mesa may add its own "libEGL warning" lines)
  int messages = 0;
  std::string message;
  for (size_t at = 0; (at = r.err.find("vsgrasp:", at)) != std::string::npos; at += 8) {
    if (at == 0 || r.err[at - 1] == '\n') ++messages, message = r.err.substr(at, r.err.find('\n', at) - at);
  }
  EXPECT_EQ(messages, 1) << r.describe();
  EXPECT_NE(message.find("EGL"), std::string::npos) << "the message does not name EGL\n" << r.describe();
  EXPECT_NE(message.find("apt-get install"), std::string::npos) << "no package to install\n" << r.describe();
  EXPECT_NE(message.find("__EGL_VENDOR_LIBRARY_FILENAMES"), std::string::npos) << "no variable to set\n"
                                                                               << r.describe();
  expect_only(dir, {}, r);
}

// Either variant alone stops Mesa here (checked: glvnd offers no vendor at all / Mesa's EGL finds no
// swrast DRI driver, eglInitialize 0x3001 on every candidate).
INSTANTIATE_TEST_SUITE_P(
    Cli, CliNoEgl,
    ::testing::Values(NoEgl{"vendor_file_missing", "__EGL_VENDOR_LIBRARY_FILENAMES=/nonexistent.json "},
                      NoEgl{"dri_drivers_missing",
                            "__EGL_VENDOR_LIBRARY_FILENAMES=/usr/share/glvnd/egl_vendor.d/50_mesa.json "
                            "LIBGL_DRIVERS_PATH=/nonexistent GALLIUM_DRIVER=llvmpipe "}));

}  // namespace
}  // namespace vsgrasp::tests
