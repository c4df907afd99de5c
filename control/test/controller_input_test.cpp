// The controllers' inputs carry no ground truth, by construction: the input types' complete member lists
// are checked at compile time (member count via aggregate initialisation + each member's type), the servo's
// entry point takes only ControllerInput, and its output is a function of the inputs alone.
#include <gtest/gtest.h>

#include <type_traits>
#include <utility>

#include "control/controller_input.h"
#include "control/ibvs_controller.h"
#include "test_scene.h"

namespace vsgrasp::control {
namespace {

// converts to anything: T{Any, Any, ...} compiles iff T is an aggregate with at least that many members
struct Any {
  template <class T>
  operator T() const;
};
template <class T, class... A>
concept BraceInitWith = requires {
  T{std::declval<A>()...};
};
template <class T>
constexpr int member_count() {
  if constexpr (BraceInitWith<T, Any, Any, Any, Any, Any>)
    return 5;
  else if constexpr (BraceInitWith<T, Any, Any, Any, Any>)
    return 4;
  else if constexpr (BraceInitWith<T, Any, Any, Any>)
    return 3;
  else if constexpr (BraceInitWith<T, Any, Any>)
    return 2;
  else if constexpr (BraceInitWith<T, Any>)
    return 1;
  else
    return 0;
}

// ControllerInput = { perceived corners, the robot's own joint readings } and nothing else
static_assert(std::is_aggregate_v<ControllerInput>);
static_assert(member_count<ControllerInput>() == 2);
static_assert(std::is_same_v<decltype(ControllerInput::corners), perception::CornerMeasurement>);
static_assert(std::is_same_v<decltype(ControllerInput::joints), JointState>);
// CornerMeasurement = { time, 4 pixel positions, 4 visibility flags, the partial-view blob (image data) }
static_assert(member_count<perception::CornerMeasurement>() == 4);
static_assert(std::is_same_v<decltype(perception::CornerMeasurement::blob), perception::FaceBlob>);
static_assert(member_count<perception::FaceBlob>() == 4);
static_assert(std::is_same_v<decltype(perception::FaceBlob::centroid_px), Eigen::Vector2d>);
static_assert(std::is_same_v<decltype(perception::CornerMeasurement::time_s), double>);
static_assert(std::is_same_v<decltype(perception::CornerMeasurement::px), std::array<Eigen::Vector2d, 4>>);
static_assert(std::is_same_v<decltype(perception::CornerMeasurement::visible), std::array<bool, 4>>);
// JointState = { time, joint angles, joint rates } of the 5 arm joints
static_assert(member_count<JointState>() == 3);
static_assert(std::is_same_v<decltype(JointState::time_s), double>);
static_assert(std::is_same_v<decltype(JointState::q_rad), Vector5d>);
static_assert(std::is_same_v<decltype(JointState::qdot_radps), Vector5d>);
// the servo's only per-frame entry point
static_assert(std::is_same_v<decltype(&IbvsController::update),
                             IbvsOutput (IbvsController::*)(const ControllerInput&)>);

ControllerInput frame(const Vector5d& q, const Eigen::Isometry3d& top, double t) {
  ControllerInput in;
  in.corners = test::observe(test::arm(), test::camera_640x480(), CubeModel{}, q, top, t);
  in.joints.time_s = t;
  in.joints.q_rad = q;
  return in;
}

// Two controllers fed the same input sequence give bit-identical commands; changing one input changes it.
TEST(ControllerInput, ServoOutputIsAFunctionOfTheInputsOnly) {
  const ArmKinematics& a = test::arm();
  const render::Intrinsics k = test::camera_640x480();
  const CubeModel cube;
  const ReferenceFeatures ref = reference_features(a, k, cube, 0.10);
  for (const auto variant :
       {IbvsVariant::kPlain, IbvsVariant::kKalmanPrediction, IbvsVariant::kFeedForward}) {
    IbvsConfig cfg;
    cfg.variant = variant;
    IbvsController c1(a, k, cube, ref, cfg), c2(a, k, cube, ref, cfg), c3(a, k, cube, ref, cfg);
    const IkResult start = pregrasp_ik(TopDownIk(a), cube, {0.46, 0.02, 0.03}, 0.1, 0.13);
    ASSERT_TRUE(start.ok());
    Vector5d q = start.q_rad;
    for (int n = 0; n < 20; ++n) {
      const double t = n * 0.02;
      const Eigen::Isometry3d top = test::top_pose({0.47 + 0.01 * t, 0.0, 0.03}, 0.0);
      const ControllerInput in = frame(q, top, t);
      const IbvsOutput o1 = c1.update(in), o2 = c2.update(in);
      ControllerInput changed = in;
      changed.corners.px[2].x() += 3.0;
      const IbvsOutput o3 = c3.update(changed);
      ASSERT_EQ(o1.status, ControlStatus::kOk);
      EXPECT_EQ(o1.qdot_radps, o2.qdot_radps);
      EXPECT_NE(o1.qdot_radps, o3.qdot_radps);
      q += o1.qdot_radps * 0.02;
    }
  }
}

}  // namespace
}  // namespace vsgrasp::control
