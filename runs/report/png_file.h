// PNG files of the reports and exported frames (OpenCV imgcodecs), written so that no half-written
// figure is left under the final name.
#pragma once

#include <filesystem>
#include <opencv2/core.hpp>

namespace vsgrasp::runs {

/// Writes `image` as a PNG through `path`.tmp.png + rename; throws std::runtime_error naming the file.
void write_png_atomically(const std::filesystem::path& path, const cv::Mat& image);

}  // namespace vsgrasp::runs
