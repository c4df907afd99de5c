# Lens undistortion with calibrated coefficients (included by perception/CMakeLists.txt).
list(APPEND PERCEPTION_SOURCES ${CMAKE_CURRENT_LIST_DIR}/image_undistorter.cpp)
