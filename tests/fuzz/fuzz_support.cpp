#include "tests/fuzz/fuzz_support.h"

#include <unistd.h>

#include <cstdio>
#include <cstdlib>
#include <exception>
#include <fstream>
#include <typeinfo>

#include "common/user_input_error.h"

namespace vsgrasp::fuzz {
namespace fs = std::filesystem;

namespace {
constexpr std::string_view kSeparator = "\n--8<--\n";
}

void accept_or_refuse(const std::function<void()>& read) {
  try {
    read();
  } catch (const UserInputError&) {
    // refused with the tool's error type: the contract
  } catch (const std::exception& e) {
    std::fprintf(stderr, "fuzz: %s escaped instead of a UserInputError: %s\n", typeid(e).name(), e.what());
    std::abort();
  }
}

std::string_view as_text(const std::uint8_t* data, std::size_t size) {
  return {reinterpret_cast<const char*>(data), size};
}

fs::path fresh_scratch_dir() {
  static const fs::path dir = [] {
    const char* tmp = std::getenv("TMPDIR");
    return fs::path(tmp && *tmp ? tmp : "/tmp") / ("vsgrasp-fuzz-" + std::to_string(::getpid()));
  }();
  std::error_code ec;
  fs::remove_all(dir, ec);
  fs::create_directories(dir);
  return dir;
}

void write_file(const fs::path& path, std::string_view text) {
  fs::create_directories(path.parent_path());
  std::ofstream out(path, std::ios::binary);
  out.write(text.data(), static_cast<std::streamsize>(text.size()));
  if (!out) {
    std::fprintf(stderr, "fuzz: cannot write %s\n", path.c_str());
    std::abort();
  }
}

std::vector<std::string_view> split_parts(std::string_view text, std::size_t parts) {
  std::vector<std::string_view> out;
  while (out.size() + 1 < parts) {
    const std::size_t cut = text.find(kSeparator);
    if (cut == std::string_view::npos) break;
    out.push_back(text.substr(0, cut));
    text.remove_prefix(cut + kSeparator.size());
  }
  out.push_back(text);
  out.resize(parts);
  return out;
}

std::string join_parts(const std::vector<std::string>& parts) {
  std::string out;
  for (std::size_t i = 0; i < parts.size(); ++i) out += (i ? std::string(kSeparator) : "") + parts[i];
  return out;
}

void write_seed_if_asked(const std::function<std::string()>& make_seed) {
  const char* file = std::getenv("VSGRASP_FUZZ_WRITE_SEED");
  if (!file || !*file) return;
  write_file(file, make_seed());
  std::_Exit(0);  // not exit(): libFuzzer takes that for a finding
}

}  // namespace vsgrasp::fuzz
