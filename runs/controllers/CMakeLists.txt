# controllers: the episode-controller interface, the registry of controller kinds (kinds/: one file each),
# the oracle, ibvs and firl adapters, the FIRL settings, and the scenario checks against the arm.
file(GLOB controller_kind_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/kinds/*.cpp)
set(kind_functions "")
set(kind_declarations "")
foreach(source IN LISTS controller_kind_sources)
  get_filename_component(stem ${source} NAME_WE)
  string(APPEND kind_declarations "ControllerKind controller_kind_${stem}();\n")
  string(APPEND kind_functions "      controller_kind_${stem}(),\n")
endforeach()
configure_file(controller_kind_table.cpp.in ${CMAKE_CURRENT_BINARY_DIR}/controller_kind_table.cpp @ONLY)
vsgrasp_room(controllers
  SOURCES outcome.cpp controller_registry.cpp ${CMAKE_CURRENT_BINARY_DIR}/controller_kind_table.cpp
          ${controller_kind_sources} oracle_controller.cpp ibvs_episode_controller.cpp
          firl_episode_controller.cpp firl_servo.cpp firl_settings.cpp servo_summary.cpp arm_checks.cpp
          command_check.cpp
  ROOMS scenario report
  LIBS nlohmann_json::nlohmann_json vsgrasp_control vsgrasp_learning vsgrasp_sim vsgrasp_common)
