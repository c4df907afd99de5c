# The `vsgrasp critic` subcommand (owned by the learning module; see docs/learning.md).
list(APPEND RUNS_SOURCES ${CMAKE_CURRENT_SOURCE_DIR}/critic_command.cpp)
list(APPEND RUNS_LIBS vsgrasp_learning vsgrasp_opencv)
