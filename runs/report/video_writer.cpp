#include "runs/report/video_writer.h"

#include <fcntl.h>
#include <signal.h>
#include <spawn.h>
#include <sys/mman.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cctype>
#include <cerrno>
#include <cstdlib>
#include <cstring>
#include <numeric>
#include <stdexcept>
#include <string_view>

#include "common/child_spawn.h"
#include "common/fd_write.h"

extern char** environ;

namespace vsgrasp::runs {
namespace {

namespace fs = std::filesystem;

const char* const kInstallHint = "install the Debian package ffmpeg (apt-get install ffmpeg)";

/// The first executable `name` in PATH; empty when there is none.
std::string find_in_path(const std::string& name) {
  const char* path = std::getenv("PATH");
  std::string_view rest = path ? path : "";
  while (!rest.empty()) {
    const std::size_t colon = rest.find(':');
    const std::string dir(rest.substr(0, colon));
    rest = colon == std::string_view::npos ? std::string_view() : rest.substr(colon + 1);
    if (dir.empty()) continue;
    const std::string candidate = dir + "/" + name;
    struct stat st;
    if (::stat(candidate.c_str(), &st) == 0 && S_ISREG(st.st_mode) && ::access(candidate.c_str(), X_OK) == 0)
      return candidate;
  }
  return {};
}

/// An anonymous in-memory file for a child's output (no pipe to drain while it runs).
int output_capture() {
  const int fd = ::memfd_create("vsgrasp-ffmpeg", MFD_CLOEXEC);
  if (fd < 0) throw std::runtime_error(std::string("memfd_create: ") + std::strerror(errno));
  return fd;
}

/// All of what a child wrote into `fd` (an output_capture()), read from its start.
std::string captured(int fd) {
  struct stat st;
  if (fd < 0 || ::fstat(fd, &st) != 0 || st.st_size <= 0) return {};
  std::string text(static_cast<std::size_t>(st.st_size), '\0');
  const ssize_t n = ::pread(fd, text.data(), text.size(), 0);
  text.resize(n > 0 ? static_cast<std::size_t>(n) : 0);
  return text;
}

/// Starts `program` with `args`; stdin from `in` (or /dev/null for -1), stdout and stderr into `out` and
/// `err` (or /dev/null). The child gets SIGPIPE's default action back and no other descriptor of ours
/// (the worker pipes are not close-on-exec). Returns the pid; throws naming the program.
pid_t spawn(const std::string& program, const std::vector<std::string>& args, int in, int out, int err) {
  posix_spawn_file_actions_t files;
  posix_spawn_file_actions_init(&files);
  const int targets[3] = {in, out, err};
  for (int fd = 0; fd < 3; ++fd) {
    if (targets[fd] >= 0) {
      posix_spawn_file_actions_adddup2(&files, targets[fd], fd);
    } else {
      posix_spawn_file_actions_addopen(&files, fd, "/dev/null", fd == 0 ? O_RDONLY : O_WRONLY, 0);
    }
  }
  posix_spawn_file_actions_addclosefrom_np(&files, 3);
  const ChildSpawnAttributes attr;

  std::vector<char*> argv;
  argv.push_back(const_cast<char*>(program.c_str()));
  for (const auto& a : args) argv.push_back(const_cast<char*>(a.c_str()));
  argv.push_back(nullptr);
  pid_t pid = -1;
  const int rc = ::posix_spawn(&pid, program.c_str(), &files, attr.get(), argv.data(), environ);
  posix_spawn_file_actions_destroy(&files);
  if (rc != 0) {
    std::string message = "cannot start ";
    message += program;
    message += ": ";
    message += std::strerror(rc);
    message += "; ";
    message += kInstallHint;
    throw std::runtime_error(message);
  }
  return pid;
}

/// Waits for `pid`; its exit status as a shell gives it (128 + n: killed by signal n).
int wait_exit(pid_t pid) {
  int status = 0;
  while (::waitpid(pid, &status, 0) < 0) {
    if (errno != EINTR) return -1;
  }
  return WIFSIGNALED(status) ? 128 + WTERMSIG(status) : WEXITSTATUS(status);
}

/// A child's messages on one line (the last 2000 characters).
std::string one_line(std::string text) {
  while (!text.empty() && std::isspace(static_cast<unsigned char>(text.back()))) text.pop_back();
  std::string line;
  if (text.size() > 2000) {
    line = "...";
    text.erase(0, text.size() - 2000);
  }
  for (const char c : text) {
    if (c == '\n') {
      line += "; ";
    } else if (c != '\r') {
      line += c;
    }
  }
  return line;
}

/// The ffmpeg program in PATH; throws naming the fix when there is none.
std::string ffmpeg_program() {
  std::string ffmpeg = find_in_path("ffmpeg");
  if (ffmpeg.empty()) {
    std::string message = "--video needs the ffmpeg program, which is not in PATH: ";
    message += kInstallHint;
    throw std::runtime_error(message);
  }
  return ffmpeg;
}

}  // namespace

std::string find_video_encoder() {
  const std::string ffmpeg = ffmpeg_program();
  const int out = output_capture();
  int status = -1;
  try {
    status = wait_exit(
        spawn(ffmpeg, {"-hide_banner", "-loglevel", "error", "-h", "encoder=libx264"}, -1, out, out));
  } catch (...) {
    ::close(out);
    throw;
  }
  const std::string help = captured(out);
  ::close(out);
  if (status != 0 || help.find("Encoder libx264") == std::string::npos) {
    std::string message = "--video needs ffmpeg with the libx264 encoder, which ";
    message += ffmpeg;
    message += " does not have (";
    message += one_line(help);
    message += "): ";
    message += kInstallHint;
    throw std::runtime_error(message);
  }
  return ffmpeg;
}

std::vector<std::string> ffmpeg_arguments(int width, int height, FrameRate rate, const fs::path& path) {
  const int g = std::gcd(rate.num, rate.den);
  std::vector<std::string> a = {"-hide_banner", "-nostdin", "-loglevel", "error",
                                // input: raw 8-bit BGR frames (OpenCV's order) on stdin
                                "-f", "rawvideo", "-pix_fmt", "bgr24", "-video_size",
                                std::to_string(width) + "x" + std::to_string(height), "-framerate",
                                std::to_string(rate.num / g) + "/" + std::to_string(rate.den / g), "-i",
                                "pipe:0"};
  if (width % 2 || height % 2) {  // yuv420p: even sizes; one black column / row, pixels stay put
    std::string pad = "pad=";
    pad += std::to_string(width + width % 2) + ":" + std::to_string(height + height % 2) + ":0:0:black";
    a.insert(a.end(), {"-vf", pad});
  }
  // output: H.264 that every player opens; one encoder thread (the same bytes on any machine, and the
  // run's parallelism is over episodes); no muxer version tag
  a.insert(a.end(), {"-c:v", "libx264", "-preset", "veryfast", "-crf", "18", "-threads", "1", "-pix_fmt",
                     "yuv420p", "-fflags", "+bitexact", "-f", "mp4", "-y", path.string()});
  return a;
}

VideoWriter::VideoWriter(fs::path path, FrameRate rate) : path_(std::move(path)), rate_(rate) {
  temp_ = path_;
  temp_ += ".tmp";
}

VideoWriter::~VideoWriter() { abandon(); }

void VideoWriter::start(int width, int height) {
  const std::string ffmpeg = ffmpeg_program();  // libx264 checked at the run's start
  ::signal(SIGPIPE, SIG_IGN);  // ffmpeg dying shows as EPIPE on the next frame, not as a killed run
  int fds[2];
  if (::pipe2(fds, O_CLOEXEC) != 0)
    throw std::runtime_error(std::string("cannot create a pipe to ffmpeg: ") + std::strerror(errno));
  ::fcntl(fds[1], F_SETPIPE_SZ, 1 << 20);  // room for a whole 640×480 frame (best effort)
  try {
    messages_ = output_capture();
    pid_ = spawn(ffmpeg, ffmpeg_arguments(width, height, rate_, temp_), fds[0], -1, messages_);
  } catch (...) {
    ::close(fds[0]);
    ::close(fds[1]);
    throw;
  }
  ::close(fds[0]);
  to_encoder_ = fds[1];
  width_ = width;
  height_ = height;
}

void VideoWriter::add(const cv::Mat& bgr) {
  if (bgr.type() != CV_8UC3) throw std::logic_error("VideoWriter::add: not an 8-bit BGR image");
  if (pid_ < 0 && frames_ == 0) start(bgr.cols, bgr.rows);
  if (pid_ < 0) throw std::logic_error("VideoWriter::add after finish");
  if (bgr.cols != width_ || bgr.rows != height_)
    throw std::logic_error("VideoWriter::add: the frame size changed in " + path_.string());
  const cv::Mat frame = bgr.isContinuous() ? bgr : bgr.clone();
  try {
    write_all(to_encoder_,
              std::string_view(reinterpret_cast<const char*>(frame.data), frame.total() * frame.elemSize()),
              "pipe to ffmpeg");
  } catch (const std::runtime_error& e) {
    fail(std::string(e.what()) + " at frame " + std::to_string(frames_));
  }
  ++frames_;
}

void VideoWriter::finish() {
  if (pid_ < 0) return;
  ::close(to_encoder_);
  to_encoder_ = -1;
  const int status = wait_for_encoder();
  if (status != 0) fail("ffmpeg exited with status " + std::to_string(status));
  std::error_code ec;
  fs::rename(temp_, path_, ec);
  if (ec) fail("cannot rename " + temp_.string() + ": " + ec.message());
  ::close(messages_);
  messages_ = -1;
}

int VideoWriter::wait_for_encoder() {
  const int status = wait_exit(pid_);
  pid_ = -1;
  return status;
}

std::string VideoWriter::encoder_message() const { return one_line(captured(messages_)); }

void VideoWriter::fail(const std::string& what) {
  if (to_encoder_ >= 0) ::close(to_encoder_);
  to_encoder_ = -1;
  std::string message = "cannot write the video ";
  message += path_.string();
  message += ": ";
  message += what;
  if (pid_ > 0) {
    const int status = wait_for_encoder();
    message += "; ffmpeg exited with status ";
    message += std::to_string(status);
  }
  const std::string said = encoder_message();
  if (!said.empty()) {
    message += "; ffmpeg said: ";
    message += said;
  }
  message += " (fix the cause, e.g. free disk space or ";
  message += kInstallHint;
  message += ", and continue the run with --resume)";
  abandon();
  throw std::runtime_error(message);
}

void VideoWriter::abandon() noexcept {
  if (to_encoder_ >= 0) ::close(to_encoder_);
  to_encoder_ = -1;
  if (pid_ > 0) {
    ::kill(pid_, SIGKILL);
    wait_exit(pid_);
    pid_ = -1;
  }
  if (messages_ >= 0) ::close(messages_);
  messages_ = -1;
  std::error_code ec;
  fs::remove(temp_, ec);
}

}  // namespace vsgrasp::runs
