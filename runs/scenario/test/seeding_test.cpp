#include "runs/scenario/seeding.h"

#include <gtest/gtest.h>

#include <set>

namespace vsgrasp::runs {

TEST(Seeding, EpisodeSeedsAreDistinctAndDependOnlyOnBaseAndIndex) {
  std::set<std::uint64_t> seen;
  for (std::uint64_t base : {0ULL, 1ULL, 2ULL}) {
    for (std::uint64_t i = 0; i < 1000; ++i) seen.insert(episode_seed(base, i));
  }
  EXPECT_EQ(seen.size(), 3000u);
  EXPECT_EQ(episode_seed(1, 7), episode_seed(1, 7));
  EXPECT_NE(episode_seed(1, 7), episode_seed(7, 1));
}

}  // namespace vsgrasp::runs
