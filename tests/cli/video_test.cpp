// `vsgrasp run --video`: eye.mp4 and overview.mp4 per episode, checked with ffprobe against the
// episode's own logs (frame count = trajectory.csv rows, frame rate = 1 / the logged camera period, size =
// the resolved scenario's camera); and the failures: no ffmpeg in PATH (exit 1 before anything is written),
// ffmpeg dying during an episode (exit 1 naming the file, no mp4 left, no death by SIGPIPE).
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <nlohmann/json.hpp>
#include <regex>

#include "tests/support/cli_runner.h"

namespace vsgrasp::tests {
namespace {
namespace fs = std::filesystem;
using Json = nlohmann::json;

const std::string kPaper = std::string(VSGRASP_ASSETS_DIR) + "/scenarios/paper.yaml";

/// A short oracle run of paper.yaml with --video into `out`, plus `extra`.
std::vector<std::string> video_run(const std::string& out, const std::vector<std::string>& extra) {
  std::vector<std::string> a = {"run", "--controller", "oracle", "--scenario", kPaper, "--seed", "1"};
  a.insert(a.end(), {"--set", "episode_timeout_s=2", "--video", "--quiet", "--out", out});
  a.insert(a.end(), extra.begin(), extra.end());
  return a;
}

/// stdout of a shell command (its exit status in `status`).
std::string shell_output(const std::string& command, int& status) {
  std::string text;
  FILE* pipe = ::popen(command.c_str(), "r");
  if (!pipe) return text;
  char buffer[4096];
  for (std::size_t n; (n = std::fread(buffer, 1, sizeof buffer, pipe)) > 0;) text.append(buffer, n);
  status = ::pclose(pipe);
  return text;
}

/// ffprobe's view of the first video stream of `file`, decoding every frame.
Json probe(const fs::path& file) {
  std::string command = "ffprobe -v error -select_streams v:0 -count_frames -show_entries ";
  command += "stream=codec_name,pix_fmt,r_frame_rate,nb_read_frames,width,height -of json ";
  command += shell_quote(file.string());
  int status = -1;
  const std::string text = shell_output(command, status);
  EXPECT_EQ(status, 0) << command << "\n" << text << "(ffprobe comes with the Debian package ffmpeg)";
  const Json j = Json::parse(text, nullptr, false);
  if (j.is_discarded() || !j.contains("streams") || j["streams"].empty()) {
    ADD_FAILURE() << "no video stream in " << file << ":\n" << text;
    return Json::object();
  }
  return j["streams"][0];
}

/// "48/1" → 48.
double fraction(const std::string& text) {
  const std::size_t slash = text.find('/');
  if (slash == std::string::npos) return std::stod(text);
  return std::stod(text.substr(0, slash)) / std::stod(text.substr(slash + 1));
}

/// Every path under `root` whose name contains ".mp4" (final or temporary).
std::vector<std::string> mp4_files(const fs::path& root) {
  std::vector<std::string> found;
  for (const auto& f : list_files(root))
    if (f.find(".mp4") != std::string::npos) found.push_back(f);
  return found;
}

/// Checks one episode's two videos against its trajectory.csv, results line and the run's camera.
void expect_videos_match_episode(const fs::path& run, const Json& result, int width, int height) {
  char name[32];
  std::snprintf(name, sizeof name, "episode_%04d", result["episode"].get<int>());
  const fs::path episode = run / name;
  const auto rows = read_lines(episode / "trajectory.csv");
  ASSERT_GE(rows.size(), 3u) << episode;
  const int frames = static_cast<int>(rows.size()) - 1;  // one row per camera frame (no --log-steps)
  EXPECT_EQ(frames, result["camera_frames"].get<int>()) << result.dump();
  const double period_s = std::stod(split_csv(rows[2])[0]) - std::stod(split_csv(rows[1])[0]);
  for (const char* video : {"eye.mp4", "overview.mp4"}) {
    SCOPED_TRACE(episode / video);
    ASSERT_TRUE(fs::exists(episode / video));
    const Json s = probe(episode / video);
    EXPECT_EQ(s.value("codec_name", ""), "h264");
    EXPECT_EQ(s.value("pix_fmt", ""), "yuv420p");
    EXPECT_NEAR(fraction(s.value("r_frame_rate", "0/1")), 1.0 / period_s, 1e-6) << s.dump();
    EXPECT_EQ(std::stoi(s.value("nb_read_frames", "-1")), frames) << s.dump();
    EXPECT_EQ(s.value("width", 0), width);
    EXPECT_EQ(s.value("height", 0), height);
  }
}

TEST(CliVideo, TwoJobsWriteOneH264FramePerCameraFrameAtTheCameraRate) {
  ScratchDir dir("video");
  const CliResult r = run_cli(dir.path(), video_run("out", {"--episodes", "2", "--jobs", "2"}));
  ASSERT_EQ(r.exit_code, 0) << r.describe();
  const Json camera = Json::parse(read_file(dir / "out" / "manifest.json"))["scenario"]["camera"];
  const auto lines = read_lines(dir / "out" / "results.jsonl");
  ASSERT_EQ(lines.size(), 2u);
  for (const auto& line : lines)
    expect_videos_match_episode(dir / "out", Json::parse(line), camera["width"], camera["height"]);
  for (const auto& f : mp4_files(dir / "out"))
    EXPECT_EQ(f.substr(f.size() - 4), ".mp4") << "temporary file left behind: " << f;
}

TEST(CliVideo, OddImageSizeIsPaddedToEven) {
  ScratchDir dir("video_odd");
  const CliResult r = run_cli(dir.path(), video_run("out", {"--episodes", "1", "--set", "camera.width=161",
                                                            "--set", "camera.height=121"}));
  ASSERT_EQ(r.exit_code, 0) << r.describe();
  expect_videos_match_episode(dir / "out", Json::parse(read_lines(dir / "out" / "results.jsonl").at(0)), 162,
                              122);
}

TEST(CliVideo, NoFfmpegInPathExits1BeforeWritingAnything) {
  ScratchDir dir("video_noffmpeg");
  // a PATH with timeout(1) only (run_cli's wrapper needs it), no ffmpeg
  const fs::path bin = dir / "bin";
  fs::create_directories(bin);
  int status = -1;
  std::string timeout = shell_output("command -v timeout", status);
  while (!timeout.empty() && timeout.back() == '\n') timeout.pop_back();
  ASSERT_FALSE(timeout.empty());
  fs::create_symlink(timeout, bin / "timeout");
  const CliResult r =
      run_cli(dir.path(), video_run("out", {"--episodes", "1"}), "PATH=" + bin.string() + " ");
  EXPECT_EQ(r.exit_code, 1) << r.describe();
  EXPECT_NE(r.err.find("ffmpeg"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("apt-get install ffmpeg"), std::string::npos) << r.err;
  EXPECT_FALSE(fs::exists(dir / "out")) << r.err;
  EXPECT_FALSE(fs::exists(dir / "out.partial")) << "the check must come before the run folder";
  EXPECT_TRUE(mp4_files(dir.path()).empty());
}

TEST(CliVideo, FfmpegDyingStopsTheRunNamingTheFileAndLeavesNoMp4) {
  ScratchDir dir("video_ffmpeg_dies");
  // an ffmpeg that passes the start-up check, then creates its output and fails without reading a frame
  const fs::path bin = dir / "bin";
  fs::create_directories(bin);
  write_file(bin / "ffmpeg",
             "#!/bin/sh\n"
             "case \"$*\" in *encoder=libx264*) echo 'Encoder libx264 [fake]'; exit 0;; esac\n"
             "for a; do last=$a; done\n"
             ": > \"$last\"\n"
             "echo 'fake ffmpeg: simulated encoder failure' >&2\n"
             "exit 1\n");
  fs::permissions(bin / "ffmpeg", fs::perms::owner_all);
  const CliResult r =
      run_cli(dir.path(), video_run("out", {"--episodes", "1"}), "PATH=" + bin.string() + ":\"$PATH\" ");
  EXPECT_EQ(r.exit_code, 1) << "128 + 13 would be a death by SIGPIPE\n" << r.describe();
  // the first write that finds ffmpeg gone: eye's or overview's, as the two processes' timing falls
  EXPECT_TRUE(std::regex_search(r.err, std::regex("episode_0000/(eye|overview)\\.mp4"))) << r.err;
  EXPECT_NE(r.err.find("simulated encoder failure"), std::string::npos) << r.err;
  EXPECT_TRUE(mp4_files(dir.path()).empty()) << "left: " << mp4_files(dir.path()).front();
}

}  // namespace
}  // namespace vsgrasp::tests
