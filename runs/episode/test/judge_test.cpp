#include "runs/episode/judge.h"

#include <gtest/gtest.h>

namespace vsgrasp::runs {
namespace {

JudgeSample held(double t) {
  JudgeSample s;
  s.time_s = t;
  s.left_force_n = 3;
  s.right_force_n = 3;
  s.left_normal = {0, -1, 0};
  s.right_normal = {0, 1, 0};
  s.cube_rise_m = 0.05;
  s.cube_in_tcp_m = {0.001, 0, 0};
  return s;
}

}  // namespace

TEST(HoldJudge, AcceptsAFirmHold) {
  HoldJudge judge(JudgeSpec{}, 0.05, 2.0);
  for (int i = 0; i < 100; ++i) EXPECT_FALSE(judge.observe(held(i * 0.01)).has_value());
  EXPECT_EQ(judge.samples(), 100);
}

TEST(HoldJudge, SucceedsOnlyAfterWatchingTheWholeHold) {
  HoldJudge judge(JudgeSpec{}, 0.05, 1.0);
  EXPECT_FALSE(judge.succeeded());  // nothing watched yet
  for (int i = 0; i < 100; ++i) {
    EXPECT_FALSE(judge.observe(held(i * 0.01)).has_value());
    EXPECT_FALSE(judge.succeeded()) << "after " << judge.watched_s() << " s of a 1 s hold";
  }
  EXPECT_FALSE(judge.observe(held(1.0)).has_value());
  EXPECT_TRUE(judge.succeeded());
  EXPECT_THROW(HoldJudge(JudgeSpec{}, 0.05, 0.0), std::invalid_argument);
}

TEST(HoldJudge, NamesEachFailure) {
  {
    HoldJudge judge(JudgeSpec{}, 0.05, 2.0);
    auto s = held(0);
    s.right_force_n = 0;
    auto f = judge.observe(s);
    ASSERT_TRUE(f.has_value());
    EXPECT_EQ(f->outcome, EpisodeOutcome::kDropped);
    EXPECT_NE(f->reason.find("right"), std::string::npos);
  }
  {
    HoldJudge judge(JudgeSpec{}, 0.05, 2.0);
    auto s = held(0);
    s.right_normal = {0, -1, 0};  // same side: not a pinch
    EXPECT_EQ(judge.observe(s)->outcome, EpisodeOutcome::kSlipped);
  }
  {
    HoldJudge judge(JudgeSpec{}, 0.05, 2.0);
    auto s = held(0);
    s.cube_touches_support = true;
    EXPECT_EQ(judge.observe(s)->outcome, EpisodeOutcome::kDropped);
  }
  {
    HoldJudge judge(JudgeSpec{}, 0.05, 2.0);
    auto s = held(0);
    s.cube_rise_m = 0.03;
    EXPECT_EQ(judge.observe(s)->outcome, EpisodeOutcome::kDropped);
  }
  {
    HoldJudge judge(JudgeSpec{}, 0.05, 2.0);
    EXPECT_FALSE(judge.observe(held(0)).has_value());
    auto s = held(1);
    s.cube_in_tcp_m += Eigen::Vector3d(0, 0, 0.006);  // 6 mm > 5 mm allowed
    auto f = judge.observe(s);
    ASSERT_TRUE(f.has_value());
    EXPECT_EQ(f->outcome, EpisodeOutcome::kSlipped);
    EXPECT_NEAR(judge.max_slip_m(), 0.006, 1e-12);
  }
}

TEST(HoldJudge, KeepsTheFirstFailure) {
  HoldJudge judge(JudgeSpec{}, 0.05, 2.0);
  auto s = held(0);
  s.cube_touches_support = true;
  judge.observe(s);
  EXPECT_EQ(judge.observe(held(1))->outcome, EpisodeOutcome::kDropped);
}

}  // namespace vsgrasp::runs
