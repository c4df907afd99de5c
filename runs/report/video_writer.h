// H.264 video through the Debian `ffmpeg` program: raw BGR frames go down a pipe to
// `ffmpeg -f rawvideo -pix_fmt bgr24 ... -c:v libx264 -pix_fmt yuv420p`, which writes NAME.tmp.mp4;
// finish() renames it to NAME once ffmpeg has exited 0. Nothing half-written under the final name.
#pragma once

#include <sys/types.h>

#include <filesystem>
#include <opencv2/core.hpp>
#include <string>
#include <vector>

namespace vsgrasp::runs {

/// The ffmpeg program found in PATH, checked to have the libx264 encoder. Throws std::runtime_error
/// naming the fix (install the Debian package ffmpeg) when it is missing or cannot encode H.264.
std::string find_video_encoder();

/// Frames per second as a fraction (a camera period of whole physics steps: 240 / steps).
struct FrameRate {
  int num = 0, den = 1;
};

/// The arguments after argv[0] for `frames` of `width`×`height` BGR at `rate` into `path` (an mp4).
/// Odd sizes are padded by one black column / row on the right / bottom (yuv420p needs even ones).
std::vector<std::string> ffmpeg_arguments(int width, int height, FrameRate rate,
                                          const std::filesystem::path& path);

class VideoWriter {
 public:
  /// Nothing starts before the first frame; `path` is the final name (e.g. episode_NNNN/eye.mp4).
  VideoWriter(std::filesystem::path path, FrameRate rate);
  ~VideoWriter();  // unfinished: stops ffmpeg and removes the temporary file
  VideoWriter(const VideoWriter&) = delete;
  VideoWriter& operator=(const VideoWriter&) = delete;

  /// Appends one 8-bit BGR frame; the first one starts ffmpeg and fixes the size. Throws
  /// std::runtime_error naming the file and ffmpeg's message if ffmpeg has failed.
  void add(const cv::Mat& bgr);
  /// Waits for ffmpeg and renames the file into place; throws like add(). No frames: no file.
  void finish();
  int frames() const { return frames_; }

 private:
  void start(int width, int height);
  [[noreturn]] void fail(const std::string& what);
  int wait_for_encoder();  // ffmpeg's exit status as a shell gives it (128 + n: signal n)
  std::string encoder_message() const;
  void abandon() noexcept;

  std::filesystem::path path_, temp_;
  FrameRate rate_;
  int width_ = 0, height_ = 0, frames_ = 0;
  pid_t pid_ = -1;
  int to_encoder_ = -1;  // ffmpeg's stdin
  int messages_ = -1;    // ffmpeg's stderr (an anonymous in-memory file)
};

}  // namespace vsgrasp::runs
