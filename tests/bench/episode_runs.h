// The real program's timing: `vsgrasp run --controller ibvs` on a copy of assets/scenarios/paper.yaml with
// camera.width/height changed, as a subprocess on one core (taskset -c CPU, LP_NUM_THREADS=1), and the
// timing.json files it writes (the run's and each episode's: wall, sim time, real-time factor, and where
// the time went: physics, render, perception, control, logging, ...). One episode per run, so that the
// caller can interleave other measurements with the episodes (`--first-episode i` gives episode i of the
// same seed as a run of many would). Also the shell helpers the other `vsgrasp run` figures share.
#pragma once

#include <filesystem>
#include <nlohmann/json.hpp>
#include <string>

namespace vsgrasp::bench {

struct EpisodeRun {
  std::string command;     // the shell command that ran
  nlohmann::json run;      // <out>/timing.json
  nlohmann::json episode;  // <out>/episode_NNNN/timing.json
};

/// 'path' for the shell.
std::string shell_quoted(const std::filesystem::path& path);

/// Runs `command` through the shell, stdout to /dev/null and stderr to `log`. Throws std::runtime_error
/// with the command and the tail of `log` if it fails.
void run_or_throw(const std::string& command, const std::filesystem::path& log);

/// The JSON file at `path`; throws std::runtime_error naming it when it was not written.
nlohmann::json read_json(const std::filesystem::path& path);

/// The whole file at `path` ("" when absent).
std::string read_text(const std::filesystem::path& path);

/// Runs episode `episode` of seed 1 at width × height on CPU `cpu`, in `scratch` (the scenario copy and
/// the output folder go there). Throws std::runtime_error with the command and the tail of its stderr if
/// it fails.
EpisodeRun run_paper_ibvs(const std::string& vsgrasp, const std::filesystem::path& scratch, int width,
                          int height, int episode, int cpu);

}  // namespace vsgrasp::bench
