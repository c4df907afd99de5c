#include "runs/batch/results_log.h"

#include <fcntl.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <set>
#include <stdexcept>

#include "common/fd_write.h"
#include "runs/scenario/scenario_error.h"

namespace vsgrasp::runs {
namespace fs = std::filesystem;

namespace {

std::string errno_text() { return std::strerror(errno); }

}  // namespace

ResultsLog::ResultsLog(const fs::path& path) : path_(path) {
  fd_ = ::open(path.c_str(), O_WRONLY | O_CREAT | O_APPEND | O_CLOEXEC, 0644);
  if (fd_ < 0) throw_io_failure("cannot open " + path.string() + " for appending");
}

ResultsLog::~ResultsLog() {
  if (fd_ >= 0) ::close(fd_);
}

void ResultsLog::append(const std::string& line) {
  write_all(
      fd_, line + "\n",
      "cannot append to " + path_.string());  // one write: a kill leaves a whole line or a torn last one
  if (::fsync(fd_) != 0) throw_io_failure("cannot fsync " + path_.string());
}

std::vector<std::string> recover_results(const fs::path& path, const std::vector<int>& episode_order) {
  std::vector<std::string> lines;
  if (!fs::exists(path)) return lines;
  std::string text;
  {
    const int fd = ::open(path.c_str(), O_RDONLY | O_CLOEXEC);
    if (fd < 0) throw std::runtime_error("cannot read " + path.string() + ": " + errno_text());
    char buf[1 << 16];
    ssize_t n;
    while ((n = ::read(fd, buf, sizeof buf)) > 0) text.append(buf, static_cast<std::size_t>(n));
    ::close(fd);
  }
  std::size_t kept = 0, begin = 0;
  while (begin < text.size()) {
    const std::size_t end = text.find('\n', begin);
    if (end == std::string::npos) break;  // torn last line
    const std::string line = text.substr(begin, end - begin);
    const auto j = nlohmann::ordered_json::parse(line, nullptr, false);
    if (j.is_discarded() || !j.is_object() || !j.contains("episode") || !j["episode"].is_number_integer())
      break;
    const std::size_t k = lines.size();
    if (k >= episode_order.size() || j["episode"].get<int>() != episode_order[k]) {
      throw ScenarioError(path.string() + ": line " + std::to_string(k + 1) + " is episode " +
                          std::to_string(j["episode"].get<int>()) + ", but this run's episode " +
                          std::to_string(k + 1) + " is " +
                          (k < episode_order.size() ? std::to_string(episode_order[k]) : "none") +
                          ": the folder holds another run; give another --out or pass --overwrite");
    }
    lines.push_back(line);
    begin = kept = end + 1;
  }
  if (kept < text.size()) fs::resize_file(path, kept);
  return lines;
}

std::vector<std::string> keep_finished_episodes(const fs::path& staging,
                                                const std::vector<int>& episode_order) {
  std::vector<std::string> lines = recover_results(staging / "results.jsonl", episode_order);
  const std::set<int> kept(episode_order.begin(), episode_order.begin() + static_cast<long>(lines.size()));
  for (const auto& e : fs::directory_iterator(staging)) {
    const std::string name = e.path().filename().string();
    const bool episode = name.rfind("episode_", 0) == 0 && e.is_directory();
    if ((episode && !kept.count(std::stoi(name.substr(8)))) || e.path().extension() == ".tmp")
      fs::remove_all(e.path());
  }
  return lines;
}

void sync_path(const fs::path& path) {
  const int fd = ::open(path.c_str(), O_RDONLY | O_CLOEXEC);
  if (fd < 0) throw std::runtime_error("cannot open " + path.string() + " to sync it: " + errno_text());
  ::fsync(fd);
  ::close(fd);
}

void sync_tree(const fs::path& dir) {
  for (const auto& e : fs::recursive_directory_iterator(dir))
    if (e.is_regular_file()) sync_path(e.path());
  sync_path(dir);
}

}  // namespace vsgrasp::runs
