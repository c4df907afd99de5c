# vsgrasp_sim: Bullet world, URDF loader, joint IO, tray/cube, contacts, ground truth (docs/sim.md).
# Included from sim/CMakeLists.txt. tinyxml (v1, urdfdom's XML parser) gives line numbers for URDF errors.
find_path(TINYXML_INCLUDE_DIR tinyxml.h REQUIRED)
find_library(TINYXML_LIBRARY tinyxml REQUIRED)

add_library(vsgrasp_sim STATIC
  ${CMAKE_CURRENT_LIST_DIR}/urdf_model.cpp
  ${CMAKE_CURRENT_LIST_DIR}/urdf_strict.cpp
  ${CMAKE_CURRENT_LIST_DIR}/tray_motion.cpp
  ${CMAKE_CURRENT_LIST_DIR}/joint_reference.cpp
  ${CMAKE_CURRENT_LIST_DIR}/joint_speed_limit.cpp
  ${CMAKE_CURRENT_LIST_DIR}/speed_limit_solver.cpp
  ${CMAKE_CURRENT_LIST_DIR}/multibody_builder.cpp
  ${CMAKE_CURRENT_LIST_DIR}/world.cpp
  ${CMAKE_CURRENT_LIST_DIR}/world_builder.cpp
  ${CMAKE_CURRENT_LIST_DIR}/ground_truth.cpp)
target_include_directories(vsgrasp_sim PUBLIC ${CMAKE_SOURCE_DIR})
target_include_directories(vsgrasp_sim SYSTEM PRIVATE ${TINYXML_INCLUDE_DIR})
target_link_libraries(vsgrasp_sim PUBLIC Eigen3::Eigen vsgrasp_render PRIVATE PkgConfig::BULLET PkgConfig::URDFDOM
                                                                ${TINYXML_LIBRARY})

# the grip rig (sim/test/grip_rig.h): shared by the grip tests and tests/bench/grip_slip
add_library(vsgrasp_grip_rig STATIC ${CMAKE_CURRENT_LIST_DIR}/test/grip_rig.cpp)
target_link_libraries(vsgrasp_grip_rig PUBLIC vsgrasp_sim)

vsgrasp_add_unit_tests(sim_tests
  LIBS vsgrasp_sim vsgrasp_grip_rig
  SOURCES
    ${CMAKE_CURRENT_LIST_DIR}/test/urdf_model_test.cpp
    ${CMAKE_CURRENT_LIST_DIR}/test/kinematics_test.cpp
    ${CMAKE_CURRENT_LIST_DIR}/test/joint_limits_test.cpp
    ${CMAKE_CURRENT_LIST_DIR}/test/tray_test.cpp
    ${CMAKE_CURRENT_LIST_DIR}/test/clutter_test.cpp
    ${CMAKE_CURRENT_LIST_DIR}/test/grasp_test.cpp
    ${CMAKE_CURRENT_LIST_DIR}/test/determinism_test.cpp
    ${CMAKE_CURRENT_LIST_DIR}/test/grip_test.cpp)
