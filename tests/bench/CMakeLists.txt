# Benchmarks: programs that print their measurements (README, docs/performance.md). bench_all measures
# every figure against its floor in one run and writes bench.json; bench_physics, bench_render and
# bench_rtrl give finer breakdowns of one part each. The pieces they share are small libraries here.
add_library(vsgrasp_bench_physics STATIC raw_bullet_world.cpp physics_timing.cpp)
target_include_directories(vsgrasp_bench_physics PUBLIC ${CMAKE_SOURCE_DIR})
target_link_libraries(vsgrasp_bench_physics PUBLIC vsgrasp_sim PkgConfig::BULLET)

add_library(vsgrasp_bench_rtrl STATIC rtrl_case.cpp)
target_include_directories(vsgrasp_bench_rtrl PUBLIC ${CMAKE_SOURCE_DIR})
target_link_libraries(vsgrasp_bench_rtrl PUBLIC vsgrasp_learning)

add_library(vsgrasp_bench_gl STATIC raw_gl_floor.cpp)
target_include_directories(vsgrasp_bench_gl PUBLIC ${CMAKE_SOURCE_DIR})
target_link_libraries(vsgrasp_bench_gl PUBLIC vsgrasp_render OpenGL::OpenGL)

# the programs (-DVSGRASP_BENCHMARKS=OFF leaves them out: the sanitizer build)
if(VSGRASP_BENCHMARKS)
add_executable(bench_rtrl bench_rtrl.cpp)
target_link_libraries(bench_rtrl PRIVATE vsgrasp_bench_rtrl)
add_executable(bench_physics bench_physics.cpp)
target_link_libraries(bench_physics PRIVATE vsgrasp_bench_physics)
add_executable(grip_slip grip_slip.cpp)
target_link_libraries(grip_slip PRIVATE vsgrasp_grip_rig)
add_executable(bench_render bench_render.cpp)
target_link_libraries(bench_render PRIVATE vsgrasp_bench_gl vsgrasp_perception)
# render_lit_bench: ms per frame of flat, lit and lit+shadow rendering (docs/render.md, "Lit rendering")
add_executable(render_lit_bench lit_bench.cpp)
target_link_libraries(render_lit_bench PRIVATE vsgrasp_render)
endif()

if(TARGET vsgrasp_cli AND TARGET vsgrasp_program AND VSGRASP_BENCHMARKS)
  # bench_all runs the real vsgrasp binary for the whole-loop figures
  add_executable(bench_all bench_all.cpp bench_figure.cpp machine_info.cpp physics_figures.cpp
                           render_figures.cpp compute_figures.cpp episode_figures.cpp episode_runs.cpp
                           eye_in_hand_view.cpp scene_triangles.cpp kalman_floor.cpp jobs_figures.cpp
                           look_figures.cpp)
  target_link_libraries(bench_all PRIVATE vsgrasp_bench_physics vsgrasp_bench_rtrl vsgrasp_bench_gl vsgrasp_episode vsgrasp_common
                                          CLI11::CLI11)
  target_compile_definitions(bench_all PRIVATE VSGRASP_CLI="$<TARGET_FILE:vsgrasp_program>")
  add_dependencies(bench_all vsgrasp_program)

endif()
if(TARGET vsgrasp_cli AND TARGET vsgrasp_program)
  # corner_accuracy: the table (corner error against the ground-truth projection per look, noise, blur);
  # its library is also cross_tests'
  add_library(vsgrasp_bench_accuracy STATIC corner_accuracy.cpp)
  target_include_directories(vsgrasp_bench_accuracy PUBLIC ${CMAKE_SOURCE_DIR})
  target_link_libraries(vsgrasp_bench_accuracy PUBLIC vsgrasp_episode)
endif()
if(TARGET vsgrasp_cli AND TARGET vsgrasp_program AND VSGRASP_BENCHMARKS)
  add_executable(corner_accuracy corner_accuracy_main.cpp)
  target_link_libraries(corner_accuracy PRIVATE vsgrasp_bench_accuracy CLI11::CLI11)

  # smoke test: bench_all --quick writes a bench.json that parses and holds every key (not the figures'
  # values: timings on a shared machine are not a pass/fail criterion)
  add_test(NAME Bench.AllRunsQuick
           COMMAND ${CMAKE_COMMAND} -DBENCH_ALL=$<TARGET_FILE:bench_all>
                   -P ${CMAKE_CURRENT_SOURCE_DIR}/check_bench_json.cmake)
  set_tests_properties(Bench.AllRunsQuick PROPERTIES TIMEOUT 120 LABELS bench)
endif()
