#pragma once
// A dense row-major image of pixels of type T; row 0 is the top of the picture.
#include <array>
#include <cstdint>
#include <vector>

#include "mapsim/common/error.hpp"

namespace mapsim {

using Rgb8 = std::array<uint8_t, 3>;

template <typename T>
class Image {
 public:
  Image() = default;
  Image(int width, int height, const T& fill = T{})
      : width_(width), height_(height), pixels_(static_cast<size_t>(width) * height, fill) {
    MAPSIM_CHECK(width >= 0 && height >= 0);
  }

  int width() const { return width_; }
  int height() const { return height_; }
  bool empty() const { return pixels_.empty(); }
  size_t size() const { return pixels_.size(); }

  T& operator()(int x, int y) { return pixels_[index(x, y)]; }
  const T& operator()(int x, int y) const { return pixels_[index(x, y)]; }
  T* data() { return pixels_.data(); }
  const T* data() const { return pixels_.data(); }
  const std::vector<T>& pixels() const { return pixels_; }

  bool operator==(const Image& other) const = default;

 private:
  size_t index(int x, int y) const {
    return static_cast<size_t>(y) * static_cast<size_t>(width_) + static_cast<size_t>(x);
  }
  int width_ = 0;
  int height_ = 0;
  std::vector<T> pixels_;
};

}  // namespace mapsim
