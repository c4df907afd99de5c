// Bad input to run / merge / config: each case exits 2 with a message naming the thing and
// the fix, and leaves every file in the folder as it was (nothing half-written, nothing removed).
#include <gtest/gtest.h>

#include <fcntl.h>
#include <sys/file.h>
#include <sys/stat.h>
#include <unistd.h>

#include <algorithm>
#include <map>

#include "tests/support/cli_runner.h"

namespace vsgrasp::tests {
namespace {
namespace fs = std::filesystem;

/// A 2-episode oracle run with seed 1 into `out`; `extra` may give its own --episodes / --seed.
std::vector<std::string> oracle(const std::string& out, std::vector<std::string> extra) {
  std::vector<std::string> a = {"run", "--controller", "oracle", "--quiet", "--out", out};
  for (const char* flag : {"--episodes", "--seed"})
    if (std::find(extra.begin(), extra.end(), flag) == extra.end())
      a.insert(a.end(), {flag, flag[2] == 'e' ? "2" : "1"});
  a.insert(a.end(), extra.begin(), extra.end());
  return a;
}

/// Every file under `root` (hidden test-runner captures aside) with its bytes.
std::map<std::string, std::string> snapshot(const fs::path& root) {
  std::map<std::string, std::string> files;
  for (const auto& f : list_files(root))
    if (f.rfind(".cli_", 0) != 0) files[f] = read_file(root / f);
  return files;
}

struct BadRun {
  std::string name;
  std::vector<std::string> args;
  std::vector<std::string> must_name;  // substrings of stderr
  std::string env = "";                // environment prefix
};

const std::string kEnvShard = "SLURM_ARRAY_TASK_COUNT=2 SLURM_ARRAY_TASK_ID=";

const std::vector<BadRun>& bad_runs() {
  static const std::vector<BadRun> cases = {

      BadRun{"JobsNegative", oracle("x", {"--jobs", "-1"}), {"--jobs"}},
      BadRun{"JobsTooMany", oracle("x", {"--jobs", "1000"}), {"--jobs"}},
      BadRun{"JobsNotANumber", oracle("x", {"--jobs", "two"}), {"--jobs"}},
      BadRun{"ShardIndexTooLarge", oracle("x", {"--shard", "2/2"}), {"--shard", "[0, N)"}},
      BadRun{"ShardNoSlash", oracle("x", {"--shard", "1"}), {"--shard", "i/N"}},
      BadRun{"ShardNotNumbers", oracle("x", {"--shard", "a/b"}), {"--shard", "i/N"}},
      BadRun{"ShardCountZero", oracle("x", {"--shard", "0/0"}), {"--shard"}},
      BadRun{"ShardNegative", oracle("x", {"--shard", "-1/2"}), {"--shard"}},
      BadRun{"SlurmIdNotANumber", oracle("x", {}), {"SLURM_ARRAY_TASK_ID=x", "--shard"}, kEnvShard + "x "},
      BadRun{
          "SlurmIdOutsideTheArray", oracle("x", {}), {"SLURM_ARRAY_TASK_ID=7", "--array"}, kEnvShard + "7 "},
      BadRun{"SetOutOfRange", oracle("x", {"--set", "motion.speed_mps=9"}), {"motion.speed_mps", "[0, 0.2]"}},
      BadRun{"FieldOfViewTooNarrowForTheReference",
             oracle("x", {"--set", "camera.fov_y_deg=10"}),
             {"camera.fov_y_deg 10", "cannot see the whole top face", "widen the field of view"}},
      BadRun{"StartBandOutsideTheReachBand",
             oracle("x", {"--set", "workspace.start_radius_m={min: 0.4, max: 0.5}"}),
             {"'workspace.start_radius_m' {min: 0.4, max: 0.5}", "{min: 0.41, max: 0.53}"}},
      BadRun{
          "ShuttleWithAZeroWidthBand",
          oracle("x", {"--set", "workspace={boundary: shuttle, reach_azimuth_deg: 0, start_azimuth_deg: 0}"}),
          {"boundary shuttle", "stroke of 2 cm"}},
      BadRun{"AccelerationTooHighForThePathCheck",
             oracle("x", {"--set", "motion={type: accel, accel_mps2: 0.1}"}),
             {"no cube path", "motion.accel_mps2"}},
      BadRun{"UrdfWaistNarrowerThanTheSearch",
             oracle("x", {"--urdf", "narrow_waist.urdf", "--set",
                          "workspace.start_azimuth_deg={min: -60, max: 60}"}),
             {"the search sweeps", "-65 deg", "joint1_waist", "narrow_waist.urdf"}},
      BadRun{"UrdfHomePoseInTheCube",
             oracle("x", {"--urdf", "long_forearm.urdf"}),
             {"long_forearm.urdf", "home pose", "fingertips", "hit the cube"}},
      BadRun{"UrdfWristUnder90Degrees",
             oracle("x", {"--urdf", "narrow_wrist.urdf"}),
             {"joint5_wrist_roll", "spans less than 90 deg", "narrow_wrist.urdf"}},
      BadRun{"ResumeWithAnotherSet",
             oracle("done", {"--resume", "done", "--set", "cube.mass_kg=0.2"}),
             {"another run configuration", "scenario key cube.mass_kg: 0.1 in done, 0.2 in this command"}},
      BadRun{"SetBelowTheSmallestDouble",
             oracle("x", {"--set", "motion.speed_mps=1e-400"}),
             {"motion.speed_mps", "'1e-400'", "would read as 0"}},
      BadRun{"SetUnknownKey", oracle("x", {"--set", "motion.sped_mps=0.01"}), {"motion.sped_mps", "allowed"}},
      BadRun{"SetUnknownSection", oracle("x", {"--set", "moton.speed_mps=0.01"}), {"moton", "allowed"}},
      BadRun{"SetWithoutValue", oracle("x", {"--set", "motion.speed_mps"}), {"KEY=VALUE"}},
      BadRun{"SetNotYaml", oracle("x", {"--set", "motion.speed_mps={"}), {"not valid YAML"}},
      BadRun{"NegativeExposure",
             oracle("x", {"--set", "camera.exposure_s=-0.01"}),
             {"camera.exposure_s", "[0, 0.1]"}},
      BadRun{"DistortionThatFolds",
             oracle("x", {"--set", "camera.distortion=[-0.8, 0, 0, 0, 0]"}),
             {"camera.distortion", "folds"}},
      BadRun{
          "UnknownLighting", oracle("x", {"--set", "scene.lighting=hdr"}), {"scene.lighting", "flat, lit"}},
      BadRun{"SetIntoAValue",
             oracle("x", {"--set", "camera.width=640", "--set", "camera.width.x=1"}),
             {"camera.width", "not a section"}},
      BadRun{"ResumeOtherSeed",
             oracle("half", {"--seed", "2", "--resume", "half"}),
             {"another run configuration", "seed: 1", "command_line"}},
      BadRun{"ResumeOtherEpisodes", oracle("half", {"--episodes", "3", "--resume", "half"}), {"episodes: 2"}},
      BadRun{"ResumeOtherShard", oracle("half", {"--shard", "0/2", "--resume", "half"}), {"shard: 0/1"}},
      BadRun{"ResumeOtherScenario",
             oracle("half", {"--set", "motion.speed_mps=0.02", "--resume", "half"}),
             {"scenario_hash"}},
      BadRun{"ResumeAFinishedRunOfAnotherSeed",
             oracle("done", {"--seed", "3", "--resume", "done"}),
             {"another run configuration", "seed"}},
      BadRun{"ResumeAndOutDiffer", oracle("y", {"--resume", "half"}), {"--resume", "--out", "different"}},
      BadRun{"OutHoldsAnInterruptedRun",
             oracle("half", {}),
             {"interrupted run", "--resume half", "--overwrite"}},
      BadRun{"OutExists", oracle("done", {}), {"done", "--overwrite"}},
      BadRun{"OutUnderAFile", oracle("a_file/run", {}), {"a_file/run", "writable --out"}},
      BadRun{"MergeMissingShard", {"merge", "m", "s0"}, {"missing shard", "1/2"}},
      BadRun{"MergeShardTwice", {"merge", "m", "s0", "s0"}, {"given twice", "s0"}},
      BadRun{"MergeOtherSeed", {"merge", "m", "s0", "other1"}, {"not a shard of the same run", "seed"}},
      BadRun{"MergeUnshardedWithShard", {"merge", "m", "s0", "done"}, {"shard count"}},
      BadRun{"MergeShardNotFound", {"merge", "m", "s0", "nope"}, {"nope", "not found"}},
      BadRun{"MergeUnfinishedShard", {"merge", "m", "s0", "half"}, {"not finished", "--resume half"}},
      BadRun{"MergeIntoAShard", {"merge", "s0", "s0", "s1"}, {"is or holds the shard s0"}},
      BadRun{"MergeIntoAnExistingFolder", {"merge", "done", "s0", "s1"}, {"done", "--overwrite"}},
      BadRun{"MergeNoShards", {"merge", "m"}, {"shards"}},
      BadRun{"ConfigBadSet", {"config", "--set", "camera.width"}, {"KEY=VALUE"}},
      BadRun{"ConfigMissingFile", {"config", "nope.yaml"}, {"nope.yaml", "not found"}},
      BadRun{"SweepWithoutAList",
             {"sweep", "--set", "motion.speed_mps=0.01", "--out", "sw"},
             {"exactly one", "V1,V2"}},
      BadRun{"SweepBadValue",
             {"sweep", "--set", "motion.speed_mps=0.01,9", "--out", "sw"},
             {"motion.speed_mps=9", "[0, 0.2]"}},
      BadRun{"SweepUnknownController",
             {"sweep", "--controllers", "ibvs,pid", "--set", "motion.speed_mps=0.01,0.02", "--out", "sw"},
             {"pid"}},
      BadRun{"BadUrdf", oracle("x", {"--urdf", "nope.urdf"}), {"nope.urdf"}},
      // output folders named through "..", "." or a trailing slash, and folders vsgrasp did not write
      BadRun{"OutThroughDotDotIntoAnExistingFolder", oracle("y/../mine", {}), {"mine", "--overwrite"}},
      BadRun{"OverwriteAFolderOfYours",
             oracle("mine", {"--overwrite"}),
             {"mine", "not a vsgrasp output folder"}},
      BadRun{"OutIsTheCurrentFolder", oracle("x/..", {"--overwrite"}), {"x/..", "current folder"}},
      BadRun{"OutIsAParentFolder", oracle("..", {"--overwrite"}), {"current folder, one of its parents"}},
      BadRun{"OutIsEmpty", oracle("", {}), {"--out", "empty"}},
      BadRun{"ResumeAFolderOfYours",
             oracle("mine2", {"--resume", "mine2"}),
             {"mine2.partial", "not an interrupted `vsgrasp run`"}},
      BadRun{"ResumeATrainingCheckpoint",
             oracle("tr", {"--resume", "tr"}),
             {"tr.partial", "training checkpoint", "vsgrasp train"}},
      BadRun{
          "OutHoldsAFolderOfYours", oracle("mine2", {}), {"mine2.partial", "not an interrupted vsgrasp run"}},
      BadRun{"MergeIntoAShardThroughDotDot", {"merge", "y/../s0", "s0", "s1"}, {"is or holds the shard"}},
      BadRun{"MergeShardMissingAnEpisodeFolder",
             {"merge", "m", "s0", "s1_broken"},
             {"s1_broken", "episode_0001", "incomplete"}},
      BadRun{"SweepValueTwice",
             {"sweep", "--set", "motion.speed_mps=0.01,0.01", "--out", "sw"},
             {"'0.01' is listed twice"}},
      BadRun{
          "SweepTrailingComma", {"sweep", "--set", "motion.speed_mps=0.01,", "--out", "sw"}, {"empty value"}},
      BadRun{"SweepControllerTwice",
             {"sweep", "--controllers", "ibvs,ibvs", "--set", "motion.speed_mps=0.01,0.02", "--out", "sw"},
             {"'ibvs' is listed twice"}},
      BadRun{"SweepFirlFlagsWithoutFirl",
             {"sweep", "--freeze", "--set", "motion.speed_mps=0.01,0.02", "--out", "sw"},
             {"firl points only"}},
      // input files that are not regular files, and files whose content is wrong
      BadRun{
          "ScenarioIsAFifo", oracle("x", {"--scenario", "fifo.yaml"}), {"fifo.yaml", "not a regular file"}},
      BadRun{"ScenarioIsAFolder", oracle("x", {"--scenario", "mine"}), {"mine", "is a folder"}},
      BadRun{"WeightsIsAFifo",
             {"run", "--controller", "firl", "--weights", "fifo.yaml", "--out", "x"},
             {"--weights", "not a regular file"}},
      BadRun{"TrainInitIsAFolder",
             {"train", "--init", "mine", "--episodes", "1", "--out", "x"},
             {"--init", "is a folder"}},
      BadRun{"UrdfIsAFifo", oracle("x", {"--urdf", "fifo.yaml"}), {"--urdf", "not a regular file"}},
      BadRun{"CurveIsAFifo", {"fig6", "--curve", "fifo.yaml", "--out", "f.png"}, {"not a regular file"}},
      BadRun{"CurveWithNaN",
             {"fig6", "--curve", "nan_curve.csv", "--out", "f.png"},
             {"nan_curve.csv:3", "not a finite number"}},
      BadRun{"CurveWithText",
             {"fig6", "--curve", "text_curve.csv", "--out", "f.png"},
             {"text_curve.csv:2", "'a' is not a finite number"}},
      BadRun{"Fig6OutIsAFolder",
             {"fig6", "--curve", "good_curve.csv", "--out", "mine"},
             {"mine", "is a folder"}},
      BadRun{"CriticRulesIsAFifo",
             {"critic", "--rules", "fifo.yaml", "--out", "c.csv"},
             {"--rules", "not a regular file"}},
      BadRun{"ScenarioOfTwoDocuments", oracle("x", {"--scenario", "two_docs.yaml"}), {"2 YAML documents"}},
      BadRun{"IntervalWithOneEnd",
             oracle("x", {"--set", "motion.speed_mps={max: 0.05}"}),
             {"motion.speed_mps", "both ends"}},
      BadRun{"NameWithASlash", oracle("x", {"--set", "name=a/b"}), {"name", "letters, digits"}},
      // outputs that would replace the command's own inputs, and --set values that set nothing
      BadRun{"OverwriteTheFolderHoldingTheScenario",
             oracle("done", {"--overwrite", "--scenario", "done/s.yaml"}),
             {"--scenario done/s.yaml", "lies inside the output folder"}},
      BadRun{"MergeIntoAFolderHoldingTheShards",
             {"merge", "--overwrite", "done", "done/s0", "s1"},
             {"the shard"}},
      BadRun{"MergeInsideAShard", {"merge", "s0/inner", "s0", "s1"}, {"lies inside the shard s0"}},
      BadRun{"Fig6OverItsCurve",
             {"fig6", "--curve", "good_curve.csv", "--out", "good_curve.csv"},
             {"is the input"}},
      BadRun{"CriticOverItsRules",
             {"critic", "--rules", "rules.fll", "--out", "rules.fll"},
             {"is the input --rules"}},
      BadRun{"SetNull", oracle("x", {"--set", "scene.lighting=~"}), {"scene.lighting", "YAML null"}},
      BadRun{"SetDocumentEnd", oracle("x", {"--set", "scene.lighting=..."}), {"YAML null"}},
      BadRun{"SetTwoDocuments", oracle("x", {"--set", "camera.width=320\n---\n999"}), {"2 YAML documents"}},
      BadRun{"SetTwice",
             oracle("x", {"--set", "camera.width=320", "--set", "camera.width=640"}),
             {"set the same key twice"}},
      BadRun{"SetASectionAndOneOfItsKeys",
             oracle("x", {"--set", "motion={speed_mps: 0.02}", "--speed-mps", "0.03"}),
             {"motion.speed_mps=0.03", "set the same key twice"}},
      BadRun{"SweepTwoSpellingsOfOneValue",
             {"sweep", "--set", "motion.speed_mps=0.01,1e-2", "--out", "sw"},
             {"'0.01' and '1e-2' give the same scenario"}},
      BadRun{"SweepFirlPointWithOtherAdapterSettings",
             {"sweep", "--controllers", "ibvs,firl", "--set", "motion.speed_mps=0.01,0.02", "--set",
              "controller.firl.input_scale_px=3", "--out", "sw"},
             {"input_scale_px"}},
      BadRun{"SweepIntoAFolderOfYours",
             {"sweep", "--overwrite", "--set", "motion.speed_mps=0.01,0.02", "--out", "mine"},
             {"not a vsgrasp sweep folder"}},
      BadRun{"OutNameTooLong", oracle(std::string(250, 'd'), {}), {"--out", "at most 247"}},
      BadRun{"CloseForceAboveTheFingerEffort",
             oracle("x", {"--set", "grasp.close_force_n=40"}),
             {"grasp.close_force_n", "effort", "rvm2.urdf"}},
      BadRun{"SweepIntoAnotherSweep",
             {"sweep", "--resume", "--set", "motion.speed_mps=0.01,0.02", "--out", "sw_other"},
             {"holds another sweep", "cube.mass_kg"}},
      BadRun{"OpposingDotMinusOne", oracle("x", {"--set", "judge.opposing_dot=-1"}), {"judge.opposing_dot"}},
      BadRun{"FingerForceAboveTheCloseForce",
             oracle("x", {"--set", "judge.min_finger_force_n=20"}),
             {"judge.min_finger_force_n", "grasp.close_force_n"}},
      BadRun{"ReachBandBeyondTheArm",
             oracle("x", {"--set", "workspace.reach_radius_m={min: 0.41, max: 0.6}"}),
             {"workspace.reach_radius_m", "no top-down grasp", "pre-grasp", "reaches 0.35-0.562 m"}},
      BadRun{"ReachBandInsideTheElbowLimit",
             oracle("x", {"--set", "workspace.reach_radius_m={min: 0.33, max: 0.53}"}),
             {"workspace.reach_radius_m", "joint3_elbow", "reaches 0.35-0.562 m"}},
      BadRun{"TrainReachBandBeyondTheArm",
             {"train", "--set", "workspace.reach_radius_m={min: 0.41, max: 0.6}", "--episodes", "1", "--out",
              "x"},
             {"workspace.reach_radius_m", "no top-down grasp"}},
      BadRun{"SweepPointBeyondTheArm",
             {"sweep", "--set", "grasp.approach_height_m=0.1,0.3", "--out", "sw"},
             {"approach_height_m 0.3", "no top-down grasp"}},
      BadRun{
          "WeightsWithTextAfterTheEnd",
          {"run", "--controller", "firl", "--weights", "trailing.weights", "--episodes", "1", "--out", "x"},
          {"trailing.weights", "after the end"}},
      BadRun{
          "SweepValueWithASlash", {"sweep", "--set", "name=a/b,c", "--out", "sw"}, {"'a/b'", "folder name"}}};
  return cases;
}

/// What the cases misuse: the shards of a small oracle run, a shard of another seed, a finished run, an
/// interrupted one (DIR.partial) and a plain file.
void prepare_folders(const fs::path& dir) {
  for (const auto& args : {oracle("s0", {"--shard", "0/2"}), oracle("s1", {"--shard", "1/2"}),
                           oracle("other1", {"--shard", "1/2", "--seed", "2"}), oracle("done", {})}) {
    const CliResult r = run_cli(dir, args);
    ASSERT_EQ(r.exit_code, 0) << r.describe();
  }
  fs::copy(dir / "done", dir / "half.partial", fs::copy_options::recursive);
  fs::remove(dir / "half.partial" / "summary.json");
  const auto lines = read_lines(dir / "done" / "results.jsonl");
  write_file(dir / "half.partial" / "results.jsonl", lines.at(0) + "\n");
  write_file(dir / "a_file", "not a folder\n");
  for (const char* d : {"mine", "mine2.partial", "tr.partial"}) fs::create_directories(dir / d);
  write_file(dir / "mine" / "notes.txt", "a folder of the user's\n");
  write_file(dir / "mine2.partial" / "thesis.tex", "a folder of the user's\n");
  write_file(dir / "tr.partial" / "train_state.json", "{}\n");
  ASSERT_EQ(::mkfifo((dir / "fifo.yaml").c_str(), 0600), 0);  // nobody writes it: a read would block
  const std::string header = "step,episode,time_s,e_px,de_px,r,sigma,max_abs_w\n";
  write_file(dir / "good_curve.csv", header + "1,0,0.02,10,0,0.5,0.1,0.3\n");
  write_file(dir / "nan_curve.csv", header + "1,0,0.02,10,0,0.5,0.1,0.3\n2,0,0.04,nan,0,0.5,0.1,0.3\n");
  write_file(dir / "text_curve.csv", header + "a,b,c,d,e,f,g,h\n");
  write_file(dir / "two_docs.yaml", "name: one\n---\nname: two\n");
  write_file(dir / "trailing.weights",
             read_file(std::string(VSGRASP_ASSETS_DIR) + "/firl/srv.weights") + "garbage\n");
  write_file(dir / "done" / "s.yaml", "name: inside\n");
  fs::create_directories(dir / "sw_other");
  write_file(
      dir / "sw_other" / "sweep.json",
      R"({"command_line": "x", "key": "cube.mass_kg", "values": ["0.1", "0.2"], "controllers": ["ibvs"]})");
  fs::copy(std::string(VSGRASP_ASSETS_DIR) + "/critic/firl_critic.fll", dir / "rules.fll");
  // the shipped arm with a narrower waist (J1 +-62 deg) and a narrower wrist roll (J5 +-0.2 rad)
  const std::string urdf = read_file(std::string(VSGRASP_ASSETS_DIR) + "/rvm2/rvm2.urdf");
  const auto narrowed = [&](const std::string& limits, const std::string& with) {
    std::string u = urdf;
    const std::size_t at = u.find(limits);
    EXPECT_NE(at, std::string::npos) << limits;
    return at == std::string::npos ? u : u.replace(at, limits.size(), with);
  };
  write_file(dir / "narrow_waist.urdf", narrowed(R"(lower="-2.617993877991" upper="2.617993877991")",
                                                 R"(lower="-1.082104136236" upper="1.082104136236")"));
  write_file(dir / "long_forearm.urdf",
             narrowed(R"(<origin xyz="0.2 0 0" rpy="0 0 0"/>)", R"(<origin xyz="0.3 0 0" rpy="0 0 0"/>)"));
  write_file(dir / "narrow_wrist.urdf",
             narrowed(R"(lower="-3.141592653590" upper="3.141592653590")", R"(lower="-0.2" upper="0.2")"));
  fs::copy(dir / "s1", dir / "s1_broken", fs::copy_options::recursive);
  fs::remove_all(dir / "s1_broken" / "episode_0001");
}

// One test over the whole table (the folders are prepared once; each case is named in its failures).
TEST(CliRunBadInput, EachCaseExitsTwoNamingTheProblemAndChangesNothing) {
  ScratchDir dir("run_bad_input");
  prepare_folders(dir.path());
  ASSERT_FALSE(HasFailure());
  EXPECT_GE(bad_runs().size(), 90u);
  for (const BadRun& c : bad_runs()) {
    SCOPED_TRACE(c.name);
    const auto before = snapshot(dir.path());
    const CliResult r = run_cli(dir.path(), c.args, c.env, 120);
    EXPECT_EQ(r.exit_code, 2) << r.describe();
    for (const auto& needle : c.must_name)
      EXPECT_NE(r.err.find(needle), std::string::npos) << "stderr does not name '" << needle << "'\n"
                                                       << r.describe();
    EXPECT_TRUE(snapshot(dir.path()) == before) << "the failed command changed the folder\n" << r.describe();
  }
}

// One writer per output folder: while another process holds DIR.partial's lock, a resume or an overwrite
// of it exits 2 and changes nothing; once the lock is gone the same resume finishes the run.
TEST(CliRunOutputLock, AFolderAnotherProcessWritesIsLeftAlone) {
  ScratchDir dir("run_output_lock");
  const CliResult done = run_cli(dir.path(), oracle("done", {}));
  ASSERT_EQ(done.exit_code, 0) << done.describe();
  fs::copy(dir / "done", dir / "busy.partial", fs::copy_options::recursive);
  fs::remove(dir / "busy.partial" / "summary.json");
  write_file(dir / "busy.partial" / "results.jsonl", read_lines(dir / "done" / "results.jsonl").at(0) + "\n");
  {
    const int fd = ::open((dir / "busy.partial").c_str(), O_RDONLY | O_DIRECTORY);
    ASSERT_GE(fd, 0);
    ASSERT_EQ(::flock(fd, LOCK_EX | LOCK_NB), 0);  // this test process plays the other writer
    const auto before = snapshot(dir.path());
    for (const auto& extra : std::vector<std::vector<std::string>>{{"--resume", "busy"}, {"--overwrite"}}) {
      const CliResult r = run_cli(dir.path(), oracle("busy", extra));
      EXPECT_EQ(r.exit_code, 2) << r.describe();
      EXPECT_NE(r.err.find("being written by another vsgrasp process"), std::string::npos) << r.describe();
      EXPECT_TRUE(snapshot(dir.path()) == before) << r.describe();
    }
    ::close(fd);
  }
  const CliResult resumed = run_cli(dir.path(), oracle("busy", {"--resume", "busy"}));
  ASSERT_EQ(resumed.exit_code, 0) << resumed.describe();
  EXPECT_EQ(read_file(dir / "busy" / "results.jsonl"), read_file(dir / "done" / "results.jsonl"));
}

// A trailing slash names the same folder: the finished run lands in it (it used to fail at the rename).
TEST(CliRunOutputLock, TrailingSlashOnOutIsTheSameFolder) {
  ScratchDir dir("run_output_slash");
  const CliResult r = run_cli(dir.path(), oracle("x/", {"--episodes", "1"}));
  ASSERT_EQ(r.exit_code, 0) << r.describe();
  EXPECT_TRUE(fs::exists(dir / "x" / "summary.json")) << r.describe();
}

}  // namespace
}  // namespace vsgrasp::tests
