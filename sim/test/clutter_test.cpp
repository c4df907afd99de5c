// Clutter boxes are bodies of the world: a dynamic one rests on the table and is pushed by what hits it, a
// kinematic one slides along its line; both are drawn with their colours.
#include <gtest/gtest.h>

#include <cmath>

#include "sim/render/renderer.h"
#include "sim/world.h"

namespace vsgrasp::sim {
namespace {

WorldConfig two_boxes() {
  WorldConfig c;
  ClutterBoxConfig resting;
  resting.motion = TrayMotion::stationary({0.45, 0.25});
  resting.yaw_rad = 0.3;
  resting.rgb = resting.top_rgb = Eigen::Vector3f(0.85f, 0.75f, 0.1f);
  ClutterBoxConfig sliding;
  sliding.kinematic = true;
  sliding.motion = TrayMotion::line({0.45, -0.25}, {1, 0}, 0.02);
  sliding.rgb = Eigen::Vector3f(0.8f, 0.15f, 0.1f);
  sliding.top_rgb = Eigen::Vector3f(0.1f, 0.8f, 0.2f);
  c.clutter = {resting, sliding};
  return c;
}

TEST(Clutter, RestingBoxStaysOnTheTableAndSlidingBoxFollowsItsLine) {
  World w(two_boxes());
  ASSERT_EQ(w.clutter_count(), 2u);
  const double h = w.config().clutter[0].size_m.z(), top = w.config().table.top_z_m;
  w.step(480);  // 2 s
  const Eigen::Isometry3d resting = w.clutter_pose(0), sliding = w.clutter_pose(1);
  EXPECT_NEAR(resting.translation().z(), top + h / 2, 1e-3);
  EXPECT_NEAR((resting.translation().head<2>() - Eigen::Vector2d(0.45, 0.25)).norm(), 0, 1e-3);
  EXPECT_NEAR(resting.linear().col(2).z(), 1.0, 1e-6);  // upright
  EXPECT_NEAR((sliding.translation().head<2>() - Eigen::Vector2d(0.45 + 0.02 * w.time_s(), -0.25)).norm(), 0,
              1e-9);
  bool on_table = false;
  for (const Contact& c : w.contacts_between("clutter_0", "table")) on_table |= c.normal_force_n > 0;
  EXPECT_TRUE(on_table);
  EXPECT_THROW(w.clutter_pose(2), std::out_of_range);
}

// A sliding box pushes a resting one ahead of it, and a tall one sliding through the hand touches its links.
TEST(Clutter, BoxesPushEachOtherAndMeetTheHand) {
  WorldConfig c;
  ClutterBoxConfig resting;
  resting.motion = TrayMotion::stationary({0.50, 0.30});
  ClutterBoxConfig pusher;
  pusher.kinematic = true;
  pusher.motion = TrayMotion::line({0.40, 0.30}, {1, 0}, 0.05);
  ClutterBoxConfig tall = pusher;
  tall.size_m = Eigen::Vector3d(0.03, 0.03, 0.15);  // its top above the fingertips at the home pose
  tall.motion = TrayMotion::line({0.30, 0.0}, {1, 0}, 0.05);
  c.clutter = {resting, pusher, tall};
  World w(c);
  std::string hit;
  for (int i = 0; i < 960 && hit.empty(); ++i) {
    w.step();
    for (const Contact& k : w.contacts()) {
      const bool a = k.body_a == "clutter_2", b = k.body_b == "clutter_2";
      const std::string other = a ? k.body_b : k.body_a;
      // the table and the tray (both fixed or kinematic) give contact points without any push
      if ((a || b) && other != "table" && other != "tray" && !is_clutter_name(other)) hit = other;
    }
  }
  EXPECT_FALSE(hit.empty()) << "the sliding box never touched the hand";
  EXPECT_NO_THROW(w.robot().link_index(hit)) << hit << " is no robot link";
  w.step(240);
  // the pusher met the resting box after 1 s and went on: the resting box went ahead of it
  const double pusher_front = w.clutter_pose(1).translation().x() + 0.025;
  EXPECT_GT(pusher_front, 0.50);
  EXPECT_GE(w.clutter_pose(0).translation().x() - 0.025, pusher_front - 2e-3);
}

TEST(Clutter, BoxesAreDrawnWithTheirColours) {
  const World w(two_boxes());
  int found = 0;
  for (const render::Primitive& p : w.visual_scene().primitives) {
    if (p.name == "clutter_0") {
      ++found;
      EXPECT_EQ(p.rgb, Eigen::Vector3f(0.85f, 0.75f, 0.1f));
    }
    if (p.name == "clutter_1") {
      ++found;
      EXPECT_TRUE(p.has_top_rgb);
      EXPECT_EQ(p.top_rgb, Eigen::Vector3f(0.1f, 0.8f, 0.2f));
    }
  }
  EXPECT_EQ(found, 2);

  render::RendererOptions options;
  options.log = [](const std::string&) {};
  std::unique_ptr<render::Renderer> renderer;
  try {
    renderer = render::Renderer::create(options);
  } catch (const render::EglError& e) {
    GTEST_SKIP() << "no EGL: " << e.what();
  }
  // straight down onto the resting box from 0.3 m: its top's colour at the image centre
  render::Camera cam;
  cam.intrinsics = render::Intrinsics::from_vertical_fov(160, 120, 0.8);
  Eigen::Matrix3d down;
  down << 1, 0, 0, 0, -1, 0, 0, 0, -1;  // optical z along world -z
  cam.world_T_optical = Eigen::Translation3d(0.45, 0.25, 0.43) * Eigen::Quaterniond(down);
  const render::RenderResult img = renderer->render(w.visual_scene(), cam, render::RenderOutputs::kRgb);
  const std::uint8_t* centre = &img.rgb[3 * (60 * 160 + 80)];
  EXPECT_GT(centre[0], 150);  // yellow: red and green high, blue low
  EXPECT_GT(centre[1], 130);
  EXPECT_LT(centre[2], 60);
  const World plain{WorldConfig{}};
  const render::RenderResult bare = renderer->render(plain.visual_scene(), cam, render::RenderOutputs::kRgb);
  const std::uint8_t* table = &bare.rgb[3 * (60 * 160 + 80)];
  EXPECT_GT(std::abs(int(table[2]) - int(centre[2])), 40) << "the box is not what the centre shows";
}

}  // namespace
}  // namespace vsgrasp::sim
