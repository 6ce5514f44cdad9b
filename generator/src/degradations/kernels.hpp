#pragma once
// What the degradation files share: the kernel signature, reproducible random numbers (see
// degradation.hpp for why not the <random> distributions) and the sRGB transfer curve.
#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <numbers>
#include <random>

#include "../random.hpp"
#include "mapsim/common/image.hpp"

namespace mapsim::degradations {

// Degrades `image` in place. `severity` is in (0, 1]: degrade() returns severity 0 unchanged itself.
using Kernel = void (*)(Image<Rgb8>& image, const Image<float>& depth, double severity, std::mt19937_64& rng);

void none(Image<Rgb8>&, const Image<float>&, double, std::mt19937_64&);
void gaussian_noise(Image<Rgb8>& image, const Image<float>& depth, double severity, std::mt19937_64& rng);
void occlusion(Image<Rgb8>& image, const Image<float>& depth, double severity, std::mt19937_64& rng);
void blur(Image<Rgb8>& image, const Image<float>& depth, double severity, std::mt19937_64& rng);
void fog(Image<Rgb8>& image, const Image<float>& depth, double severity, std::mt19937_64& rng);
void low_light(Image<Rgb8>& image, const Image<float>& depth, double severity, std::mt19937_64& rng);
void salt_and_pepper(Image<Rgb8>& image, const Image<float>& depth, double severity, std::mt19937_64& rng);
void jpeg(Image<Rgb8>& image, const Image<float>& depth, double severity, std::mt19937_64& rng);
void dead_sensor(Image<Rgb8>& image, const Image<float>& depth, double severity, std::mt19937_64& rng);

// Standard normals by Box-Muller, both values of each pair used.
class NormalSource {
 public:
  explicit NormalSource(std::mt19937_64& rng) : rng_(rng) {}
  double operator()() {
    if (has_spare_) {
      has_spare_ = false;
      return spare_;
    }
    const double radius = std::sqrt(-2.0 * std::log(uniform_open01(rng_)));
    const double angle = 2.0 * std::numbers::pi * uniform_open01(rng_);
    spare_ = radius * std::sin(angle);
    has_spare_ = true;
    return radius * std::cos(angle);
  }

 private:
  std::mt19937_64& rng_;
  bool has_spare_ = false;
  double spare_ = 0;
};

// Rounds to the nearest 8-bit level, clamping to [0, 255].
inline uint8_t to_u8(double value) {
  return static_cast<uint8_t>(std::clamp(std::floor(value + 0.5), 0.0, 255.0));
}

// The sRGB curve (IEC 61966-2-1): 8-bit code to linear light in [0, 1] and back.
inline double srgb_to_linear(uint8_t code) {
  static const std::array<double, 256> table = [] {
    std::array<double, 256> t{};
    for (int i = 0; i < 256; ++i) {
      const double c = i / 255.0;
      t[i] = c <= 0.04045 ? c / 12.92 : std::pow((c + 0.055) / 1.055, 2.4);
    }
    return t;
  }();
  return table[code];
}
inline double linear_to_srgb(double linear) {
  const double l = std::clamp(linear, 0.0, 1.0);
  return l <= 0.0031308 ? 12.92 * l : 1.055 * std::pow(l, 1.0 / 2.4) - 0.055;  // in [0, 1]
}

}  // namespace mapsim::degradations
