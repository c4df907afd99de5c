# sensor: the simulated camera sensor applied to rendered images (docs/sensor.md): motion blur, lens
# distortion, shot + read noise, quantisation. OpenCV (imgproc, calib3d) and Eigen; no Bullet or GL.
add_library(vsgrasp_sensor STATIC motion_blur.cpp lens_distortion.cpp sensor_noise.cpp camera_sensor.cpp)
target_include_directories(vsgrasp_sensor PUBLIC ${CMAKE_SOURCE_DIR})
target_link_libraries(vsgrasp_sensor PUBLIC Eigen3::Eigen vsgrasp_opencv vsgrasp_common)
# the noise loop's sqrt vectorises only without errno (results are unchanged: sqrt is exact in IEEE)
set_source_files_properties(sensor_noise.cpp PROPERTIES COMPILE_OPTIONS "-fno-math-errno")

vsgrasp_add_unit_tests(sensor_tests LIBS vsgrasp_sensor SOURCES test/camera_sensor_test.cpp)
