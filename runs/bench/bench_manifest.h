// A bench folder's bench_manifest.json (docs/bench.md): written first by `vsgrasp bench`, read back when
// the bench is resumed and when bench folders are merged. Its `identity` is what makes two folders the
// same bench: the suite (name, version, hash), split, controllers, cap and shard.
#pragma once
#include <filesystem>
#include <nlohmann/json.hpp>
#include <string>

namespace vsgrasp::runs {

/// DIR/bench_manifest.json; throws ScenarioError naming the file where it is missing or damaged.
nlohmann::ordered_json read_bench_manifest(const std::filesystem::path& dir);

/// "\n  KEY: A in DIR, B in this bench" for every key of `wanted` that `found` lacks or differs in.
std::string identity_mismatch(const nlohmann::ordered_json& found, const nlohmann::ordered_json& wanted,
                              const std::string& dir);

/// The score lines of bench.json, as `vsgrasp bench` prints them at its end (stderr).
void print_bench_scores(const nlohmann::ordered_json& bench);

}  // namespace vsgrasp::runs
