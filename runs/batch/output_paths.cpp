#include "runs/batch/output_paths.h"

#include <unistd.h>

#include <cerrno>
#include <cstring>

#include "runs/scenario/scenario_error.h"

namespace vsgrasp::runs {
namespace fs = std::filesystem;

namespace {

fs::path resolved(const fs::path& p) {
  std::error_code ec;
  const fs::path r = fs::weakly_canonical(fs::absolute(p, ec), ec);
  return ec ? fs::absolute(p).lexically_normal() : r;
}

}  // namespace

bool path_within(const fs::path& inner, const fs::path& outer) {
  const fs::path a = resolved(inner), b = resolved(outer);
  auto i = a.begin(), o = b.begin();
  while (i != a.end() && o != b.end() && *i == *o) ++i, ++o;
  return o == b.end();
}

void check_inputs_outside(const fs::path& dir,
                          const std::vector<std::pair<std::string, std::string>>& inputs) {
  fs::path staging = dir;
  staging += ".partial";
  for (const auto& [flag, path] : inputs) {
    if (path.empty()) continue;
    for (const fs::path& d : {dir, staging})
      if (path_within(path, d))
        throw ScenarioError(flag + " " + path + " lies inside the output folder " + d.string() +
                            ", which this command writes and would replace: move it out or choose another "
                            "output folder");
  }
}

void check_not_the_input(const fs::path& out, const std::string& out_flag, const fs::path& in,
                         const std::string& in_flag) {
  if (!in.empty() && resolved(out) == resolved(in))
    throw ScenarioError(out_flag + " " + out.string() + " is the input " + in_flag + " " + in.string() +
                        ": writing it would destroy the input; choose another output file");
}

fs::path output_folder_path(const std::string& text, const std::string& flag) {
  if (text.empty()) throw ScenarioError(flag + ": an output folder is required (got an empty path)");
  fs::path p = fs::path(text).lexically_normal();
  if (p.has_relative_path() && p.filename().empty()) p = p.parent_path();  // "x/" -> "x"
  std::error_code ec;
  const fs::path here = fs::current_path(ec);
  const bool encloses_here = p.empty() || p == "." || p.filename() == ".." ||
                             resolved(p) == resolved(p).root_path() || (!ec && path_within(here, p));
  for (const auto& part : p)  // NAME_MAX; the last part gets ".partial" while it is written
    if (part.string().size() > (part == p.filename() ? 247u : 255u))
      throw ScenarioError(flag + ": the name '" + part.string().substr(0, 40) + "...' has " +
                          std::to_string(part.string().size()) +
                          " characters; a folder name may have at most 255, and the output folder's at most "
                          "247 (vsgrasp adds .partial while it writes)");
  if (encloses_here)
    throw ScenarioError(flag + " " + text +
                        ": names the current folder, one of its parents or the root; writing the output "
                        "there would replace the folder this command runs in: give a new folder name, "
                        "e.g. " +
                        flag + " out/mine");
  return p;
}

void check_ours_to_replace(const fs::path& dir, const std::string& why) {
  std::error_code ec;
  if (!fs::exists(dir, ec)) return;
  if (!fs::is_directory(dir, ec))
    throw ScenarioError(dir.string() + " exists and is not a folder (" + why +
                        "): remove it or choose another name");
  if (fs::is_empty(dir, ec)) return;
  for (const char* mark : {"manifest.json", "summary.json", "sweep.csv", "train_state.json"})
    if (fs::exists(dir / mark, ec)) return;
  throw ScenarioError(
      dir.string() +
      " is not a vsgrasp output folder (no manifest.json, summary.json, "
      "sweep.csv or train_state.json in it) and " +
      why +
      ": move it away or choose another output folder; vsgrasp does not delete folders it did "
      "not write");
}

void prepare_output_file(const fs::path& path, const std::string& flag) {
  std::error_code ec;
  if (path.empty() || !path.has_filename())
    throw ScenarioError(flag + " '" + path.string() + "': give a file name, e.g. " + flag + " out/fig.png");
  if (fs::is_directory(path, ec))
    throw ScenarioError(flag + " " + path.string() + " is a folder: give a file name inside it");
  const fs::path parent = path.has_parent_path() ? path.parent_path() : fs::path(".");
  fs::create_directories(parent, ec);
  if (ec || !fs::is_directory(parent))
    throw ScenarioError(flag + " " + path.string() + ": cannot create the folder " + parent.string() + ": " +
                        (ec ? ec.message() : "a file is in the way") + " (choose a writable place)");
  if (::access(parent.c_str(), W_OK) != 0)
    throw ScenarioError(flag + " " + path.string() + ": the folder " + parent.string() +
                        " is not writable: " + std::strerror(errno) + " (choose a writable place)");
}

}  // namespace vsgrasp::runs
