# common: small pieces every module shares (the user-input error mark, atomic file writes and the fd write
# loop, the attributes of a spawned child program, the pinhole camera model, normal quantiles, the reach band, summary statistics, provenance: the
# command line, the source commit and file hashes; the URDF pose conversion; enum names both ways). Depends on Eigen only
# (urdf_pose.h is header-only: the modules that read URDFs bring urdfdom's headers).
add_library(vsgrasp_common STATIC assets_dir.cpp atomic_file.cpp build_info.cpp child_spawn.cpp io_failure.cpp normal_quantiles.cpp
                                  pinhole_camera.cpp provenance.cpp
                                  reach_band.cpp statistics.cpp ${VSGRASP_BUILD_COMMIT_SOURCE})
add_dependencies(vsgrasp_common build_commit)
target_include_directories(vsgrasp_common PUBLIC ${CMAKE_SOURCE_DIR})
target_link_libraries(vsgrasp_common PUBLIC Eigen3::Eigen)

vsgrasp_add_unit_tests(common_tests LIBS vsgrasp_common SOURCES
  test/statistics_test.cpp
  test/files_test.cpp
  test/geometry_test.cpp
  test/enum_names_test.cpp)
