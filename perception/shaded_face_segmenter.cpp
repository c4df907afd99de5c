#include "perception/shaded_face_segmenter.h"

#include <Eigen/LU>
#include <algorithm>
#include <climits>
#include <cmath>
#include <opencv2/imgproc.hpp>
#include <sstream>
#include <stdexcept>

#include "perception/blob_ranking.h"
#include "perception/support_check.h"

namespace vsgrasp::perception {
namespace {

constexpr int kCoarse = 4;            // the coarse pass averages kCoarse × kCoarse blocks
constexpr int kHistBins = 512;        // brightness histogram, 1 grey level per bin
constexpr float kSaturated = 245.0f;  // a smoothed channel this bright was clipped at 255

// The noise gain of a normalised 2-D Gaussian kernel (radius ⌈3σ⌉): (Σ w²) / (Σ w)² of its 1-D factor.
double gaussian_noise_gain(double sigma) {
  const int r = static_cast<int>(std::ceil(3 * sigma));
  double w_sum = 0, w_sq = 0;
  for (int i = -r; i <= r; ++i) {
    const double w = std::exp(-0.5 * i * i / (sigma * sigma));
    w_sum += w;
    w_sq += w * w;
  }
  return w_sq / (w_sum * w_sum);
}

}  // namespace

ShadedFaceSegmenter::ShadedFaceSegmenter(const ShadingOptions& shading, int min_area_px,
                                         double second_blob_fraction, double min_hole_fraction,
                                         int min_hole_px)
    : opt_(shading),
      min_area_px_(min_area_px),
      second_blob_fraction_(second_blob_fraction),
      min_hole_fraction_(min_hole_fraction),
      min_hole_px_(min_hole_px),
      hist_(kHistBins, 0) {
  const Eigen::Vector3f& c = opt_.object_rgb;
  const Eigen::Vector3f& o = opt_.occluder_rgb;
  if (!(c.sum() > 0.0f) || c.minCoeff() < 0.0f || !(o.sum() > 0.0f) || o.minCoeff() < 0.0f) {
    std::ostringstream msg;
    msg << "CornerDetector (kShading): object_rgb and occluder_rgb must be non-negative with a positive "
           "sum, got "
        << c.transpose() << " and " << o.transpose();
    throw std::invalid_argument(msg.str());
  }
  unit_ = c.normalized();
  {
    // p = the pixel's amount of the object colour in the basis (object colour, white), scaled to grey
    // levels of brightness: p(k · object colour + w · white) = k · |object colour| · 255
    const Eigen::Vector3f body = c, white = Eigen::Vector3f::Ones();
    Eigen::Matrix<float, 3, 2> b2;
    b2 << body, white;
    const Eigen::Matrix<float, 2, 3> pinv = (b2.transpose() * b2).inverse() * b2.transpose();
    dual_ = pinv.row(0).transpose() * body.norm();
  }
  chroma_ = c / c.sum();
  occluder_chroma_ = o / o.sum();
  to_grey_ = Eigen::Vector3f::Constant(1.0f / 3.0f) - chroma_;
  to_grey_sq_ = to_grey_.squaredNorm();
  if (!(opt_.chroma_tolerance > 0) || std::sqrt(to_grey_sq_) < 2 * opt_.chroma_tolerance ||
      !(opt_.smoothing_sigma_px > 0) || opt_.search_half_width_px < 3 || opt_.search_half_width_px > 16 ||
      !(opt_.min_face_contrast > 0) || !(opt_.max_edge_chi > 0) || !(opt_.outlier_sigma > 0))
    throw std::invalid_argument(
        "CornerDetector (kShading): object_rgb's chromaticity must lie at least 2·chroma_tolerance from "
        "grey; chroma_tolerance, smoothing_sigma_px, min_face_contrast, max_edge_chi, outlier_sigma must "
        "be > 0 and search_half_width_px in [3, 16]");
  if (!(opt_.top_aspect == 0 || opt_.top_aspect >= 1) || !(opt_.max_aspect_deviation >= 1))
    throw std::invalid_argument(
        "CornerDetector (kShading): top_aspect must be 0 (unknown) or >= 1 (long / short edge), "
        "max_aspect_deviation >= 1");
}

bool ShadedFaceSegmenter::is_object(float r, float g, float b) const {
  const float s = r + g + b;
  if (s < opt_.min_channel_sum) return false;
  const Eigen::Vector3f q = Eigen::Vector3f(r, g, b) / s - chroma_;
  const float t = q.dot(to_grey_) / to_grey_sq_;  // 0 = the body colour, 1 = grey (a white highlight)
  if (t > opt_.max_whitening || t < -0.5f) return false;
  return (q - t * to_grey_).squaredNorm() <= opt_.chroma_tolerance * opt_.chroma_tolerance;
}

bool ShadedFaceSegmenter::is_occluder(float r, float g, float b) const {
  if (std::max({r, g, b}) > opt_.occluder_max_value) return false;
  const float s = r + g + b;
  if (s < 3.0f) return true;  // black: no chromaticity to judge
  return (Eigen::Vector3f(r, g, b) / s - occluder_chroma_).norm() <= opt_.occluder_chroma_tolerance;
}

// Coarse pass: kCoarse × kCoarse block means (noise / kCoarse), the silhouette test per block, the
// largest blob → roi (padded for the smoothing, the edge profiles and the occluder probes).
void ShadedFaceSegmenter::coarse_region(const RgbImageView& image) {
  const int w = image.width, h = image.height;
  const int f = (w >= 8 * kCoarse && h >= 8 * kCoarse) ? kCoarse : 1;
  const int cw = w / f, ch = h / f;
  coarse_mask_.create(ch, cw, CV_8U);
  row_sum_.resize(3 * static_cast<std::size_t>(cw) * f);
  const float inv = 1.0f / static_cast<float>(f * f);
  for (int v = 0; v < ch; ++v) {
    // the f rows of a block row summed channel by channel (vectorisable), then f pixels per block
    std::fill(row_sum_.begin(), row_sum_.end(), std::uint16_t{0});
    for (int r = 0; r < f; ++r) {
      const std::uint8_t* src = image.pixel(0, v * f + r);
      for (std::size_t i = 0; i < row_sum_.size(); ++i)
        row_sum_[i] = static_cast<std::uint16_t>(row_sum_[i] + src[i]);
    }
    std::uint8_t* dst = coarse_mask_.ptr<std::uint8_t>(v);
    for (int u = 0; u < cw; ++u) {
      int sum[3] = {0, 0, 0};
      const std::uint16_t* q = &row_sum_[3 * static_cast<std::size_t>(u) * f];
      for (int i = 0; i < f; ++i, q += 3) {
        sum[0] += q[0];
        sum[1] += q[1];
        sum[2] += q[2];
      }
      dst[u] = is_object(sum[0] * inv, sum[1] * inv, sum[2] * inv) ? 255 : 0;
    }
  }
  const int n = cv::connectedComponentsWithStats(coarse_mask_, labels_, stats_, centroids_, 8, CV_32S);
  OnSupport on_tray;
  if (support_rgb_.sum() > 0)
    on_tray = [&](const cv::Rect& r) {
      return on_support(image, cv::Rect(r.x * f, r.y * f, r.width * f, r.height * f), support_rgb_);
    };
  const BlobRanking blobs = rank_components(stats_, n, focus_in(focus_, cv::Point2d(0, 0), f), on_tray);
  seg_.reason =
      blobs.none_on_support ? "object-coloured blobs, none on the tray" : "no pixel of the object colour";
  if (blobs.largest < 0) return;
  seg_.reason = "largest object-coloured blob below min_area_px";
  if (blobs.largest_area * f * f < min_area_px_ / 2) return;
  seg_.status = FaceStatus::kOccluded;
  seg_.reason = "face split into several blobs";
  if (blobs.split(second_blob_fraction_, 4)) return;
  const int best = blobs.largest;
  const int pad = f + static_cast<int>(std::ceil(3 * opt_.smoothing_sigma_px)) + opt_.search_half_width_px +
                  4 + static_cast<int>(std::ceil(opt_.occluder_probe_px)) + 6;
  const int x0 = std::max(0, stats_.at<int>(best, cv::CC_STAT_LEFT) * f - pad);
  const int y0 = std::max(0, stats_.at<int>(best, cv::CC_STAT_TOP) * f - pad);
  const int x1 = std::min(
      w, (stats_.at<int>(best, cv::CC_STAT_LEFT) + stats_.at<int>(best, cv::CC_STAT_WIDTH)) * f + pad);
  const int y1 = std::min(
      h, (stats_.at<int>(best, cv::CC_STAT_TOP) + stats_.at<int>(best, cv::CC_STAT_HEIGHT)) * f + pad);
  seg_.roi = cv::Rect(x0, y0, x1 - x0, y1 - y0);
  seg_.status = FaceStatus::kFound;
  seg_.reason = {};
}

// Full resolution in the roi: smoothing, brightness, the silhouette's largest blob and its holes.
bool ShadedFaceSegmenter::silhouette_blob() {
  const cv::Rect& roi = seg_.roi;
  const int k = 2 * static_cast<int>(std::ceil(3 * opt_.smoothing_sigma_px)) + 1;
  cv::GaussianBlur(scratch_, seg_.smoothed, cv::Size(k, k), opt_.smoothing_sigma_px, opt_.smoothing_sigma_px,
                   cv::BORDER_REPLICATE);
  seg_.brightness.create(roi.height, roi.width, CV_32F);
  cv::Mat& raw_mask = eroded_;  // reused as scratch here
  raw_mask.create(roi.height, roi.width, CV_8U);
  for (int v = 0; v < roi.height; ++v) {
    const float* c = seg_.smoothed.ptr<float>(v);
    float* b = seg_.brightness.ptr<float>(v);
    std::uint8_t* m = raw_mask.ptr<std::uint8_t>(v);
    for (int u = 0; u < roi.width; ++u, c += 3) {
      b[u] = dual_.x() * c[0] + dual_.y() * c[1] + dual_.z() * c[2];
      m[u] = is_object(c[0], c[1], c[2]) ? 255 : 0;
    }
  }
  Contours contours;
  std::vector<cv::Vec4i> hierarchy;
  cv::findContours(raw_mask, contours, hierarchy, cv::RETR_CCOMP, cv::CHAIN_APPROX_SIMPLE);
  const BlobRanking blobs = rank_outer_contours(contours, hierarchy, focus_in(focus_, roi.tl()));
  seg_.status = FaceStatus::kNotFound;
  seg_.reason = "largest object-coloured blob below min_area_px";
  if (blobs.too_small(min_area_px_)) return false;
  seg_.status = FaceStatus::kOccluded;
  seg_.reason = "hole in the face blob";
  const double hole_limit = std::max<double>(min_hole_px_, min_hole_fraction_ * blobs.largest_area);
  if (has_hole_over(contours, hierarchy, blobs.largest, hole_limit)) return false;
  seg_.reason = "face split into several blobs";
  if (blobs.split(second_blob_fraction_, 4)) return false;
  seg_.silhouette = cv::Mat::zeros(roi.height, roi.width, CV_8U);
  cv::drawContours(seg_.silhouette, contours, blobs.largest, cv::Scalar(255), cv::FILLED);
  seg_.status = FaceStatus::kFound;
  seg_.reason = {};
  return true;
}

// The top face: the silhouette's pixels at most max(min_face_contrast / 2, 3 σ) below the top's
// brightness (σ: the smoothed brightness's noise), and those with a saturated channel. The brightness has the
// white highlight removed, so the top is uniform up to noise.
// The per-channel noise: the MAD of horizontal neighbours' brightness differences inside the silhouette
// (1 px in; the few edge pixels among them do not move the median). Leaves the eroded silhouette in eroded_.
void ShadedFaceSegmenter::measure_noise(const RgbImageView& image) {
  const cv::Rect& roi = seg_.roi;
  cv::erode(seg_.silhouette, eroded_, cv::Mat(), cv::Point(-1, -1), 1);
  std::vector<int> diffs(257, 0);  // |Δb| of horizontal neighbours in the raw image, 0.25 level bins
  int n_diffs = 0;
  for (int v = 0; v < roi.height; v += 2) {
    const std::uint8_t* m = eroded_.ptr<std::uint8_t>(v);
    const std::uint8_t* raw = image.pixel(roi.x, roi.y + v);
    for (int u = 0; u + 1 < roi.width; ++u) {
      if (!m[u] || !m[u + 1]) continue;
      const std::uint8_t* p = raw + 3 * u;
      const float d = dual_.x() * (p[3] - p[0]) + dual_.y() * (p[4] - p[1]) + dual_.z() * (p[5] - p[2]);
      ++diffs[std::min(256, static_cast<int>(std::abs(d) * 4.0f))];
      ++n_diffs;
    }
  }
  double acc = 0, mad = 0;
  for (int i = 0; i <= 256; ++i) {
    acc += diffs[i];
    if (acc >= 0.5 * n_diffs) {
      mad = (i + 0.5) / 4.0;
      break;
    }
  }
  // per channel: the brightness's noise is the channels' times |dual_|; at least 8-bit quantisation's
  seg_.noise_sigma = std::max(0.3, 1.4826 * mad / std::sqrt(2.0) / dual_.norm());
  seg_.smoothed_noise_sigma = seg_.noise_sigma * gaussian_noise_gain(opt_.smoothing_sigma_px);
}

// Splits the silhouette into the top face and the rest: noise, the mask's brightness and its histogram,
// the top's level and threshold, then the top face's blob.
bool ShadedFaceSegmenter::split_top(const RgbImageView& image) {
  measure_noise(image);
  const double brightness_noise = mask_brightness_histogram();
  threshold_top(brightness_noise);
  return top_blob();
}

// The mask's brightness: smoothed on to mask_smoothing_sigma_px in all (the noise sets the threshold; the
// mask only seeds the quad, the edges come from the profiles), and its histogram over the eroded
// silhouette. Returns that brightness's noise.
double ShadedFaceSegmenter::mask_brightness_histogram() {
  const cv::Rect& roi = seg_.roi;
  const double s_mask = std::max(opt_.mask_smoothing_sigma_px, opt_.smoothing_sigma_px);
  const double s_extra = std::sqrt(s_mask * s_mask - opt_.smoothing_sigma_px * opt_.smoothing_sigma_px);
  if (s_extra > 0.05) {
    const int k = 2 * static_cast<int>(std::ceil(3 * s_extra)) + 1;
    cv::GaussianBlur(seg_.brightness, mask_brightness_, cv::Size(k, k), s_extra, s_extra,
                     cv::BORDER_REPLICATE);
  } else {
    mask_brightness_ = seg_.brightness;
  }
  const double brightness_noise = seg_.noise_sigma * gaussian_noise_gain(s_mask) * dual_.norm();
  std::fill(hist_.begin(), hist_.end(), 0);
  for (int v = 0; v < roi.height; ++v) {
    const std::uint8_t* m = eroded_.ptr<std::uint8_t>(v);
    const float* b = mask_brightness_.ptr<float>(v);
    for (int u = 0; u < roi.width; ++u)
      if (m[u]) ++hist_[std::clamp(static_cast<int>(b[u]), 0, kHistBins - 1)];
  }
  return brightness_noise;
}

// The top's level and threshold, whether side pixels lie below it, and the raw top mask in eroded_: at or
// above the threshold or saturated, within the silhouette, opened.
void ShadedFaceSegmenter::threshold_top(double brightness_noise) {
  const cv::Rect& roi = seg_.roi;
  seg_.top_level = top_level(brightness_noise);
  seg_.top_threshold = seg_.top_level - std::max(0.5 * opt_.min_face_contrast, 3.0 * brightness_noise);
  double below = 0;
  for (int i = 0; i < std::clamp(static_cast<int>(seg_.top_threshold), 0, kHistBins); ++i) below += hist_[i];
  seg_.sides_seen = below >= 10;

  // a saturated channel (a clipped highlight: only the top faces the light and the camera) is top too
  cv::Mat& top_raw = eroded_;
  cv::compare(mask_brightness_, seg_.top_threshold, top_raw, cv::CMP_GE);
  for (int v = 0; v < roi.height; ++v) {
    const float* c = seg_.smoothed.ptr<float>(v);
    std::uint8_t* t = top_raw.ptr<std::uint8_t>(v);
    for (int u = 0; u < roi.width; ++u, c += 3)
      if (std::max({c[0], c[1], c[2]}) >= kSaturated) t[u] = 255;
  }
  top_raw &= seg_.silhouette;
  cv::morphologyEx(top_raw, top_raw, cv::MORPH_OPEN, cv::Mat());
}

// The raw top mask's largest blob (holes filled) as the top face, unless too small or split; the side
// core is the silhouette without it, eroded by 3 px.
bool ShadedFaceSegmenter::top_blob() {
  const cv::Rect& roi = seg_.roi;
  Contours contours;
  cv::findContours(eroded_, contours, cv::RETR_EXTERNAL, cv::CHAIN_APPROX_SIMPLE, roi.tl());
  const BlobRanking blobs = rank_contours(contours);
  seg_.status = FaceStatus::kNotFound;
  seg_.reason = "top face blob below min_area_px";
  if (blobs.too_small(min_area_px_)) return false;
  seg_.status = FaceStatus::kOccluded;
  seg_.reason = "top face split into several blobs";
  if (blobs.split(second_blob_fraction_, 9)) return false;
  seg_.top = cv::Mat::zeros(roi.height, roi.width, CV_8U);
  cv::drawContours(seg_.top, contours, blobs.largest, cv::Scalar(255), cv::FILLED, cv::LINE_8, cv::noArray(),
                   INT_MAX, -roi.tl());
  cv::subtract(seg_.silhouette, seg_.top, seg_.side_core);
  cv::erode(seg_.side_core, seg_.side_core, cv::getStructuringElement(cv::MORPH_RECT, cv::Size(7, 7)));
  seg_.top_contour = std::move(contours[blobs.largest]);
  seg_.top_area_px = blobs.largest_area;
  seg_.status = FaceStatus::kFound;
  seg_.reason = {};
  return true;
}

// The top's brightness: the median of the brightest mode of the silhouette's brightness histogram that
// holds at least a fifth of its pixels. Modes: the peaks of the histogram smoothed by max(2, σ)
// levels, merged across every valley shallower than half the lower peak or narrower than
// min_face_contrast / 2.
double ShadedFaceSegmenter::top_level(double brightness_noise) {
  const double sh = std::max(2.0, brightness_noise);
  const int r = static_cast<int>(std::ceil(3 * sh));
  smooth_.assign(kHistBins, 0.0);
  for (int i = 0; i < kHistBins; ++i) {
    if (!hist_[i]) continue;
    for (int j = std::max(0, i - r); j <= std::min(kHistBins - 1, i + r); ++j)
      smooth_[j] += hist_[i] * std::exp(-0.5 * (j - i) * (j - i) / (sh * sh));
  }
  std::vector<int> peaks;
  for (int i = 0; i < kHistBins; ++i)
    if (smooth_[i] > 0 && (i == 0 || smooth_[i] > smooth_[i - 1]) &&
        (i == kHistBins - 1 || smooth_[i] >= smooth_[i + 1]))
      peaks.push_back(i);
  const auto valley = [&](int a, int b) {
    int v = a;
    for (int i = a; i <= b; ++i)
      if (smooth_[i] < smooth_[v]) v = i;
    return v;
  };
  for (bool merged = true; merged && peaks.size() > 1;) {
    merged = false;
    for (std::size_t k = 0; k + 1 < peaks.size(); ++k) {
      const int a = peaks[k], b = peaks[k + 1];
      const double lower = std::min(smooth_[a], smooth_[b]);
      if (smooth_[valley(a, b)] < 0.5 * lower && b - a >= 0.5 * opt_.min_face_contrast) continue;
      peaks.erase(peaks.begin() + static_cast<long>(smooth_[a] < smooth_[b] ? k : k + 1));
      merged = true;
      break;
    }
  }
  if (peaks.empty()) return 0;
  // basin k spans [start_k, start_{k+1}): the valleys between the peaks are the boundaries
  std::vector<int> start{0};
  for (std::size_t k = 0; k + 1 < peaks.size(); ++k) start.push_back(valley(peaks[k], peaks[k + 1]));
  start.push_back(kHistBins);
  double total = 0;
  for (int i = 0; i < kHistBins; ++i) total += hist_[i];
  for (int k = static_cast<int>(peaks.size()) - 1; k >= 0; --k) {
    double mass = 0;
    for (int i = start[k]; i < start[k + 1]; ++i) mass += hist_[i];
    if (mass < 0.2 * total) continue;
    double acc = 0;
    for (int i = start[k]; i < start[k + 1]; ++i) {
      acc += hist_[i];
      if (acc >= 0.5 * mass) return i + 0.5;
    }
  }
  return peaks.back() + 0.5;
}

// Both entries: reset, the coarse region, the roi as float, the silhouette; false when that failed.
bool ShadedFaceSegmenter::silhouette(const RgbImageView& image) {
  seg_.status = FaceStatus::kNotFound;
  seg_.reason = {};
  seg_.top_contour.clear();
  seg_.top_area_px = 0;
  seg_.sides_seen = false;
  coarse_region(image);
  if (seg_.status != FaceStatus::kFound) return false;
  const cv::Mat full(image.height, image.width, CV_8UC3, const_cast<std::uint8_t*>(image.data),
                     image.stride());
  full(seg_.roi).convertTo(scratch_, CV_32FC3);
  return silhouette_blob();
}

const ShadedSegmentation& ShadedFaceSegmenter::segment(const RgbImageView& image) {
  if (silhouette(image)) split_top(image);
  return seg_;
}

const ShadedSegmentation& ShadedFaceSegmenter::segment_silhouette(const RgbImageView& image) {
  if (silhouette(image)) measure_noise(image);
  return seg_;
}

}  // namespace vsgrasp::perception
