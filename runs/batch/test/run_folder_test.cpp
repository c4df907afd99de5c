// The run folder protocol without the CLI: new / resumed / complete against the record's identity, the
// refusals (nothing changed), the commit by rename, and a training's checkpoint on it.
#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include "runs/batch/run_folder.h"
#include "runs/batch/training_checkpoint.h"
#include "runs/scenario/scenario_error.h"

namespace vsgrasp::runs {
namespace {

namespace fs = std::filesystem;
using Json = nlohmann::ordered_json;

class RunFolderTest : public ::testing::Test {
 protected:
  void SetUp() override {
    root_ = fs::temp_directory_path() / ("vsgrasp_run_folder_" + std::to_string(::getpid()));
    fs::remove_all(root_);
    fs::create_directories(root_);
  }
  void TearDown() override { fs::remove_all(root_); }

  std::string dir(const std::string& name) const { return (root_ / name).string(); }
  static void write(const fs::path& p, const std::string& text) {
    fs::create_directories(p.parent_path());
    std::ofstream(p) << text;
  }
  static std::string read(const fs::path& p) {
    std::ifstream in(p);
    std::stringstream s;
    s << in.rdbuf();
    return s.str();
  }
  /// The refusal's message; fails the test when nothing is refused.
  template <class F>
  static std::string refusal(F&& f) {
    try {
      f();
    } catch (const ScenarioError& e) {
      return e.what();
    }
    ADD_FAILURE() << "not refused";
    return "";
  }

  FolderConfiguration config(int seed) const {
    return {Json{{"seed", seed}}, Shard{}, Json{{"cube", {{"mass_kg", 0.1 * seed}}}}};
  }
  /// A record of `config(seed)` in the kind's file of `folder`.
  void write_record(const fs::path& folder, const FolderKind& kind, int seed) const {
    const FolderConfiguration c = config(seed);
    write(folder / kind.record, Json{{"identity", c.identity}, {kind.scenario_key, c.scenario}}.dump());
  }

