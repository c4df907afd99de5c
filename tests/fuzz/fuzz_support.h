// What every fuzz target shares: the contract (an input is accepted, or refused with an error that carries
// UserInputError, the tool's mark of bad input; any other exception aborts, so libFuzzer keeps the input as
// a crash), a scratch folder of the process's own, the split of one input into several files, and the
// generated seeds of the targets whose inputs must match the program that reads them.
#pragma once

#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <functional>
#include <string>
#include <string_view>
#include <vector>

namespace vsgrasp::fuzz {

/// Runs `read` on one input. Returns when it accepts or throws a UserInputError; prints the exception's
/// type and message and aborts on any other exception.
void accept_or_refuse(const std::function<void()>& read);

/// The input as text.
std::string_view as_text(const std::uint8_t* data, std::size_t size);

/// A folder of this process under $TMPDIR (or /tmp), emptied by every call: the files of one input.
std::filesystem::path fresh_scratch_dir();

/// Writes `text` to `path` (creating its folder); aborts when it cannot (the fuzzer's own failure).
void write_file(const std::filesystem::path& path, std::string_view text);

/// The input's parts: `text` cut at each line "--8<--" (the seeds' separator), at most `parts` of them;
/// missing parts are empty.
std::vector<std::string_view> split_parts(std::string_view text, std::size_t parts);

/// The same parts joined again, for a generated seed.
std::string join_parts(const std::vector<std::string>& parts);

/// With VSGRASP_FUZZ_WRITE_SEED=FILE in the environment: writes `make_seed()` to FILE and exits 0 (the
/// seeds of the folder targets hold this program's own run identity, so they are made by the target).
void write_seed_if_asked(const std::function<std::string()>& make_seed);

}  // namespace vsgrasp::fuzz
