#include "runs/episode/frame_export.h"

#include <cmath>
#include <cstdio>
#include <opencv2/imgproc.hpp>
#include <stdexcept>

#include "runs/report/png_file.h"

namespace vsgrasp::runs {
namespace {

std::filesystem::path frame_path(const std::filesystem::path& dir, const char* prefix, int index) {
  char name[64];
  std::snprintf(name, sizeof name, "%s_%06d.png", prefix, index);
  return dir / name;
}

}  // namespace

cv::Mat to_bgr_image(const render::RenderResult& image) {
  cv::Mat rgb(image.height, image.width, CV_8UC3, const_cast<std::uint8_t*>(image.rgb.data()));
  cv::Mat bgr;
  cv::cvtColor(rgb, bgr, cv::COLOR_RGB2BGR);
  return bgr;
}

void draw_label(cv::Mat& image, const std::string& text, int row) {
  const cv::Point at(8, 20 + 20 * row);
  cv::putText(image, text, at, cv::FONT_HERSHEY_SIMPLEX, 0.5, cv::Scalar(0, 0, 0), 3, cv::LINE_AA);
  cv::putText(image, text, at, cv::FONT_HERSHEY_SIMPLEX, 0.5, cv::Scalar(255, 255, 255), 1, cv::LINE_AA);
}

cv::Mat eye_frame_image(const CameraFrame& frame, const std::string& phase, const ControlCommand* command) {
  cv::Mat image = to_bgr_image(frame.image);
  const bool features = command && command->has_features;
  if (features) {
    // reference s*: cyan quad; prediction used by the controller: orange diamonds
    for (int i = 0; i < 4; ++i) {
      const auto& a = command->reference_px[i];
      const auto& b = command->reference_px[(i + 1) % 4];
      cv::line(image, cv::Point2d(a.x(), a.y()), cv::Point2d(b.x(), b.y()), cv::Scalar(255, 255, 0), 1,
               cv::LINE_AA);
      const auto& p = command->predicted_px[i];
      cv::drawMarker(image, cv::Point2d(p.x(), p.y()), cv::Scalar(0, 140, 255), cv::MARKER_DIAMOND, 10, 2);
    }
  }
  // true corners: thin yellow crosses
  for (const auto& t : frame.true_px) {
    if (t)
      cv::drawMarker(image, cv::Point2d(t->x(), t->y()), cv::Scalar(0, 220, 255), cv::MARKER_CROSS, 14, 1);
  }
  // detected corners: magenta circles with their identity
  if (frame.detection.complete) {
    for (int i = 0; i < 4; ++i) {
      const cv::Point2d p(frame.detection.px[i].x(), frame.detection.px[i].y());
      cv::circle(image, p, 6, cv::Scalar(255, 0, 255), 2, cv::LINE_AA);
      cv::putText(image, std::to_string(i), p + cv::Point2d(7, -7), cv::FONT_HERSHEY_SIMPLEX, 0.5,
                  cv::Scalar(255, 0, 255), 1, cv::LINE_AA);
    }
  }
  char text[128];
  std::snprintf(text, sizeof text, "t=%.2f s  phase %s", frame.time_s, phase.c_str());
  draw_label(image, text, 0);
  draw_label(image,
             "corners: " + std::string(frame.detection.reason.empty() ? "found" : frame.detection.reason), 1);
  if (features && std::isfinite(command->image_error_px)) {
    std::snprintf(text, sizeof text, "image error e = %.2f px (eq. 14)", command->image_error_px);
    draw_label(image, text, 2);
  }
  draw_label(
      image,
      features ? "o detected  + true  <> predicted  [] reference" : "o detected   + true (ground truth)",
      features ? 3 : 2);
  return image;
}

cv::Mat overview_frame_image(const render::RenderResult& image, const std::string& phase) {
  cv::Mat bgr = to_bgr_image(image);
  draw_label(bgr, "overview   phase " + phase, 0);
  return bgr;
}

void write_frame_png(const std::filesystem::path& dir, const char* camera, int frame_index,
                     const cv::Mat& image) {
  write_png_atomically(frame_path(dir, camera, frame_index), image);
}

}  // namespace vsgrasp::runs
