# perception: corner extraction and tracking (corners.cmake), Kalman predictor (kalman.cmake).
# Each part lists its sources and tests in its own .cmake file; OpenCV and Eigen only (DESIGN.md section 2).
set(PERCEPTION_SOURCES "")
set(PERCEPTION_TEST_SOURCES "")
include(${CMAKE_CURRENT_SOURCE_DIR}/corners.cmake)
include(${CMAKE_CURRENT_SOURCE_DIR}/kalman.cmake)
if(PERCEPTION_SOURCES)
  add_library(vsgrasp_perception STATIC ${PERCEPTION_SOURCES})
  target_include_directories(vsgrasp_perception PUBLIC ${CMAKE_SOURCE_DIR})
  target_link_libraries(vsgrasp_perception PUBLIC Eigen3::Eigen vsgrasp_opencv)
endif()
if(PERCEPTION_TEST_SOURCES)
  # Corner tests render real images, so they link the renderer (tests may depend on everything).
  set(_perception_test_libs vsgrasp_perception)
  if(TARGET vsgrasp_render)
    list(APPEND _perception_test_libs vsgrasp_render)
  endif()
  vsgrasp_add_unit_tests(perception_tests LIBS ${_perception_test_libs} SOURCES ${PERCEPTION_TEST_SOURCES})
endif()
