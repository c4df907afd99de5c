# runs: the episode runner and the vsgrasp CLI, in rooms (docs/architecture.md). A room is one library that
# links only the rooms below it; the include check (tests/architecture) fails the build on an include that
# runs back up, or that reaches a room the links do not name.
#
#   api ─▶ cli ─▶ batch ─▶ episode ─▶ controllers ─▶ scenario
#                              └──────▶ report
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
add_subdirectory(cli)
add_subdirectory(api)

# the rooms' unit tests, beside their code in <room>/test/
vsgrasp_add_unit_tests(runs_tests LIBS vsgrasp_cli SOURCES
  scenario/test/scenario_test.cpp scenario/test/seeding_test.cpp scenario/test/episode_setup_test.cpp
  scenario/test/scenario_yaml_test.cpp scenario/test/scenario_warnings_test.cpp scenario/test/scenario_keys_test.cpp
  controllers/test/firl_servo_test.cpp controllers/test/firl_settings_test.cpp controllers/test/arm_checks_test.cpp
  episode/test/judge_test.cpp episode/test/judge_decides_test.cpp
  batch/test/run_summary_test.cpp batch/test/shard_test.cpp batch/test/run_folder_test.cpp
  cli/test/critic_command_test.cpp)
