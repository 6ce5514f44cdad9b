// fog: Koschmieder's law in linear light, I = I0 * t + A * (1 - t), t = exp(-beta * depth). beta gives a
// meteorological visibility (contrast 2%, 3.912 / beta) of 100 m at severity 1 and grows linearly
// with severity; the fog colour A is a light grey. Planar depth stands in for the distance along the
// ray (they differ by under 10% within 25 degrees of the optical axis). Sky (depth +inf) is all fog.
#include "kernels.hpp"
#include "mapsim/common/error.hpp"

namespace mapsim::degradations {

namespace {
constexpr double kVisibilityAtSeverity1_m = 100.0;
constexpr uint8_t kFogCode = 200;  // sRGB code of the fog colour, the same in R, G and B
}  // namespace

void fog(Image<Rgb8>& image, const Image<float>& depth, double severity, std::mt19937_64&) {
  MAPSIM_CHECK_EQ(depth.width(), image.width());
  MAPSIM_CHECK_EQ(depth.height(), image.height());
  const double beta = severity * 3.912 / kVisibilityAtSeverity1_m;
  const double fog_linear = srgb_to_linear(kFogCode);
  for (size_t i = 0; i < image.size(); ++i) {
    const float d = depth.data()[i];
    const double t = std::isinf(d) ? 0.0 : std::exp(-beta * d);
    for (int c = 0; c < 3; ++c) {
      uint8_t& v = image.data()[i][c];
      v = to_u8(255.0 * linear_to_srgb(srgb_to_linear(v) * t + fog_linear * (1 - t)));
    }
  }
}

}  // namespace mapsim::degradations
