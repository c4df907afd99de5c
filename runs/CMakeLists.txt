# runs: the episode runner and the vsgrasp CLI (sees every module).
set(RUNS_SOURCES
  yaml_reader.cpp scenario.cpp outcome.cpp judge.cpp run_output.cpp episode_setup.cpp episode_result.cpp csv_writer.cpp
  oracle_controller.cpp episode_runner.cpp run_command.cpp camera_rig.cpp frame_export.cpp video_writer.cpp
  closed_loop_factory.cpp ibvs_episode_controller.cpp line_chart.cpp episode_plot.cpp
  firl_settings.cpp firl_servo.cpp firl_episode_controller.cpp fig7.cpp train_command.cpp learning_curve.cpp
  provenance.cpp critic_command.cpp scenario_overrides.cpp scenario_yaml.cpp
  config_command.cpp shard.cpp run_summary.cpp results_log.cpp episode_pool.cpp run_manifest.cpp trajectory_schema.cpp
  run_progress.cpp run_folder.cpp merge_command.cpp sweep_command.cpp output_folder.cpp fig6_command.cpp
  arm_checks.cpp scenario_warnings.cpp)

add_library(vsgrasp_runs STATIC ${RUNS_SOURCES})
target_include_directories(vsgrasp_runs PUBLIC ${CMAKE_SOURCE_DIR})
target_link_libraries(vsgrasp_runs PUBLIC Eigen3::Eigen yaml-cpp nlohmann_json::nlohmann_json CLI11::CLI11
                                          vsgrasp_sim vsgrasp_render vsgrasp_sensor vsgrasp_control vsgrasp_perception
                                          vsgrasp_opencv vsgrasp_learning vsgrasp_common)

add_executable(vsgrasp main.cpp)
target_link_libraries(vsgrasp PRIVATE vsgrasp_runs)

vsgrasp_add_unit_tests(runs_tests LIBS vsgrasp_runs SOURCES
  test/scenario_test.cpp test/judge_test.cpp test/seeding_test.cpp test/episode_setup_test.cpp
  test/firl_servo_test.cpp test/judge_decides_test.cpp test/critic_command_test.cpp test/run_summary_test.cpp
  test/shard_test.cpp test/scenario_yaml_test.cpp test/arm_checks_test.cpp
  test/scenario_warnings_test.cpp)

# manifest.json names the library versions this binary was built with
set_source_files_properties(run_manifest.cpp PROPERTIES COMPILE_DEFINITIONS
  "VSGRASP_BULLET_VERSION=\"${BULLET_VERSION}\";VSGRASP_URDFDOM_VERSION=\"${URDFDOM_VERSION}\";VSGRASP_YAMLCPP_VERSION=\"${yaml-cpp_VERSION}\"")
