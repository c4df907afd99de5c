// Shards partition a run's episodes (round-robin), and a Slurm array task finds its shard from the
// array's environment; malformed values are refused with the variable named.
#include "runs/batch/shard.h"

#include <gtest/gtest.h>

#include <map>
#include <set>

#include "runs/scenario/scenario_error.h"

namespace vsgrasp::runs {
namespace {

TEST(Shard, ShardsPartitionTheEpisodesRoundRobin) {
  std::multiset<int> all;
  for (int i = 0; i < 3; ++i)
    for (const int e : shard_episodes(10, 7, {i, 3})) all.insert(e);
  EXPECT_EQ(all, (std::multiset<int>{10, 11, 12, 13, 14, 15, 16}));
  EXPECT_EQ(shard_episodes(10, 7, {1, 3}), (std::vector<int>{11, 14}));
  EXPECT_TRUE(shard_episodes(0, 2, {3, 4}).empty());
}

TEST(Shard, ParsesIOverNAndRefusesTheRest) {
  EXPECT_EQ(parse_shard("2/5"), (Shard{2, 5}));
  for (const char* bad : {"5/5", "1", "a/b", "-1/2", "0/0", "1/2/3", "1/ 2", ""})
    EXPECT_THROW(parse_shard(bad), ScenarioError) << bad;
}

TEST(Shard, SlurmArrayEnvironmentGivesTheShard) {
  std::map<std::string, std::string> env;
  const auto get = [&](const char* name) -> const char* {
    const auto it = env.find(name);
    return it == env.end() ? nullptr : it->second.c_str();
  };
  EXPECT_EQ(shard_from_environment(get), (Shard{0, 1}));
  env = {{"SLURM_ARRAY_TASK_ID", "6"}, {"SLURM_ARRAY_TASK_COUNT", "4"}, {"SLURM_ARRAY_TASK_MIN", "4"}};
  EXPECT_EQ(shard_from_environment(get), (Shard{2, 4}));
  // (swap, not `= "9"`: GCC 12's -Wrestrict misfires on that assignment here)
  const auto set_id = [&](std::string id) { env["SLURM_ARRAY_TASK_ID"].swap(id); };
  set_id("9");  // outside 4..7: an array with gaps or a step
  try {
    shard_from_environment(get);
    ADD_FAILURE() << "no error";
  } catch (const ScenarioError& e) {
    EXPECT_NE(std::string(e.what()).find("SLURM_ARRAY_TASK_ID=9"), std::string::npos) << e.what();
  }
  set_id("x");
  EXPECT_THROW(shard_from_environment(get), ScenarioError);

  // --array=0,2,3 (a gap): every task is refused, not only those past MIN + COUNT
  env = {{"SLURM_ARRAY_TASK_ID", "0"},
         {"SLURM_ARRAY_TASK_COUNT", "3"},
         {"SLURM_ARRAY_TASK_MIN", "0"},
         {"SLURM_ARRAY_TASK_MAX", "3"}};
  EXPECT_THROW(shard_from_environment(get), ScenarioError);
  // --array=0-6:2 (a step)
  env = {{"SLURM_ARRAY_TASK_ID", "2"},
         {"SLURM_ARRAY_TASK_COUNT", "4"},
         {"SLURM_ARRAY_TASK_MIN", "0"},
         {"SLURM_ARRAY_TASK_MAX", "6"},
         {"SLURM_ARRAY_TASK_STEP", "2"}};
  EXPECT_THROW(shard_from_environment(get), ScenarioError);
  // --array=4-7 as Slurm sets it
  env = {{"SLURM_ARRAY_TASK_ID", "5"},
         {"SLURM_ARRAY_TASK_COUNT", "4"},
         {"SLURM_ARRAY_TASK_MIN", "4"},
         {"SLURM_ARRAY_TASK_MAX", "7"},
         {"SLURM_ARRAY_TASK_STEP", "1"}};
  EXPECT_EQ(shard_from_environment(get), (Shard{1, 4}));
}

}  // namespace
}  // namespace vsgrasp::runs
