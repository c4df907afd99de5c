# cli: the vsgrasp program, one file per subcommand and main.cpp.
vsgrasp_room(cli
  SOURCES config_command.cpp critic_command.cpp fig6_command.cpp merge_command.cpp run_command.cpp
          sweep_command.cpp train_command.cpp
  ROOMS batch episode controllers report scenario
  LIBS CLI11::CLI11)
add_executable(vsgrasp main.cpp)
target_link_libraries(vsgrasp PRIVATE vsgrasp_cli)
# build/runs/vsgrasp, where the scripts and docs find it
set_target_properties(vsgrasp PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/runs)
