#include "runs/report/png_file.h"

#include <opencv2/imgcodecs.hpp>
#include <stdexcept>
#include <string_view>
#include <vector>

#include "common/atomic_file.h"

namespace vsgrasp::runs {

void write_png_atomically(const std::filesystem::path& path, const cv::Mat& image) {
  std::vector<uchar> png;
  if (!cv::imencode(".png", image, png)) throw std::runtime_error("PNG encoding failed for " + path.string());
  write_file_atomically(path, std::string_view(reinterpret_cast<const char*>(png.data()), png.size()));
}

}  // namespace vsgrasp::runs
