// `vsgrasp record`'s per-episode file (docs/learning.md): episode_NNNN/servo_frames.jsonl, one line per
// servo frame with the figures a servo law gets (the keys of the Python ServoLaw's command(s)) and the
// command chosen on it. Numbers are written so that they read back bit for bit.
#pragma once

#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>

#include "control/servo_law.h"

namespace vsgrasp::runs {

/// One servo frame: t_s, features_px, reference_px, feature_velocity_pxps, reference_velocity_pxps, used,
/// corner_depth_m, err_px, q_rad, camera_jacobian (6 rows), image_jacobian_px (8 rows), ibvs_qdot_radps;
/// then action (the command's joint speeds) and command ("command", "fallback" or "diverged").
nlohmann::ordered_json servo_frame_json(const control::IbvsOutput& ibvs, double t_s,
                                        const control::ServoCommand& command);

/// Appends the servo frames of one episode to `path` (created).
class ServoFrameWriter {
 public:
  explicit ServoFrameWriter(const std::filesystem::path& path);
  void operator()(const control::IbvsOutput& ibvs, double t_s, const control::ServoCommand& command);

 private:
  std::ofstream out_;
};

}  // namespace vsgrasp::runs
