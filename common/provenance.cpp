#include "common/provenance.h"

#include <array>
#include <cstdint>
#include <cstdio>
#include <fstream>
#include <iterator>

namespace vsgrasp {
namespace {

std::string& stored() {
  static std::string line;
  return line;
}

std::string shell_output(const std::string& command) {
  std::string out;
  FILE* pipe = popen(command.c_str(), "r");
  if (!pipe) return out;
  std::array<char, 256> buf{};
  while (fgets(buf.data(), static_cast<int>(buf.size()), pipe)) out += buf.data();
  if (pclose(pipe) != 0) return "";
  while (!out.empty() && (out.back() == '\n' || out.back() == '\r')) out.pop_back();
  return out;
}

}  // namespace

std::string command_line(int argc, const char* const* argv) {
  std::string line;
  for (int i = 0; i < argc; ++i) {
    if (i) line += ' ';
    line += argv[i];
  }
  return line;
}

void remember_command_line(int argc, const char* const* argv) { stored() = command_line(argc, argv); }
const std::string& remembered_command_line() { return stored(); }

std::string source_commit(const std::string& exclude) {
  const std::string dir = VSGRASP_SOURCE_DIR;
  const std::string head = shell_output("git -C '" + dir + "' rev-parse HEAD 2>/dev/null");
  if (head.empty()) return "unknown";
  std::string status_cmd = "git -C '" + dir + "' status --porcelain --untracked-files=no";
  if (!exclude.empty()) status_cmd += " -- . ':(exclude)" + exclude + "'";
  const std::string status = shell_output(status_cmd + " 2>/dev/null");
  return status.empty() ? head : head + "-dirty";
}

std::string text_hash(std::string_view bytes) {
  std::uint64_t h = 0xcbf29ce484222325ULL;  // FNV-1a 64
  for (const char c : bytes) {
    h ^= static_cast<unsigned char>(c);
    h *= 0x100000001b3ULL;
  }
  char buf[17];
  std::snprintf(buf, sizeof buf, "%016llx", static_cast<unsigned long long>(h));
  return buf;
}

std::string file_hash(const std::filesystem::path& path) {
  if (path.empty()) return "";
  std::ifstream in(path, std::ios::binary);
  const std::string bytes{std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
  return text_hash(bytes);
}

}  // namespace vsgrasp
