# common: small pieces every module shares (the user-input error mark, atomic file writes). No dependencies.
add_library(vsgrasp_common STATIC atomic_file.cpp)
target_include_directories(vsgrasp_common PUBLIC ${CMAKE_SOURCE_DIR})
