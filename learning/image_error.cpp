#include "learning/image_error.h"

#include <stdexcept>
#include <string>

namespace vsgrasp::learning {

double image_error_px(const Eigen::Ref<const Eigen::VectorXd>& reference_px,
                      const Eigen::Ref<const Eigen::VectorXd>& predicted_px) {
  if (reference_px.size() != predicted_px.size() || reference_px.size() == 0 ||
      reference_px.size() % 2 != 0) {
    throw std::invalid_argument("image_error_px: expected two vectors of the same even, non-zero size, got " +
                                std::to_string(reference_px.size()) + " and " +
                                std::to_string(predicted_px.size()));
  }
  const Eigen::Index n = reference_px.size() / 2;
  double sum = 0.0;
  for (Eigen::Index i = 0; i < n; ++i)
    sum += (reference_px.segment<2>(2 * i) - predicted_px.segment<2>(2 * i)).norm();
  return sum / static_cast<double>(n);  // eq. (14)
}

}  // namespace vsgrasp::learning
