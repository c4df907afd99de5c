// The batch figures of the servoing controllers (ibvs, firl) for summary.json: the image errors (eq. 14)
// their episodes report in results.jsonl.
#pragma once

#include <nlohmann/json.hpp>
#include <vector>

namespace vsgrasp::runs {

/// median_final_image_err_px, median_tracking_err_px, tracking_err_px (quartiles), mean_servo_err_px, over
/// the episodes that have them.
void add_servo_summary(const std::vector<nlohmann::ordered_json>& results, nlohmann::ordered_json& summary);

}  // namespace vsgrasp::runs
