# runs: the episode runner and the vsgrasp CLI, in rooms (docs/architecture.md). A room is one library that
# links only the rooms below it; the include check (tests/architecture) fails the build on an include that
# runs back up, or that reaches a room the links do not name.
#
#   cli ─▶ api ─▶ bench ─▶ study ─▶ batch ─▶ episode ─▶ controllers ─▶ scenario
#                                                               └──────▶ report
#
# vsgrasp_room(NAME SOURCES ... ROOMS <rooms below> LIBS <modules and packages>)
function(vsgrasp_room name)
  cmake_parse_arguments(ARG "" "" "SOURCES;ROOMS;LIBS" ${ARGN})
  add_library(vsgrasp_${name} STATIC ${ARG_SOURCES})
  target_include_directories(vsgrasp_${name} PUBLIC ${CMAKE_SOURCE_DIR})
  set(below "")
  foreach(room IN LISTS ARG_ROOMS)
    list(APPEND below vsgrasp_${room})
  endforeach()
  target_link_libraries(vsgrasp_${name} PUBLIC ${below} ${ARG_LIBS})
  set(rule_rooms "")
  foreach(room IN LISTS ARG_ROOMS)
    list(APPEND rule_rooms runs/${room})
  endforeach()
  vsgrasp_include_rule(runs/${name} ALLOWED ${rule_rooms} ${VSGRASP_MODULES})
endfunction()

add_subdirectory(scenario)
add_subdirectory(report)
add_subdirectory(controllers)
add_subdirectory(episode)
add_subdirectory(batch)
add_subdirectory(study)
add_subdirectory(bench)
add_subdirectory(api)
add_subdirectory(cli)

# libvsgrasp.so: every library of the project in one shared object, for the installed package
# (cmake/package.cmake) and the Python module; the command line as a function (runs/cli/cli_main.h) too.
set(VSGRASP_PACKAGE_LIBRARIES vsgrasp_cli vsgrasp_api vsgrasp_bench vsgrasp_study vsgrasp_batch vsgrasp_episode vsgrasp_controllers
    vsgrasp_report vsgrasp_scenario vsgrasp_control vsgrasp_perception vsgrasp_sim vsgrasp_render
    vsgrasp_sensor vsgrasp_learning vsgrasp_common)
if(VSGRASP_SHARED_LIBRARY)
  add_library(vsgrasp SHARED ${CMAKE_CURRENT_SOURCE_DIR}/api/library_version.cpp)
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

# the rooms' unit tests, beside their code in <room>/test/
vsgrasp_add_unit_tests(runs_tests LIBS vsgrasp_cli SOURCES
  scenario/test/scenario_test.cpp scenario/test/seeding_test.cpp scenario/test/episode_setup_test.cpp
  scenario/test/scenario_yaml_test.cpp scenario/test/scenario_warnings_test.cpp scenario/test/scenario_keys_test.cpp
  scenario/test/clutter_setup_test.cpp
  controllers/test/firl_servo_test.cpp controllers/test/firl_settings_test.cpp controllers/test/arm_checks_test.cpp
  episode/test/judge_test.cpp episode/test/judge_decides_test.cpp episode/test/clutter_collision_test.cpp
  batch/test/run_summary_test.cpp batch/test/shard_test.cpp batch/test/run_folder_test.cpp
  study/test/run_request_test.cpp bench/test/bench_statistics_test.cpp bench/test/suite_test.cpp
  cli/test/critic_command_test.cpp)
