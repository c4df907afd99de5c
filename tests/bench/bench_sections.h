// The measurements of bench_all, one function per part of the loop; each returns its figures (median of
// BenchSettings::repetitions, floor, ratio). Every clock is the wall clock (bench_timer.h); the caller has
// pinned the process to one core and set LP_NUM_THREADS=1 before anything creates a GL context.
#pragma once

#include <functional>
#include <nlohmann/json.hpp>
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

/// "kalman_update" (CornerPredictor, 8 coordinates, vs KalmanFloor), "rtrl_step" (vs W_uu·Z) and
/// "fuzzy_critic" (no floor).
std::vector<Figure> compute_figures(const BenchSettings& settings);

/// Per camera size, from `vsgrasp run` subprocesses, one paper.yaml ibvs episode each:
/// "closed_loop_frame_WxH" (wall time per camera frame vs the sum of its parts' floors: physics_step,
/// render_WxH and corner_extraction_WxH of `measure_floors()`, called before every episode) and "rtf_WxH"
/// (real-time factor, no floor). Throws std::runtime_error when a run fails (with its command and stderr).
std::vector<Figure> episode_figures(const BenchSettings& settings,
                                    const std::function<std::vector<Figure>()>& measure_floors);

}  // namespace vsgrasp::bench
