# api: the public interface (vsgrasp.h): a user's controllers registered at run time, the stepping
# environment, and the command line as a function. libvsgrasp.so is every library of the project in one
# shared object: what the installed package (cmake/package.cmake) and the Python module link.
vsgrasp_room(api
  SOURCES action_controller.cpp env.cpp user_controllers.cpp
  ROOMS cli batch episode controllers report scenario)

set(VSGRASP_PACKAGE_LIBRARIES vsgrasp_api vsgrasp_cli vsgrasp_batch vsgrasp_episode vsgrasp_controllers
    vsgrasp_report vsgrasp_scenario vsgrasp_control vsgrasp_perception vsgrasp_sim vsgrasp_render
    vsgrasp_sensor vsgrasp_learning vsgrasp_common)
if(VSGRASP_SHARED_LIBRARY)
  add_library(vsgrasp SHARED ${CMAKE_CURRENT_SOURCE_DIR}/library_version.cpp)
  # every object of the archives (a user's program may call any public function), then the archives' own
  # dependencies (Bullet, urdfdom, OpenCV, EGL, ...) through the targets. (CMake's WHOLE_ARCHIVE feature
  # refuses archives that also come in transitively.)
  set(whole_archives "")
  foreach(lib IN LISTS VSGRASP_PACKAGE_LIBRARIES)
    list(APPEND whole_archives $<TARGET_FILE:${lib}>)
  endforeach()
  target_link_libraries(vsgrasp PRIVATE -Wl,--whole-archive ${whole_archives} -Wl,--no-whole-archive
                                        ${VSGRASP_PACKAGE_LIBRARIES})
  add_dependencies(vsgrasp ${VSGRASP_PACKAGE_LIBRARIES})
  target_link_libraries(vsgrasp INTERFACE Eigen3::Eigen nlohmann_json::nlohmann_json)
  target_include_directories(vsgrasp INTERFACE $<BUILD_INTERFACE:${CMAKE_SOURCE_DIR}>
                                               $<INSTALL_INTERFACE:include/vsgrasp>)
  set_target_properties(vsgrasp PROPERTIES VERSION ${PROJECT_VERSION} SOVERSION ${PROJECT_VERSION_MAJOR}
                                           LIBRARY_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/lib)
  add_library(vsgrasp::vsgrasp ALIAS vsgrasp)
endif()

vsgrasp_add_unit_tests(api_tests LIBS vsgrasp_api SOURCES test/api_test.cpp)
