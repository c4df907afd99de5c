# bench: a versioned suite of cells (suite.h), the controllers of a bench (bench_controller.h), its
# statistics and bench.json (bench_statistics.h, bench_scores.h), and the bench run, resume and merge
# (run_bench.h, merge_bench.h) on top of the study room's run_batch.
vsgrasp_room(bench
  SOURCES suite.cpp bench_controller.cpp bench_statistics.cpp bench_scores.cpp run_bench.cpp
    bench_manifest.cpp merge_bench.cpp
  ROOMS study batch episode controllers report scenario)
