# cli: the vsgrasp program, one file per subcommand and main.cpp; it parses flags into the requests of
# runs/study and prints. The top room: nothing but main.cpp and the command-line tests include it.
vsgrasp_room(cli
  SOURCES bench_command.cpp cli_main.cpp config_command.cpp critic_command.cpp fig6_command.cpp fig6_episode_command.cpp
          merge_command.cpp python_script.cpp record_command.cpp report_command.cpp run_command.cpp sweep_command.cpp train_command.cpp
  ROOMS api bench study batch episode controllers report scenario
  LIBS CLI11::CLI11)
add_executable(vsgrasp_program main.cpp)
target_link_libraries(vsgrasp_program PRIVATE vsgrasp_cli)
# build/runs/vsgrasp, where the scripts and docs find it
set_target_properties(vsgrasp_program PROPERTIES OUTPUT_NAME vsgrasp RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/runs)
