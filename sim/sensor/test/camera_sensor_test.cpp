// The camera sensor's stages: blur kernel geometry, lens distortion against OpenCV's projection, noise
// statistics, determinism, and the fold check.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <opencv2/calib3d.hpp>
#include <opencv2/imgproc.hpp>

#include "sim/sensor/camera_sensor.h"
#include "sim/sensor/motion_blur.h"

namespace vsgrasp::sensor {
namespace {

PinholeIntrinsics camera_640() {
  return PinholeIntrinsics::from_vertical_fov(640, 480, 60.0 * std::numbers::pi / 180.0);
}

std::vector<std::uint8_t> grey_image(const PinholeIntrinsics& k, std::uint8_t level) {
  return std::vector<std::uint8_t>(static_cast<std::size_t>(k.width) * k.height * 3, level);
}

TEST(MotionBlur, KernelSumsToOneAndIsCentredHalfwayAlongTheShift) {
  for (const Eigen::Vector2d& shift :
       {Eigen::Vector2d(4, 0), Eigen::Vector2d(-2.5, 1.75), Eigen::Vector2d(0, -3)}) {
    cv::Point anchor;
    const cv::Mat k = motion_kernel(shift, anchor);
    double sum = 0, mx = 0, my = 0;
    for (int r = 0; r < k.rows; ++r)
      for (int c = 0; c < k.cols; ++c) {
        const double w = k.at<float>(r, c);
        sum += w;
        mx += w * (c - anchor.x);
        my += w * (r - anchor.y);
      }
    EXPECT_NEAR(sum, 1.0, 1e-5);
    EXPECT_NEAR(mx, -0.5 * shift.x(), 1e-3) << shift.transpose();
    EXPECT_NEAR(my, -0.5 * shift.y(), 1e-3) << shift.transpose();
  }
}

TEST(MotionBlur, AStepEdgeBecomesARampAsLongAsTheShift) {
  const PinholeIntrinsics k = camera_640();
  SensorSpec spec;
  spec.exposure_s = 0.01;
  CameraSensor sensor(k, spec, 1);
  std::vector<std::uint8_t> rgb = grey_image(k, 0);
  for (int v = 0; v < k.height; ++v)
    for (int u = 320; u < k.width; ++u)
      for (int c = 0; c < 3; ++c) rgb[(static_cast<std::size_t>(v) * k.width + u) * 3 + c] = 200;
  sensor.apply(rgb, Eigen::Vector2d(-4, 0));  // content moved right by 4 px during the exposure
  const auto at = [&](int u) { return static_cast<int>(rgb[(240 * k.width + u) * 3]); };
  EXPECT_EQ(at(314), 0);
  EXPECT_EQ(at(320), 200);  // the edge's final position is its rightmost blurred position, sharp side
  EXPECT_GT(at(317), 50);
  EXPECT_LT(at(317), 150);
  EXPECT_NEAR(at(318), 124, 2);  // 10.5 of 17 quarter-pixel taps on the bright side: 200 · 10.5 / 17
}

TEST(LensDistortion, ABrightDotLandsWhereOpenCvProjectsIt) {
  const PinholeIntrinsics k = camera_640();
  LensDistortion d;
  d.k1 = -0.2;
  d.k2 = 0.05;
  d.p1 = 0.001;
  d.p2 = -0.002;
  const LensDistorter lens(k, d);
  const cv::Point3d point(0.5, -0.35, 1.0);  // normalised (x, y) in the outer part of the image
  std::vector<cv::Point2d> ideal, distorted;
  const std::array<double, 5> c = d.coefficients();
  cv::projectPoints(std::vector<cv::Point3d>{point}, cv::Vec3d(0, 0, 0), cv::Vec3d(0, 0, 0), camera_matrix(k),
                    cv::noArray(), ideal);
  cv::projectPoints(std::vector<cv::Point3d>{point}, cv::Vec3d(0, 0, 0), cv::Vec3d(0, 0, 0), camera_matrix(k),
                    cv::Mat(1, 5, CV_64F, const_cast<double*>(c.data())), distorted);
  // a Gaussian dot (σ = 2 px) at the ideal position
  cv::Mat img(k.height, k.width, CV_8UC3, cv::Scalar::all(0));
  for (int v = 0; v < k.height; ++v)
    for (int u = 0; u < k.width; ++u) {
      const double r2 = std::pow(u - ideal[0].x, 2) + std::pow(v - ideal[0].y, 2);
      img.at<cv::Vec3b>(v, u) =
          cv::Vec3b::all(static_cast<std::uint8_t>(std::lround(250 * std::exp(-r2 / 8))));
    }
  cv::Mat out;
  lens.apply(img, out);
  double sw = 0, su = 0, sv = 0;
  for (int v = 0; v < k.height; ++v)
    for (int u = 0; u < k.width; ++u) {
      const double w = out.at<cv::Vec3b>(v, u)[0];
      sw += w;
      su += w * u;
      sv += w * v;
    }
  ASSERT_GT(sw, 0);
  EXPECT_GT(std::hypot(distorted[0].x - ideal[0].x, distorted[0].y - ideal[0].y), 10.0);  // a real shift
  EXPECT_NEAR(su / sw, distorted[0].x, 0.2);
  EXPECT_NEAR(sv / sw, distorted[0].y, 0.2);
}

TEST(LensDistortion, FoldingCoefficientsAreRefusedAndMildOnesAccepted) {
  const PinholeIntrinsics k = camera_640();
  LensDistortion mild;
  mild.k1 = -0.2;
  EXPECT_FALSE(distortion_folds(k, mild));
  LensDistortion folding;
  folding.k1 = -0.6;  // 1 + 3 k1 r² < 0 inside the image corners (r ≈ 0.96)
  ASSERT_TRUE(distortion_folds(k, folding));
  EXPECT_NE(distortion_folds(k, folding)->find("folds"), std::string::npos);
  EXPECT_THROW(LensDistorter(k, folding), std::invalid_argument);
  LensDistortion nan;
  nan.k2 = std::nan("");
  EXPECT_TRUE(distortion_folds(k, nan));
}

TEST(SensorNoise, ShotPlusReadNoiseHasTheModelsStandardDeviation) {
  const PinholeIntrinsics k = camera_640();
  SensorSpec spec;
  spec.shot_noise = true;
  spec.gain_e_per_dn = 20.0;  // grey 100 = 2000 e⁻: shot σ = √2000 e⁻ = 2.24 DN
  spec.read_noise_e = 40.0;   // 2 DN
  CameraSensor sensor(k, spec, 7);
  std::vector<std::uint8_t> rgb = grey_image(k, 100);
  sensor.apply(rgb, Eigen::Vector2d::Zero());
  double sum = 0, sq = 0;
  for (std::uint8_t c : rgb) {
    sum += c;
    sq += static_cast<double>(c) * c;
  }
  const double n = static_cast<double>(rgb.size());
  const double mean = sum / n, sd = std::sqrt(sq / n - mean * mean);
  EXPECT_NEAR(mean, 100.0, 0.05);
  EXPECT_NEAR(sd, std::sqrt(100.0 / 20.0 + 4.0) * std::sqrt(1.0 + 1.0 / 108.0), 0.06);  // + rounding var 1/12
}

TEST(CameraSensor, SameSeedSameImagesOtherSeedOtherImages) {
  const PinholeIntrinsics k = camera_640();
  SensorSpec spec;
  spec.exposure_s = 0.01;
  spec.read_noise_e = 100.0;
  CameraSensor a(k, spec, 3), b(k, spec, 3), c(k, spec, 4);
  for (int frame = 0; frame < 3; ++frame) {
    std::vector<std::uint8_t> ia = grey_image(k, 120), ib = ia, ic = ia;
    a.apply(ia, Eigen::Vector2d(1.5, 0.5));
    b.apply(ib, Eigen::Vector2d(1.5, 0.5));
    c.apply(ic, Eigen::Vector2d(1.5, 0.5));
    EXPECT_EQ(ia, ib);
    EXPECT_NE(ia, ic);
  }
}

TEST(CameraSensor, NoStageLeavesTheImageUntouchedAndBadValuesThrow) {
  const PinholeIntrinsics k = camera_640();
  CameraSensor none(k, SensorSpec{}, 1);
  std::vector<std::uint8_t> rgb = grey_image(k, 77);
  rgb[1000] = 3;
  const std::vector<std::uint8_t> before = rgb;
  none.apply(rgb, Eigen::Vector2d(5, 5));  // exposure 0: no blur
  EXPECT_EQ(rgb, before);
  SensorSpec bad;
  bad.exposure_s = -1;
  EXPECT_THROW(CameraSensor(k, bad, 1), std::invalid_argument);
  bad = {};
  bad.read_noise_e = 1;
  bad.gain_e_per_dn = 0;
  EXPECT_THROW(CameraSensor(k, bad, 1), std::invalid_argument);
}

TEST(CameraSensor, ExposureShiftScalesTheFrameToFrameMotion) {
  const Eigen::Vector2d s = exposure_shift_px({100, 50}, {96, 52}, 0.02, 0.01);
  EXPECT_DOUBLE_EQ(s.x(), -2.0);
  EXPECT_DOUBLE_EQ(s.y(), 1.0);
}

}  // namespace
}  // namespace vsgrasp::sensor
