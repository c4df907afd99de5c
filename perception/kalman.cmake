# Kalman predictor (paper section 2, docs/design.md §7): Eigen only.
list(APPEND PERCEPTION_SOURCES ${CMAKE_CURRENT_SOURCE_DIR}/kalman_model.cpp
                               ${CMAKE_CURRENT_SOURCE_DIR}/kalman_predictor.cpp)
list(APPEND PERCEPTION_TEST_SOURCES ${CMAKE_CURRENT_SOURCE_DIR}/test/kalman_test.cpp)
