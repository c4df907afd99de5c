#include "runs/episode/fig7.h"

#include <cmath>
#include <cstdio>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>
#include <stdexcept>

#include "runs/episode/frame_export.h"
#include "runs/report/png_file.h"

namespace vsgrasp::runs {
namespace {

cv::Mat annotated(const CameraFrame& frame, const ControlCommand& cmd) {
  cv::Mat image = to_bgr_image(frame.image);
  for (int i = 0; i < 4; ++i) {  // reference s*: cyan squares joined; detected corners: magenta circles
    const cv::Point2d a(cmd.reference_px[i].x(), cmd.reference_px[i].y());
    const cv::Point2d b(cmd.reference_px[(i + 1) % 4].x(), cmd.reference_px[(i + 1) % 4].y());
    cv::line(image, a, b, cv::Scalar(255, 255, 0), 1, cv::LINE_AA);
    cv::drawMarker(image, a, cv::Scalar(255, 255, 0), cv::MARKER_SQUARE, 12, 2);
    const cv::Point2d p(frame.detection.px[i].x(), frame.detection.px[i].y());
    cv::circle(image, p, 6, cv::Scalar(255, 0, 255), 2, cv::LINE_AA);
  }
  return image;
}

cv::Mat captioned(const cv::Mat& image, const std::string& caption) {
  cv::Mat out(image.rows + 40, image.cols, CV_8UC3, cv::Scalar(255, 255, 255));
  image.copyTo(out(cv::Rect(0, 0, image.cols, image.rows)));
  cv::putText(out, caption, cv::Point(10, image.rows + 27), cv::FONT_HERSHEY_SIMPLEX, 0.6,
              cv::Scalar(0, 0, 0), 1, cv::LINE_AA);
  return out;
}

}  // namespace

void Fig7Recorder::observe(const CameraFrame& frame, const ControlCommand& cmd) {
  if (!cmd.has_features || !frame.detection.complete || !std::isfinite(cmd.image_error_px)) return;
  if (initial_.empty()) {  // the first full view: where the visual servoing starts from
    initial_ = annotated(frame, cmd);
    initial_err_ = cmd.image_error_px;
    initial_t_ = frame.time_s;
  }
  if (!cmd.servoing) return;
  final_ = annotated(frame, cmd);
  final_err_ = cmd.image_error_px;
  final_t_ = frame.time_s;
}

void Fig7Recorder::write(const std::filesystem::path& path, const std::string& title) const {
  if (!ready()) return;
  const cv::Mat& last = final_.empty() ? initial_ : final_;
  char a[128], b[128];
  std::snprintf(a, sizeof a, "initial: first full view, t = %.2f s, e = %.2f px", initial_t_, initial_err_);
  if (final_.empty())
    std::snprintf(b, sizeof b, "final: the net never servoed in this episode");
  else
    std::snprintf(b, sizeof b, "final: last servoing frame, t = %.2f s, e = %.2f px", final_t_, final_err_);
  cv::Mat row;
  cv::hconcat(captioned(initial_, a), captioned(last, b), row);
  cv::Mat fig(row.rows + 30, row.cols, CV_8UC3, cv::Scalar(255, 255, 255));
  row.copyTo(fig(cv::Rect(0, 30, row.cols, row.rows)));
  cv::putText(fig, title + "   o detected corners   [] reference s*", cv::Point(10, 21),
              cv::FONT_HERSHEY_SIMPLEX, 0.6, cv::Scalar(0, 0, 0), 1, cv::LINE_AA);
  write_png_atomically(path, fig);
}

}  // namespace vsgrasp::runs
