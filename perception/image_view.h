// A non-owning view of an 8-bit RGB image, so perception takes frames from any source (renderer, file,
// camera driver) without depending on its types.
#pragma once

#include <cstdint>
#include <sstream>
#include <stdexcept>

namespace vsgrasp::perception {

/// Pixel (u, v) = column u, row v, top row first; channel c of pixel (u, v) is at
/// data[v · stride_bytes + 3u + c] (R, G, B). stride_bytes = 0 means tightly packed (3 · width).
struct RgbImageView {
  const std::uint8_t* data = nullptr;
  int width = 0;
  int height = 0;
  int stride_bytes = 0;

  int stride() const { return stride_bytes > 0 ? stride_bytes : 3 * width; }
  const std::uint8_t* pixel(int u, int v) const {
    return data + static_cast<std::size_t>(v) * stride() + 3 * u;
  }

  /// Throws std::invalid_argument when data is null, the size is not positive or the stride is too short.
  void check() const {
    std::ostringstream msg;
    if (data == nullptr)
      msg << "RgbImageView: data is null";
    else if (width <= 0 || height <= 0)
      msg << "RgbImageView: expected a positive size, got " << width << "x" << height;
    else if (stride() < 3 * width)
      msg << "RgbImageView: stride_bytes must be at least 3*width = " << 3 * width << ", got "
          << stride_bytes;
    else
      return;
    throw std::invalid_argument(msg.str());
  }
};

}  // namespace vsgrasp::perception
