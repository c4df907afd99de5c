#include "runs/controllers/servo_summary.h"

#include "runs/report/summary_statistics.h"

namespace vsgrasp::runs {

void add_servo_summary(const std::vector<nlohmann::ordered_json>& results, nlohmann::ordered_json& j) {
  // over the episodes that reached the descent / tracked
  const auto tracking = numbers_of(results, "median_tracking_err_px");
  j["median_final_image_err_px"] = median_json(numbers_of(results, "final_image_err_px"));
  j["median_tracking_err_px"] = median_json(tracking);
  j["tracking_err_px"] = spread_json(tracking);
  const auto servo_err = numbers_of(results, "mean_servo_err_px");
  double sum = 0;
  for (const double e : servo_err) sum += e;
  j["mean_servo_err_px"] =
      servo_err.empty() ? nlohmann::ordered_json() : nlohmann::ordered_json(sum / servo_err.size());
}

}  // namespace vsgrasp::runs
