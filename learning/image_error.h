#pragma once
/// \file
/// The image error of paper eq. (14): e = (1/N) Σ_i ‖(x_i^r, y_i^r) − (x_i^p, y_i^p)‖, the mean distance
/// in px between reference and predicted feature points.
#include <Eigen/Dense>

namespace vsgrasp::learning {

/// reference_px, predicted_px: 2N values (x_0, y_0, x_1, y_1, …), px. Returns e in px.
/// Throws std::invalid_argument when the sizes differ, are odd, or are 0.
double image_error_px(const Eigen::Ref<const Eigen::VectorXd>& reference_px,
                      const Eigen::Ref<const Eigen::VectorXd>& predicted_px);

}  // namespace vsgrasp::learning