  fs::path root_;
};

TEST_F(RunFolderTest, ANewFolderIsCreatedOnlyOnRequestAndCommittedByRename) {
  RunFolder f = open_run_folder({dir("a"), false, false}, run_kind(), config(1));
  EXPECT_EQ(f.state(), RunFolder::State::kNew);
  EXPECT_FALSE(f.nothing_to_resume());
  EXPECT_FALSE(fs::exists(dir("a.partial")));
  f.create();
  write(f.staging_dir() / "results.jsonl", "");
  EXPECT_TRUE(fs::is_directory(f.episode_dir(3)));
  EXPECT_EQ(f.episode_dir(3).filename(), "episode_0003");
  f.commit();
  EXPECT_TRUE(fs::exists(fs::path(dir("a")) / "episode_0003"));
  EXPECT_FALSE(fs::exists(dir("a.partial")));
  // the finished folder without --resume or --overwrite
  EXPECT_NE(refusal([&] {
              open_run_folder({dir("a"), false, false}, run_kind(), config(1));
            }).find("--overwrite"),
            std::string::npos);
}

TEST_F(RunFolderTest, AnInterruptedFolderIsResumedOnlyWithItsOwnConfiguration) {
  for (const FolderKind* kind : {&run_kind(), &training_kind()}) {
    SCOPED_TRACE(kind->noun);
    const std::string d = dir(kind->noun);
    write_record(d + ".partial", *kind, 1);
    const std::string before = read(fs::path(d + ".partial") / kind->record);
    // without --resume: named, with both ways on
    const std::string plain = refusal([&] { open_run_folder({d, false, false}, *kind, config(1)); });
    EXPECT_NE(plain.find("holds an interrupted " + kind->noun), std::string::npos) << plain;
    EXPECT_NE(plain.find("--resume"), std::string::npos) << plain;
    EXPECT_NE(plain.find("--overwrite"), std::string::npos) << plain;
    // another configuration: every difference, the scenario key behind it too
    const std::string other = refusal([&] { open_run_folder({d, false, true}, *kind, config(2)); });
    EXPECT_NE(other.find("another " + kind->noun + " configuration"), std::string::npos) << other;
    EXPECT_NE(other.find("seed: 1 in " + d + ".partial, 2 in this command"), std::string::npos) << other;
    EXPECT_NE(other.find("scenario key cube.mass_kg"), std::string::npos) << other;
    EXPECT_EQ(read(fs::path(d + ".partial") / kind->record), before);
    // its own configuration
    const RunFolder f = open_run_folder({d, false, true}, *kind, config(1));
    EXPECT_EQ(f.state(), RunFolder::State::kResumed);
  }
}

TEST_F(RunFolderTest, ACompleteFolderIsLeftAloneAndNotBesideAnInterruptedOne) {
  write(fs::path(dir("done")) / "manifest.json", Json{{"identity", config(1).identity}}.dump());
  EXPECT_EQ(open_run_folder({dir("done"), false, true}, run_kind(), config(1)).state(),
            RunFolder::State::kComplete);
  const std::string other = refusal([&] {
    open_run_folder({dir("done"), false, true}, run_kind(), config(3));
  });
  EXPECT_NE(other.find("seed: 1 in " + dir("done")), std::string::npos) << other;
  write_record(dir("done.partial"), run_kind(), 1);
  const std::string both = refusal([&] {
    open_run_folder({dir("done"), false, true}, run_kind(), config(1));
  });
  EXPECT_NE(both.find("both"), std::string::npos) << both;
}

TEST_F(RunFolderTest, ResumeWithNothingThereStartsAndAnEmptyPartialIsReused) {
  const RunFolder none = open_run_folder({dir("n"), false, true}, training_kind(), config(1));
  EXPECT_EQ(none.state(), RunFolder::State::kNew);
  EXPECT_TRUE(none.nothing_to_resume());
  fs::create_directories(dir("e.partial"));
  RunFolder empty = open_run_folder({dir("e"), false, true}, run_kind(), config(1));
  EXPECT_TRUE(empty.nothing_to_resume());
  empty.create();
  EXPECT_TRUE(fs::is_directory(dir("e.partial")));
}

TEST_F(RunFolderTest, AFolderOfAnotherKindOrOfTheUsersIsRefusedUntouched) {
  write_record(dir("t.partial"), training_kind(), 1);
  write(fs::path(dir("t.partial")) / "manifest.json", Json{{"identity", config(1).identity}}.dump());
  const std::string run_of_training = refusal([&] {
    open_run_folder({dir("t"), false, true}, run_kind(), config(1));
  });
  EXPECT_NE(run_of_training.find("training checkpoint"), std::string::npos) << run_of_training;
  EXPECT_NE(run_of_training.find("vsgrasp train"), std::string::npos) << run_of_training;
  write(fs::path(dir("mine.partial")) / "notes.txt", "mine\n");
  for (const FolderRequest& r :
       {FolderRequest{dir("mine"), false, true}, FolderRequest{dir("mine"), false, false},
        FolderRequest{dir("mine"), true, false}}) {
    EXPECT_FALSE(refusal([&] { open_run_folder(r, training_kind(), config(1)); }).empty());
    EXPECT_EQ(read(fs::path(dir("mine.partial")) / "notes.txt"), "mine\n");
  }
}

TEST_F(RunFolderTest, ATrainingCheckpointResumesAtItsLastEpisodeWithTheFilesCutBack) {
  const fs::path staging = dir("tr.partial");
  {
    RunFolder f = open_run_folder({dir("tr"), false, false}, training_kind(), config(1));
    TrainingCheckpoint c = TrainingCheckpoint::start(f, config(1), "header\n");
    EXPECT_EQ(c.next_episode(), 0);
    EXPECT_TRUE(c.weights_path().empty());
    const auto save = [](const fs::path& p) { std::ofstream(p) << "weights\n"; };
    c.record_episode(0, "row 0\n", "{\"episode\":0}\n", save, 1.5);
    c.record_episode(1, "row 1\n", "{\"episode\":1}\n", save, 2.5);
    EXPECT_FALSE(fs::exists(staging / "checkpoints" / "after_episode_0000.weights"));
    // a kill in the middle of the next episode's appends
    std::ofstream(c.curve_path(), std::ios::app) << "row 2, torn";
  }  // the lock goes with the folder, as when the process dies
  const RunFolder again = open_run_folder({dir("tr"), false, true}, training_kind(), config(1));
  ASSERT_EQ(again.state(), RunFolder::State::kResumed);
  const TrainingCheckpoint r = TrainingCheckpoint::resume(again, config(1), 3);
  EXPECT_EQ(r.next_episode(), 2);
  EXPECT_EQ(r.wall_s(), 2.5);
  EXPECT_EQ(r.weights_path().filename(), "after_episode_0001.weights");
  EXPECT_EQ(read(r.curve_path()), "header\nrow 0\nrow 1\n");
  EXPECT_NE(refusal([&] { TrainingCheckpoint::resume(again, config(1), 1); }).find("next_episode 2"),
            std::string::npos);
  fs::resize_file(staging / "results.jsonl", 3);
  EXPECT_NE(refusal([&] { TrainingCheckpoint::resume(again, config(1), 3); }).find("shorter"),
            std::string::npos);

  // a state edited by hand: a value of the wrong type, weights outside its checkpoints/ (nothing is cut)
  const std::string state = read(staging / "train_state.json");
  const auto with = [&](const std::string& from, const std::string& to) {
    std::string edited = state;
    edited.replace(edited.find(from), from.size(), to);
    std::ofstream(staging / "train_state.json") << edited;
  };
  with("\"wall_s\": 2.5", "\"wall_s\": \"soon\"");
  EXPECT_NE(refusal([&] { TrainingCheckpoint::resume(again, config(1), 3); }).find("wrong type"),
            std::string::npos);
  fs::resize_file(staging / "results.jsonl", 30);
  with("\"checkpoints/after_episode_0001.weights\"", "\"../../elsewhere.weights\"");
  const auto curve_before = read(r.curve_path());
  EXPECT_NE(
      refusal([&] { TrainingCheckpoint::resume(again, config(1), 3); }).find("not a file under checkpoints/"),
      std::string::npos);
  EXPECT_EQ(read(r.curve_path()), curve_before);
}

}  // namespace
}  // namespace vsgrasp::runs
