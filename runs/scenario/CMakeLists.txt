# scenario: what to simulate. Scenario types, the key table (every key's type, range and meaning; the
# reader validates from it, `vsgrasp config --keys` and docs/scenarios.md print it), YAML reading and writing, --set overrides, validation,
# warnings, the episode draws and seeding, and the options of a run.
vsgrasp_room(scenario
  SOURCES yaml_reader.cpp yaml_documents.cpp scenario_keys.cpp scenario_section.cpp scenario_key_reference.cpp
          scenario.cpp scenario_overrides.cpp scenario_yaml.cpp scenario_warnings.cpp
          episode_setup.cpp clutter_setup.cpp
  LIBS Eigen3::Eigen yaml-cpp nlohmann_json::nlohmann_json vsgrasp_sim vsgrasp_render vsgrasp_sensor
       vsgrasp_perception vsgrasp_common)
