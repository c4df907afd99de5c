// The stepping environment without the camera (EnvConfig::camera_image false, the privileged state
// observation): the same physics as with it, no image, a detection that says why.
#include <gtest/gtest.h>

#include <stdexcept>

#include "runs/api/env.h"

namespace vsgrasp::runs {
namespace {

EnvConfig paper(bool camera_image) {
  EnvConfig c;
  c.scenario_file = VSGRASP_SOURCE_DIR "/assets/scenarios/paper.yaml";
  c.camera_image = camera_image;
  return c;
}

TEST(EnvWithoutCamera, StepsTheSamePhysicsAndRendersNothing) {
  Env with(paper(true)), without(paper(false));
  EXPECT_TRUE(with.camera_image());
  EXPECT_FALSE(without.camera_image());
  ASSERT_FALSE(with.reset(5).has_value());
  ASSERT_FALSE(without.reset(5).has_value());
  Action a;
  a.qdot_radps << 0.2, -0.1, 0.15, 0.3, -0.2;
  for (int i = 0; i < 20; ++i) {
    with.step(a);
    without.step(a);
    ASSERT_EQ(with.input().joints.q_rad, without.input().joints.q_rad) << "frame " << i;
    EXPECT_EQ(with.truth().cube_pose.translation(), without.truth().cube_pose.translation());
    for (int k = 0; k < 4; ++k) {
      ASSERT_EQ(with.truth().true_px[k].has_value(), without.truth().true_px[k].has_value());
      if (with.truth().true_px[k]) {
        EXPECT_EQ(*with.truth().true_px[k], *without.truth().true_px[k]);
      }
      EXPECT_FALSE(without.input().corners.visible[k]);
    }
    EXPECT_EQ(without.face_status(), "not_rendered");
  }
  EXPECT_THROW(without.image_rgb(), std::logic_error);
  EXPECT_NE(with.image_rgb(), nullptr);
  without.close();
  EXPECT_TRUE(without.closed());
  EXPECT_THROW(without.reset(1), std::logic_error);
}

}  // namespace
}  // namespace vsgrasp::runs
