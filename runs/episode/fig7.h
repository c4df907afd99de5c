// The paper's Fig. 7 for one episode: the eye-in-hand image at the first full view of the face (initial:
// where the visual servoing starts from) and at the last servoing frame with a full view (final), side by
// side, each with the four detected corners, the reference features s* and e (eq. 14) written under it.
#pragma once

#include <filesystem>
#include <opencv2/core.hpp>

#include "runs/controllers/episode_controller.h"
#include "runs/episode/camera_rig.h"

namespace vsgrasp::runs {

class Fig7Recorder {
 public:
  /// Call every camera frame; keeps the first frame with all four corners found and matched to s*, and the
  /// latest such servoing frame.
  void observe(const CameraFrame& frame, const ControlCommand& command);
  bool ready() const { return !initial_.empty(); }
  /// Writes the figure (throws std::runtime_error if it cannot); nothing when no frame qualified.
  void write(const std::filesystem::path& path, const std::string& title) const;

 private:
  cv::Mat initial_, final_;
  double initial_err_ = 0, final_err_ = 0, initial_t_ = 0, final_t_ = 0;
};

}  // namespace vsgrasp::runs
