// Camera frames with overlays, drawn once for the PNG export (OpenCV imgcodecs) and the video writer:
// the eye-in-hand image with detected corners (numbered by identity), true corners (ground truth, thin
// crosses), the face status and the grasp phase, and the overview image.
#pragma once

#include <filesystem>
#include <opencv2/core.hpp>
#include <string>

#include "runs/controllers/episode_controller.h"
#include "runs/episode/camera_rig.h"

namespace vsgrasp::runs {

/// The eye-in-hand image as an OpenCV BGR image (a copy).
cv::Mat to_bgr_image(const render::RenderResult& image);
/// White text with a dark outline at text row `row` (20 px rows from the top).
void draw_label(cv::Mat& image, const std::string& text, int row);

/// The eye-in-hand image with the overlays of the exported frames (PNG and video): detected, true and
/// (with `command`) predicted and reference corners, face status, phase, image error.
cv::Mat eye_frame_image(const CameraFrame& frame, const std::string& phase,
                        const ControlCommand* command = nullptr);
/// The overview image with its phase label.
cv::Mat overview_frame_image(const render::RenderResult& image, const std::string& phase);

/// Writes `dir`/`camera`_NNNNNN.png ("eye", "overview"); `frame_index` numbers the episode's camera frames.
void write_frame_png(const std::filesystem::path& dir, const char* camera, int frame_index,
                     const cv::Mat& image);

}  // namespace vsgrasp::runs
