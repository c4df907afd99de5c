// `vsgrasp bench SUITE --controllers LIST --out DIR`: a versioned suite for every controller
// (runs/bench/run_bench.h, docs/bench.md).
#pragma once
#include <CLI/CLI.hpp>

namespace vsgrasp::runs {
void add_bench_command(CLI::App& app);
}  // namespace vsgrasp::runs
