#include "tests/bench/episode_runs.h"

#include <yaml-cpp/yaml.h>

#include <sys/wait.h>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <sstream>
#include <stdexcept>

namespace vsgrasp::bench {
namespace {

namespace fs = std::filesystem;

// paper.yaml with camera.width/height replaced, written to `path`
void write_scenario(const fs::path& path, int width, int height) {
  YAML::Node scenario = YAML::LoadFile(std::string(VSGRASP_ASSETS_DIR) + "/scenarios/paper.yaml");
  scenario["camera"]["width"] = width;
  scenario["camera"]["height"] = height;
  YAML::Emitter out;
  out << scenario;
  std::ofstream(path) << "# assets/scenarios/paper.yaml with the camera at " << width << "x" << height
                      << " (written by bench_all)\n"
                      << out.c_str() << "\n";
}

}  // namespace

std::string read_text(const fs::path& path) {
  std::ifstream in(path);
  std::ostringstream text;
  text << in.rdbuf();
  return text.str();
}

nlohmann::json read_json(const fs::path& path) {
  std::ifstream in(path);
  if (!in) throw std::runtime_error("bench_all: " + path.string() + " was not written");
  return nlohmann::json::parse(in);
}

// built by appending: GCC 12 warns falsely on "'" + std::string
std::string shell_quoted(const fs::path& p) {
  std::string q(1, '\'');
  q.append(p.string()).push_back('\'');
  return q;
}

void run_or_throw(const std::string& command, const fs::path& log) {
  const int status = std::system((command + " > /dev/null 2> " + shell_quoted(log)).c_str());
  if (status != -1 && WIFEXITED(status) && WEXITSTATUS(status) == 0) return;
  std::string err = read_text(log);
  if (err.size() > 2000) err = "..." + err.substr(err.size() - 2000);
  throw std::runtime_error("bench_all: `" + command + "` failed (status " + std::to_string(status) + "):\n" +
                           err);
}

EpisodeRun run_paper_ibvs(const std::string& vsgrasp, const fs::path& scratch, int width, int height,
                          int episode, int cpu) {
  const std::string size = std::to_string(width) + "x" + std::to_string(height);
  const fs::path scenario = scratch / ("paper_" + size + ".yaml");
  const fs::path out = scratch / ("run_" + size + "_" + std::to_string(episode));
  const fs::path log = out.string() + ".log";
  if (!fs::exists(scenario)) write_scenario(scenario, width, height);
  EpisodeRun run;
  run.command = "taskset -c " + std::to_string(cpu) + " env LP_NUM_THREADS=1 " + shell_quoted(vsgrasp) +
                " run --controller ibvs --scenario " + shell_quoted(scenario) + " --seed 1 --episodes 1" +
                " --first-episode " + std::to_string(episode) + " --out " + shell_quoted(out);
  run_or_throw(run.command, log);
  char name[32];
  std::snprintf(name, sizeof(name), "episode_%04d", episode);
  run.run = read_json(out / "timing.json");
  run.episode = read_json(out / name / "timing.json");
  return run;
}

}  // namespace vsgrasp::bench
