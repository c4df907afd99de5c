# Cross-module tests and benchmarks (benchmarks are programs, not ctest tests).
add_subdirectory(bench)
