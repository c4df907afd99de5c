// manifest.json of a run folder, written before the first episode: what was run (the identity that
// resumes and merges compare, the resolved scenario, the shard) and where (command line, build, library
// versions, the GL renderer actually used, host, start time).
#pragma once

#include <cstdint>
#include <filesystem>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "runs/batch/shard.h"
#include "runs/scenario/run_options.h"
#include "runs/scenario/scenario.h"
#include "sim/render/egl_context.h"

namespace vsgrasp::runs {

/// Everything that can change an episode's bytes or the summary: scenario hash, controller and its
/// options, weights, critic rules and URDF (path and hash), seed, episode range, the build (the binary's
/// hash: the program that runs, not the state of the source tree, which may have moved on since the
/// build; manifest.json records the commit beside it).
nlohmann::ordered_json run_identity(const Scenario& scenario, const RunOptions& options, std::uint64_t seed,
                                    int first_episode, int episodes, const std::string& urdf_path);

/// The hash of the running binary (/proc/self/exe), FNV-1a 64.
std::string binary_hash();

/// "seed: 1 in A, 2 in B" for every key where two identities differ (empty: the same run).
std::vector<std::string> identity_differences(const nlohmann::ordered_json& a, const std::string& a_name,
                                              const nlohmann::ordered_json& b, const std::string& b_name);

/// "scenario key motion.speed_mps: ... in A, ... in B" for every dotted key where two resolved scenarios
/// (Scenario::resolved) differ: what an identity's scenario hash stands for, spelled out.
std::vector<std::string> scenario_differences(const nlohmann::ordered_json& a, const std::string& a_name,
                                              const nlohmann::ordered_json& b, const std::string& b_name);

struct ManifestInputs {
  nlohmann::ordered_json identity;
  nlohmann::ordered_json summary_header;  // runs/batch/run_summary.h; null: none (a training)
  Shard shard;
  const Scenario* scenario = nullptr;
  int jobs = 1;
  nlohmann::ordered_json gl;     // EpisodePool::gl_info(), manifest_gl()
  nlohmann::ordered_json bench;  // the bench cell the run is (suite, cell, controller); null: none
};
nlohmann::ordered_json make_manifest(const ManifestInputs& inputs);

/// The GL renderer a manifest records: display, EGL and GL vendor, renderer and version, software or not.
nlohmann::ordered_json manifest_gl(const render::EglInfo& info);

/// Library versions (Bullet, urdfdom, OpenCV, Eigen, fuzzylite, yaml-cpp) and the compiler.
nlohmann::ordered_json library_versions();

/// Reads DIR/manifest.json; throws ScenarioError naming the file when it is missing or unreadable.
nlohmann::ordered_json read_manifest(const std::filesystem::path& dir);

/// "2026-12-15T17:40:03Z".
std::string utc_now();

}  // namespace vsgrasp::runs
