// shuttle_position: constant speed along the line, turned back at the reach band's edges, against the
// band's own stroke; an estimate just past the edge is taken back to it; no shuttle, no answer.
#include <gtest/gtest.h>

#include "control/shuttle_prediction.h"

namespace vsgrasp::control {
namespace {

const ReachBand kBand{0.41, 0.53, 60.0};

TEST(ShuttlePrediction, InsideTheStrokeItIsTheStraightLine) {
  const Eigen::Vector2d c(0.47, 0.0), v(0.05, 0.0);  // radial: stroke to 0.53 ahead, to 0.41 behind
  const auto p = shuttle_position(kBand, c, v, 0.5);
  ASSERT_TRUE(p);
  EXPECT_NEAR(p->x(), 0.495, 1e-6);
  EXPECT_NEAR(p->y(), 0.0, 1e-12);
}

TEST(ShuttlePrediction, TurnsBackAtTheEdgesAndRepeats) {
  const Eigen::Vector2d c(0.47, 0.0), v(0.05, 0.0);
  // 0.06 m to the outer edge in 1.2 s, then back: at 1.6 s 0.02 m short of it
  EXPECT_NEAR(shuttle_position(kBand, c, v, 1.6)->x(), 0.51, 1e-6);
  // the whole stroke (0.12 m) there and back takes 4.8 s: the same place again
  EXPECT_NEAR(shuttle_position(kBand, c, v, 4.8 + 0.5)->x(), 0.495, 1e-6);
  // past the outer edge and the inner one: 0.06 + 0.12 + 0.01 m
  EXPECT_NEAR(shuttle_position(kBand, c, v, 0.19 / 0.05)->x(), 0.42, 1e-6);
}

TEST(ShuttlePrediction, AnEstimatePastTheEdgeIsTakenBackToIt) {
  // 1 cm past the inner edge, still moving outwards: the cube has turned there
  const Eigen::Vector2d c(0.40, 0.0), v(-0.05, 0.0);
  const auto p = shuttle_position(kBand, c, v, 0.2);
  ASSERT_TRUE(p);
  EXPECT_NEAR(p->x(), 0.41 + 0.02, 1.5e-3);  // 1 cm back to the edge, 1 cm beyond it on the way back
}

TEST(ShuttlePrediction, NoShuttleNoAnswer) {
  EXPECT_FALSE(shuttle_position(kBand, Eigen::Vector2d(0.47, 0), Eigen::Vector2d::Zero(), 1.0));
  EXPECT_FALSE(shuttle_position(kBand, Eigen::Vector2d(0.30, 0), Eigen::Vector2d(-0.05, 0), 1.0));  // far out
  EXPECT_FALSE(shuttle_position(kBand, Eigen::Vector2d(0.47, 0), Eigen::Vector2d(0.05, 0), -1.0));
}

}  // namespace
}  // namespace vsgrasp::control
