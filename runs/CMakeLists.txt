# runs: the episode runner and the vsgrasp CLI (sees every module). Filled in by the lead; parts owned by
# other modules add their sources through their own .cmake file.
set(RUNS_SOURCES "")
set(RUNS_LIBS "")
include(${CMAKE_CURRENT_SOURCE_DIR}/critic.cmake OPTIONAL)
