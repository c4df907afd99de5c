# control: RV-M2 kinematics from the URDF (urdfdom, not Bullet), top-down IK, pre-grasp reference
# features, the classical image-Jacobian servo (docs/design.md §9). Never includes Bullet or EGL.
add_library(vsgrasp_control STATIC
  arm_kinematics.cpp
  command_math.cpp
  face_back_projection.cpp
  face_track.cpp
  grasp_stage.cpp
  ibvs_controller.cpp
  image_features.cpp
  interception_planner.cpp
  pregrasp.cpp
  search_sweep.cpp
  shuttle_prediction.cpp
  top_down_ik.cpp)
target_include_directories(vsgrasp_control PUBLIC ${CMAKE_SOURCE_DIR})
target_link_libraries(vsgrasp_control PUBLIC Eigen3::Eigen PkgConfig::URDFDOM vsgrasp_perception vsgrasp_common)

vsgrasp_add_unit_tests(control_tests LIBS vsgrasp_control SOURCES
  test/kinematics_test.cpp
  test/top_down_ik_test.cpp
  test/image_features_test.cpp
  test/controller_input_test.cpp
  test/ibvs_test.cpp
  test/face_back_projection_test.cpp
  test/grasp_stage_test.cpp
  test/face_track_test.cpp
  test/interception_planner_test.cpp
  test/search_sweep_test.cpp
  test/shuttle_prediction_test.cpp)
