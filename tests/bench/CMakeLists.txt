# Benchmarks: separate programs that print their measurements; run them by hand (see README).
add_executable(bench_rtrl bench_rtrl.cpp)
target_link_libraries(bench_rtrl PRIVATE vsgrasp_learning)
add_executable(bench_physics bench_physics.cpp)
target_link_libraries(bench_physics PRIVATE vsgrasp_sim PkgConfig::BULLET)
add_executable(bench_render bench_render.cpp)
target_link_libraries(bench_render PRIVATE vsgrasp_render vsgrasp_perception OpenGL::EGL OpenGL::OpenGL)
