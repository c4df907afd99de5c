// PNG export of camera frames (OpenCV imgcodecs): the eye-in-hand image with overlays — detected corners
// (numbered by identity), true corners (ground truth, thin crosses), the face status and the grasp
// phase — and the overview image.
#pragma once

#include <filesystem>
#include <opencv2/core.hpp>
#include <string>

#include "runs/camera_rig.h"
#include "runs/control_command.h"

namespace vsgrasp::runs {

/// The eye-in-hand image as an OpenCV BGR image (a copy).
cv::Mat to_bgr_image(const render::RenderResult& image);
/// White text with a dark outline at text row `row` (20 px rows from the top).
void draw_label(cv::Mat& image, const std::string& text, int row);

/// Writes a PNG through `path`.tmp.png + rename (no half-written figure under the final name); throws
/// std::runtime_error naming the file.
void write_png_atomically(const std::filesystem::path& path, const cv::Mat& image);

/// Writes `dir`/eye_NNNNNN.png with overlays. `frame_index` numbers the camera frames of the episode;
/// `command` (closed-loop controllers) adds the predicted and reference corners and the image error.
void write_eye_frame(const std::filesystem::path& dir, int frame_index, const CameraFrame& frame,
                     const std::string& phase, const ControlCommand* command = nullptr);

/// Writes `dir`/overview_NNNNNN.png.
void write_overview_frame(const std::filesystem::path& dir, int frame_index,
                          const render::RenderResult& image, const std::string& phase);

}  // namespace vsgrasp::runs
