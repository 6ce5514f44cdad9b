// low_light: an underexposed frame. In linear light the exposure drops by 4 stops at severity 1
// (gain 2^(-4 s)); the sensor then counts photons, 4000 at white at full exposure, with shot noise
// (Poisson, drawn as its Gaussian approximation N(lambda, lambda)); the camera's tone curve then crushes
// the shadows further (sRGB code raised to the power 1 + 0.5 s).
#include "kernels.hpp"

namespace mapsim::degradations {

namespace {
constexpr double kStopsAtSeverity1 = 4.0;
constexpr double kPhotonsAtWhite = 4000.0;
constexpr double kGammaAtSeverity1 = 1.5;
}  // namespace

void low_light(Image<Rgb8>& image, const Image<float>&, double severity, std::mt19937_64& rng) {
  const double gain = std::exp2(-kStopsAtSeverity1 * severity);
  const double gamma = 1.0 + (kGammaAtSeverity1 - 1.0) * severity;
  NormalSource normal(rng);
  for (size_t i = 0; i < image.size(); ++i)
    for (int c = 0; c < 3; ++c) {
      uint8_t& v = image.data()[i][c];
      const double photons = kPhotonsAtWhite * gain * srgb_to_linear(v);
      const double counted = std::max(0.0, photons + std::sqrt(photons) * normal());
      const double code = linear_to_srgb(counted / kPhotonsAtWhite);
      v = to_u8(255.0 * std::pow(code, gamma));
    }
}

}  // namespace mapsim::degradations
