#include "runs/batch/run_manifest.h"

#include <dlfcn.h>
#include <unistd.h>

#include <fl/fuzzylite.h>  // fl::fuzzylite::version(): Debian's fuzzylite.pc has an empty Version
#include <Eigen/Core>
#include <ctime>
#include <fstream>
#include <opencv2/core/version.hpp>
#include <set>

#include "common/assets_dir.h"
#include "common/build_info.h"
#include "common/provenance.h"
#include "runs/controllers/controller_registry.h"
#include "runs/scenario/scenario_error.h"
#include "runs/scenario/scenario_yaml.h"

namespace vsgrasp::runs {
namespace {

using Json = nlohmann::ordered_json;

std::string default_urdf() { return assets_dir() + "/rvm2/rvm2.urdf"; }

void scenario_differences_at(const Json& a, const std::string& a_name, const Json& b,
                             const std::string& b_name, const std::string& prefix,
                             std::vector<std::string>* out) {
  if (a.is_object() && b.is_object() && !a.contains("min")) {  // a section (an interval is a leaf)
    std::set<std::string> keys;
    for (const auto& [k, v] : a.items()) keys.insert(k);
    for (const auto& [k, v] : b.items()) keys.insert(k);
    for (const auto& k : keys)
      scenario_differences_at(a.contains(k) ? a[k] : Json(), a_name, b.contains(k) ? b[k] : Json(), b_name,
                              prefix.empty() ? k : prefix + "." + k, out);
  } else if (a != b) {
    out->push_back("scenario key " + prefix + ": " + a.dump() + " in " + a_name + ", " + b.dump() + " in " +
                   b_name);
  }
}

}  // namespace

// the file that holds this code: the program, or libvsgrasp.so / the Python module for a program that
// links the library (its own executable is then the user's program or the Python interpreter)
std::string binary_hash() {
  static const std::string hash = [] {
    Dl_info info{};
    const bool in_library = ::dladdr(reinterpret_cast<void*>(&binary_hash), &info) != 0 && info.dli_fname &&
                            std::string(info.dli_fname).find(".so") != std::string::npos;
    return file_hash(in_library ? std::string(info.dli_fname) : std::string("/proc/self/exe"));
  }();
  return hash;
}

Json run_identity(const Scenario& scenario, const RunOptions& options, std::uint64_t seed, int first_episode,
                  int episodes, const std::string& urdf_path) {
  Json j;
  j["scenario_hash"] = scenario_hash(scenario);
  j["controller"] = options.controller;
  j["predictor"] = options.predictor;
  const ControllerKind& kind = controller_kind(options.controller);
  j["controller_version"] = kind.version.empty() ? tool_version() : kind.version;
  if (kind.add_identity) kind.add_identity(scenario, options, j);
  j["frames_every"] = options.frames_every;
  j["log_steps"] = options.log_steps;
  j["fig7"] = options.fig7;
  j["video"] = options.video;
  // absent when false, so that the run folders from before the key keep their identity
  if (options.record_servo) j["record_servo"] = true;
  const std::string urdf = urdf_path.empty() ? default_urdf() : urdf_path;
  j["urdf"] = urdf;
  j["urdf_hash"] = file_hash(urdf);
  j["seed"] = seed;
  j["first_episode"] = first_episode;
  j["episodes"] = episodes;
  j["build"] = {{"binary_hash", binary_hash()}};
  return j;
}

std::vector<std::string> identity_differences(const Json& a, const std::string& a_name, const Json& b,
                                              const std::string& b_name) {
  std::vector<std::string> out;
  std::set<std::string> keys;
  for (const auto& [k, v] : a.items()) keys.insert(k);
  for (const auto& [k, v] : b.items()) keys.insert(k);
  for (const auto& k : keys) {
    const Json va = a.contains(k) ? a[k] : Json(), vb = b.contains(k) ? b[k] : Json();
    if (va != vb) out.push_back(k + ": " + va.dump() + " in " + a_name + ", " + vb.dump() + " in " + b_name);
  }
  return out;
}

std::vector<std::string> scenario_differences(const Json& a, const std::string& a_name, const Json& b,
                                              const std::string& b_name) {
  std::vector<std::string> out;
  scenario_differences_at(a, a_name, b, b_name, "", &out);
  return out;
}

Json library_versions() {
  return {{"vsgrasp", tool_version()},
          {"vsgrasp_build_commit", build_commit()},
          {"bullet", VSGRASP_BULLET_VERSION},
          {"urdfdom", VSGRASP_URDFDOM_VERSION},
          {"opencv", CV_VERSION},
          {"eigen", std::to_string(EIGEN_WORLD_VERSION) + "." + std::to_string(EIGEN_MAJOR_VERSION) + "." +
                        std::to_string(EIGEN_MINOR_VERSION)},
          {"fuzzylite", fl::fuzzylite::version()},
          {"yaml-cpp", VSGRASP_YAMLCPP_VERSION},
          {"compiler", __VERSION__}};
}

std::string utc_now() {
  const std::time_t t = std::time(nullptr);
  std::tm tm{};
  gmtime_r(&t, &tm);
  char buf[32];
  std::strftime(buf, sizeof buf, "%Y-%m-%dT%H:%M:%SZ", &tm);
  return buf;
}

Json make_manifest(const ManifestInputs& in) {
  char host[256] = {0};
  ::gethostname(host, sizeof host - 1);
  const std::string commit = source_commit();
  Json j;
  j["format"] = 1;
  j["identity"] = in.identity;
  j["shard"] = {{"index", in.shard.index}, {"count", in.shard.count}};
  if (!in.summary_header.is_null()) j["summary_header"] = in.summary_header;
  if (!in.bench.is_null()) j["bench"] = in.bench;
  j["scenario"] = in.scenario->resolved;
  j["scenario_yaml"] = scenario_yaml(*in.scenario);
  j["command_line"] = remembered_command_line();
  j["git_commit"] = commit.substr(0, commit.find("-dirty"));
  j["git_dirty"] = commit.find("-dirty") != std::string::npos;
  j["versions"] = library_versions();
  j["gl"] = in.gl;
  j["jobs"] = in.jobs;
  j["host"] = host;
  j["start_time"] = utc_now();
  return j;
}

Json manifest_gl(const render::EglInfo& i) {
  return {{"display", i.display},     {"egl_vendor", i.egl_vendor},   {"egl_version", i.egl_version},
          {"gl_vendor", i.gl_vendor}, {"gl_renderer", i.gl_renderer}, {"gl_version", i.gl_version},
          {"software", i.software},   {"summary", i.summary()}};
}

Json read_manifest(const std::filesystem::path& dir) {
  const auto path = dir / "manifest.json";
  std::ifstream in(path);
  if (!in) throw ScenarioError(path.string() + ": no manifest; this is not a vsgrasp run folder");
  const Json j = Json::parse(in, nullptr, false);
  if (j.is_discarded() || !j.contains("identity") || !j.contains("shard")) {
    throw ScenarioError(path.string() + ": not a valid manifest (not JSON or no identity/shard)");
  }
  return j;
}

}  // namespace vsgrasp::runs
