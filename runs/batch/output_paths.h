// The paths a command writes, checked before anything is written: the --out text made a safe folder path, a
// folder about to be replaced is one of ours, no output replaces an input, an output file's folder exists.
#pragma once

#include <filesystem>
#include <string>
#include <utility>
#include <vector>

namespace vsgrasp::runs {

/// `text` (the value of `flag`, e.g. "--out") as the folder to write: lexically normalised ("y/../keep"
/// is "keep", "x/" is "x"). Throws ScenarioError for an empty path and for one that names the current
/// folder, one of its parents or the root ("--out .", "x/..", "/"): replacing it would delete the
/// folder the command runs in.
std::filesystem::path output_folder_path(const std::string& text, const std::string& flag);

/// Throws ScenarioError naming `dir` unless it is absent, an empty folder, or a vsgrasp output folder (a
/// run, shard, merge, sweep or training: it holds manifest.json, summary.json, sweep.csv or
/// train_state.json). `why` says what was about to happen ("--overwrite would replace it").
void check_ours_to_replace(const std::filesystem::path& dir, const std::string& why);

/// Is `inner` the folder `outer` or inside it (both resolved: symlinks, "..", relative to the current
/// folder)?
bool path_within(const std::filesystem::path& inner, const std::filesystem::path& outer);

/// Throws ScenarioError when one of the command's input files or folders (flag, path; empty paths are
/// skipped) lies inside the output folder `dir` or its DIR.partial, which the command would replace.
void check_inputs_outside(const std::filesystem::path& dir,
                          const std::vector<std::pair<std::string, std::string>>& inputs);

/// Throws ScenarioError when the output file `out` (of `out_flag`) is the input file `in` (of `in_flag`).
void check_not_the_input(const std::filesystem::path& out, const std::string& out_flag,
                         const std::filesystem::path& in, const std::string& in_flag);

/// Prepares the output file `path` of `flag` (a PNG, a CSV): refuses an existing folder of that name,
/// creates the missing parent folders and checks the parent is writable; throws ScenarioError naming the
/// flag, the path and the reason. Writes nothing else.
void prepare_output_file(const std::filesystem::path& path, const std::string& flag);

}  // namespace vsgrasp::runs
