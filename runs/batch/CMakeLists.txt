# batch: many episodes. The worker pool, shards, the run folder (staging, lock, resume) and a training's
# checkpoint in it, the manifest (what ran, with which build, where), the results log, the summary and the
# progress lines, and the notice a signal prints.
vsgrasp_room(batch
  SOURCES episode_pool.cpp shard.cpp run_folder.cpp training_checkpoint.cpp output_paths.cpp folder_lock.cpp
          run_manifest.cpp results_log.cpp run_summary.cpp run_progress.cpp interrupt_notice.cpp
  ROOMS episode controllers report scenario
  LIBS nlohmann_json::nlohmann_json)
# manifest.json names the library versions this binary was built with
set_source_files_properties(run_manifest.cpp PROPERTIES COMPILE_DEFINITIONS
  "VSGRASP_BULLET_VERSION=\"${BULLET_VERSION}\";VSGRASP_URDFDOM_VERSION=\"${URDFDOM_VERSION}\";VSGRASP_YAMLCPP_VERSION=\"${yaml-cpp_VERSION}\"")
