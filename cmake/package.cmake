# cmake --install build --prefix P: the vsgrasp program, libvsgrasp.so, the public headers (every module's,
# under include/vsgrasp/ as in the source tree), the assets (share/vsgrasp/assets, where the library looks
# first), the Python package, and the CMake package: find_package(vsgrasp) gives vsgrasp::vsgrasp.
include(GNUInstallDirs)
include(CMakePackageConfigHelpers)

set(VSGRASP_CMAKE_DIR ${CMAKE_INSTALL_LIBDIR}/cmake/vsgrasp)
install(TARGETS vsgrasp EXPORT vsgrasp-targets LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR})
install(TARGETS vsgrasp_program RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
foreach(folder common learning perception sim control runs)
  install(DIRECTORY ${folder} DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/vsgrasp
          FILES_MATCHING PATTERN "*.h" PATTERN "test" EXCLUDE)
endforeach()
# the two public entry headers: <vsgrasp/vsgrasp.h> (the library) and <vsgrasp/cli_main.h> (run_cli, the
# whole command line for a program with its own controllers)
install(FILES runs/api/vsgrasp.h runs/cli/cli_main.h DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/vsgrasp/vsgrasp)
install(DIRECTORY assets/ DESTINATION ${CMAKE_INSTALL_DATADIR}/vsgrasp/assets)
install(EXPORT vsgrasp-targets NAMESPACE vsgrasp:: DESTINATION ${VSGRASP_CMAKE_DIR})
configure_package_config_file(cmake/vsgrasp-config.cmake.in ${CMAKE_BINARY_DIR}/vsgrasp-config.cmake
                              INSTALL_DESTINATION ${VSGRASP_CMAKE_DIR} PATH_VARS CMAKE_INSTALL_DATADIR)
write_basic_package_version_file(${CMAKE_BINARY_DIR}/vsgrasp-config-version.cmake
                                 VERSION ${PROJECT_VERSION} COMPATIBILITY SameMinorVersion)
install(FILES ${CMAKE_BINARY_DIR}/vsgrasp-config.cmake ${CMAKE_BINARY_DIR}/vsgrasp-config-version.cmake
        DESTINATION ${VSGRASP_CMAKE_DIR})
