#include "runs/study/merge_shards.h"

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <map>
#include <nlohmann/json.hpp>

#include "common/atomic_file.h"
#include "runs/batch/output_paths.h"
#include "runs/batch/run_folder.h"
#include "runs/batch/run_manifest.h"
#include "runs/batch/run_summary.h"
#include "runs/batch/shard.h"
#include "runs/scenario/scenario_error.h"

namespace vsgrasp::runs {
namespace fs = std::filesystem;
using Json = nlohmann::ordered_json;

namespace {

struct ShardFolder {
  std::string dir;
  Json manifest;
  std::vector<std::string> lines;
  int index = 0, count = 1;
};

ShardFolder read_shard(const std::string& dir) {
  if (!fs::is_directory(dir)) {
    if (fs::is_directory(dir + ".partial"))
      throw ScenarioError("merge: shard " + dir + " is not finished (" + dir +
                          ".partial): finish it with its `vsgrasp run ...` command plus --resume " + dir);
    throw ScenarioError("merge: shard folder " + dir + " not found");
  }
  ShardFolder s{dir, read_manifest(dir), {}, 0, 1};
  s.index = s.manifest["shard"].value("index", 0);
  s.count = s.manifest["shard"].value("count", 1);
  if (s.count < 1 || s.count > kMaxShards || s.index < 0 || s.index >= s.count)
    throw ScenarioError(
        "merge: " + dir + "/manifest.json: shard " + std::to_string(s.index) + "/" + std::to_string(s.count) +
        " is not a shard i/N with 0 <= i < N <= " + std::to_string(kMaxShards) + " (a damaged folder)");
  std::ifstream in(fs::path(dir) / "results.jsonl");
  if (!in || !fs::exists(fs::path(dir) / "summary.json"))
    throw ScenarioError("merge: " + dir + " has no results.jsonl or summary.json: not a finished run folder");
  for (std::string l; std::getline(in, l);) {
    // every episode of results.jsonl has its folder (trajectory, plot): a merge without it would be a run
    // with an episode's files silently missing
    const Json r = Json::parse(l, nullptr, false);
    if (r.is_discarded() || !r.contains("episode") || !r["episode"].is_number_integer())
      throw ScenarioError("merge: " + dir + "/results.jsonl line " + std::to_string(s.lines.size() + 1) +
                          " is not an episode result");
    char name[32];
    std::snprintf(name, sizeof name, "episode_%04d", r["episode"].get<int>());
    if (!fs::is_directory(fs::path(dir) / name))
      throw ScenarioError("merge: " + dir + " has episode " + std::to_string(r["episode"].get<int>()) +
                          " in results.jsonl but no folder " + name + ": the shard is incomplete; re-run it");
    s.lines.push_back(l);
  }
  return s;
}

/// Every shard is the same run as the first, and the shards 0..N-1 are all there once.
void check_shards(const std::vector<ShardFolder>& shards) {
  const ShardFolder& a = shards.front();
  std::map<int, std::string> seen;
  for (const auto& s : shards) {
    auto diffs = identity_differences(a.manifest["identity"], a.dir, s.manifest["identity"], s.dir);
    // value(), not operator[]: a key a damaged manifest lacks must not be looked up in a const object
    const Json a_header = a.manifest.value("summary_header", Json()),
               header = s.manifest.value("summary_header", Json());
    if (a_header != header)
      diffs.push_back("summary header: " + a_header.dump() + " in " + a.dir + ", " + header.dump() + " in " +
                      s.dir);
    const Json a_gl = a.manifest.value("gl", Json()), gl = s.manifest.value("gl", Json());
    const auto renderer = [](const Json& g) {
      return g.is_object() ? g.value("gl_renderer", std::string("?")) : std::string("?");
    };
    if (a_gl != gl)
      diffs.push_back("GL renderer: " + renderer(a_gl) + " in " + a.dir + ", " + renderer(gl) + " in " +
                      s.dir + " (images and trajectories could differ)");
    if (s.count != a.count)
      diffs.push_back("shard count: " + std::to_string(a.count) + " in " + a.dir + ", " +
                      std::to_string(s.count) + " in " + s.dir);
    if (!diffs.empty()) {
      std::string text;
      for (const auto& d : diffs) text += "\n  " + d;
      throw ScenarioError("merge: " + s.dir + " is not a shard of the same run as " + a.dir + ":" + text);
    }
    const auto [it, fresh] = seen.emplace(s.index, s.dir);
    if (!fresh)
      throw ScenarioError("merge: shard " + std::to_string(s.index) + "/" + std::to_string(s.count) +
                          " given twice: " + it->second + " and " + s.dir);
  }
  std::string missing;
  for (int i = 0; i < a.count; ++i)
    if (!seen.count(i))
      missing += (missing.empty() ? "" : ", ") + std::to_string(i) + "/" + std::to_string(a.count);
  if (!missing.empty()) throw ScenarioError("merge: missing shard(s) " + missing + " of the run in " + a.dir);
}

/// The results.jsonl lines of all shards in episode order; every episode of the run exactly once.
std::vector<std::string> merged_lines(const std::vector<ShardFolder>& shards) {
  const Json& id = shards.front().manifest["identity"];
  const int first = id.value("first_episode", 0), episodes = id.value("episodes", 0);
  std::map<int, std::pair<std::string, std::string>> by_episode;  // episode -> (line, shard dir)
  for (const auto& s : shards) {
    for (const auto& l : s.lines) {
      const Json j = Json::parse(l, nullptr, false);
      if (j.is_discarded() || !j.contains("episode"))
        throw ScenarioError("merge: " + s.dir +
                            "/results.jsonl has a line that is not a result: " + l.substr(0, 80));
      const int e = j["episode"].get<int>();
      const auto [it, fresh] = by_episode.emplace(e, std::make_pair(l, s.dir));
      if (!fresh)
        throw ScenarioError("merge: episode " + std::to_string(e) +
                            " is in two shards: " + it->second.second + " and " + s.dir);
    }
  }
  std::vector<std::string> out;
  for (int e = first; e < first + episodes; ++e) {
    const auto it = by_episode.find(e);
    if (it == by_episode.end())
      throw ScenarioError("merge: episode " + std::to_string(e) + " is in no shard (an unfinished shard?)");
    out.push_back(it->second.first);
  }
  if (by_episode.size() != out.size())
    throw ScenarioError("merge: the shards hold episodes outside the run's range [" + std::to_string(first) +
                        ", " + std::to_string(first + episodes) + ")");
  return out;
}

/// Hard links where the file system allows them (no copy of large trajectories), copies otherwise.
void copy_episode(const fs::path& from, const fs::path& to) {
  std::error_code ec;
  fs::copy(from, to, fs::copy_options::recursive | fs::copy_options::create_hard_links, ec);
  if (ec) {
    fs::remove_all(to, ec);
    fs::copy(from, to, fs::copy_options::recursive);
  }
}

}  // namespace

void merge_shards(const std::string& out_text, const std::vector<std::string>& dirs, bool overwrite) {
  const std::string out = output_folder_path(out_text, "merge OUT").string();
  // everything is read and checked before anything is written; a manifest or results line of the wrong
  // JSON types is the shard's problem, named
  std::vector<ShardFolder> shards;
  std::vector<std::string> lines;
  std::vector<Json> parsed;
  Json summary;
  try {
    for (const auto& d : dirs) {
      if (path_within(d, out) || path_within(out, d))
        throw ScenarioError("merge: the output folder " + out +
                            (path_within(d, out) ? " is or holds" : " lies inside") + " the shard " + d +
                            ", which the merge would replace or write into; give another OUT");
      shards.push_back(read_shard(d));
    }
    check_shards(shards);
    lines = merged_lines(shards);
    for (const auto& l : lines) parsed.push_back(Json::parse(l));
    summary = summarise(shards.front().manifest.value("summary_header", Json()), parsed);
  } catch (const Json::exception& e) {
    throw ScenarioError(
        std::string("merge: a shard's manifest.json or results.jsonl holds a value of the wrong "
                    "type (") +
        e.what() + "): not a shard as vsgrasp run writes it; re-run that shard");
  }
  RunFolder output = RunFolder::fresh(out, overwrite);
  output.create();
  Json manifest = shards.front().manifest;
  manifest["shard"] = {{"index", 0}, {"count", 1}};
  manifest.erase("resumes");
  manifest["merged_at"] = utc_now();
  Json from = Json::array(), timing = Json::array();
  for (const auto& s : shards) {
    from.push_back({{"dir", s.dir},
                    {"shard", std::to_string(s.index) + "/" + std::to_string(s.count)},
                    {"host", s.manifest.value("host", "")},
                    {"start_time", s.manifest.value("start_time", "")},
                    {"command_line", s.manifest.value("command_line", "")}});
    std::ifstream t(fs::path(s.dir) / "timing.json");
    timing.push_back({{"dir", s.dir}, {"timing", Json::parse(t, nullptr, false)}});
    for (const auto& e : fs::directory_iterator(s.dir))
      if (e.is_directory() && e.path().filename().string().rfind("episode_", 0) == 0)
        copy_episode(e.path(), output.staging_dir() / e.path().filename());
  }
  manifest["merged_from"] = from;
  std::string results;
  for (const auto& l : lines) results += l + "\n";
  write_file_atomically(output.staging_dir() / "results.jsonl", results);
  write_file_atomically(output.staging_dir() / "manifest.json", manifest.dump(2) + "\n");
  write_file_atomically(output.staging_dir() / "summary.json", summary.dump(2) + "\n");
  write_file_atomically(output.staging_dir() / "timing.json", Json{{"shards", timing}}.dump(2) + "\n");
  output.commit();
  std::cerr << "vsgrasp: merged " << shards.size() << " shards, " << lines.size()
            << " episodes: " << summary["successes"] << "/" << summary["episodes"] << " grasped -> " << out
            << "\n";
}

}  // namespace vsgrasp::runs
