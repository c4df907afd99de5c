# Corner extraction and ordering (included by perception/CMakeLists.txt).
list(APPEND PERCEPTION_SOURCES
  ${CMAKE_CURRENT_LIST_DIR}/blob_ranking.cpp
  ${CMAKE_CURRENT_LIST_DIR}/support_check.cpp
  ${CMAKE_CURRENT_LIST_DIR}/corner_detector.cpp
  ${CMAKE_CURRENT_LIST_DIR}/detector_steps.cpp
  ${CMAKE_CURRENT_LIST_DIR}/polygon_geometry.cpp
  ${CMAKE_CURRENT_LIST_DIR}/shaded_face_segmenter.cpp
  ${CMAKE_CURRENT_LIST_DIR}/grey_edge_refiner.cpp
  ${CMAKE_CURRENT_LIST_DIR}/shaded_corner_detector.cpp
  ${CMAKE_CURRENT_LIST_DIR}/cuboid_view.cpp
  ${CMAKE_CURRENT_LIST_DIR}/cuboid_pose_fit.cpp
  ${CMAKE_CURRENT_LIST_DIR}/silhouette_edge_sampler.cpp
  ${CMAKE_CURRENT_LIST_DIR}/model_corner_detector.cpp
  ${CMAKE_CURRENT_LIST_DIR}/corner_tracker.cpp)
list(APPEND PERCEPTION_TEST_SOURCES
  ${CMAKE_CURRENT_LIST_DIR}/test/corner_detector_test.cpp
  ${CMAKE_CURRENT_LIST_DIR}/test/corner_tracker_test.cpp
  ${CMAKE_CURRENT_LIST_DIR}/test/shaded_corner_detector_test.cpp
  ${CMAKE_CURRENT_LIST_DIR}/test/model_corner_detector_test.cpp
  ${CMAKE_CURRENT_LIST_DIR}/test/distractor_test.cpp)
