# common: small pieces every module shares (the user-input error mark, atomic file writes, the pinhole
# camera model, normal quantiles, the reach band, the URDF pose conversion). Depends on Eigen only
# (urdf_pose.h is header-only: the modules that read URDFs bring urdfdom's headers).
add_library(vsgrasp_common STATIC atomic_file.cpp normal_quantiles.cpp pinhole_camera.cpp reach_band.cpp)
target_include_directories(vsgrasp_common PUBLIC ${CMAKE_SOURCE_DIR})
target_link_libraries(vsgrasp_common PUBLIC Eigen3::Eigen)
