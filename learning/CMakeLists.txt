# learning: fuzzy critic (fuzzylite, FLL), DRNN with RTRL (Eigen), FIRL learner, checkpoints.
# Depends on Eigen, fuzzylite and common/ only (docs/design.md §2): no simulator, no OpenCV.
add_library(vsgrasp_learning STATIC
  checkpoint.cpp
  hex_text.cpp
  weights_file.cpp
  drnn.cpp
  firl_learner.cpp
  fuzzy_critic.cpp
  sigma_schedule.cpp)
target_include_directories(vsgrasp_learning PUBLIC ${CMAKE_SOURCE_DIR})
target_link_libraries(vsgrasp_learning PUBLIC Eigen3::Eigen PkgConfig::FUZZYLITE vsgrasp_common)

vsgrasp_add_unit_tests(learning_tests
  LIBS vsgrasp_learning
  SOURCES
    test/checkpoint_test.cpp
    test/drnn_rtrl_test.cpp
    test/firl_update_test.cpp
    test/fuzzy_critic_test.cpp
    test/sigma_schedule_test.cpp
    test/toy_learning_test.cpp
    test/weights_file_test.cpp)
