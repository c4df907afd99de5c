// The measurements of bench_all, one function per part of the loop; each returns its figures (median of
// BenchSettings::repetitions, floor, ratio). Every clock is the wall clock (bench_timer.h); the caller has
// pinned the process to one core and set LP_NUM_THREADS=1 before anything creates a GL context.
#pragma once

#include <functional>
#include <nlohmann/json.hpp>
#include <ostream>
#include <vector>

#include "tests/bench/bench_figure.h"
#include "tests/bench/bench_settings.h"

namespace vsgrasp::bench {

/// "physics_step": sim::World vs RawWorld, µs per 1/240 s step.
std::vector<Figure> physics_figures(const BenchSettings& settings);

/// Per camera size WxH (320x240, 640x480): "render_WxH" (renderer vs the raw-GL floor drawing the same
/// triangles), "render_clear_readback_WxH" (vs clear + readback) and "corner_extraction_WxH" (detector
/// vs one cv::inRange pass over the same frame). Adds the EGL/GL strings actually used to `machine`.
/// Throws render::EglError when no GL context can be created.
std::vector<Figure> render_figures(const BenchSettings& settings, nlohmann::ordered_json& machine);

/// At 640×480 (the cost of the realistic look): "render_lit_640x480" and "render_lit_shadows_640x480" (vs the flat
/// renderer), "sensor_noise_640x480" and "sensor_blur_noise_640x480" (realistic.yaml's sensor model, no
/// floor), "corner_extraction_shading_640x480" (vs the top-colour detector on the flat frame).
std::vector<Figure> look_figures(const BenchSettings& settings);

/// "kalman_update" (CornerPredictor, 8 coordinates, vs KalmanFloor), "rtrl_step" (vs W_uu·Z) and
/// "fuzzy_critic" (no floor).
std::vector<Figure> compute_figures(const BenchSettings& settings);

/// Per camera size, from `vsgrasp run` subprocesses, one paper.yaml ibvs episode each:
/// "closed_loop_frame_WxH" (wall time per camera frame vs the sum of its parts' floors: physics_step,
/// render_WxH and corner_extraction_WxH of `measure_floors()`, called before every episode) and "rtf_WxH"
/// (real-time factor, no floor). Throws std::runtime_error when a run fails (with its command and stderr).
std::vector<Figure> episode_figures(const BenchSettings& settings,
                                    const std::function<std::vector<Figure>()>& measure_floors);

/// bench.json's "jobs2": the throughput of `vsgrasp run --quiet` (paper.yaml ibvs, `jobs_episodes`
/// episodes) as one job pinned to one core with LP_NUM_THREADS=1, one job unpinned and two jobs unpinned
/// (LP_NUM_THREADS unset), interleaved for `jobs_repetitions` rounds: medians, the two-jobs ratios
/// against the goal of 1.7, and whether every run wrote byte-identical results. Throws
/// std::runtime_error when a run fails.
nlohmann::ordered_json jobs_figure(const BenchSettings& settings);

/// The figure of jobs_figure() as a few lines.
void print_jobs_figure(std::ostream& out, const nlohmann::ordered_json& jobs2);

}  // namespace vsgrasp::bench
