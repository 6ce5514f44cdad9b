// blur: defocus or motion smear, as a Gaussian of standard deviation severity * min(W, H) / 64 pixels
// (4 px at 256 x 256), so that a severity looks the same at every resolution. Separable, kernel
// truncated at 3 sigma and renormalised, edges replicated; computed in 8-bit code values.
#include <vector>

#include "kernels.hpp"

namespace mapsim::degradations {

namespace {
constexpr double kSigmaPerShortSide = 1.0 / 64.0;

// One pass along x (step 1) or y (step W) of `in`, written to `out`.
void convolve(const std::vector<std::array<float, 3>>& in, std::vector<std::array<float, 3>>& out, int width,
              int height, bool along_x, const std::vector<float>& weights) {
  const int radius = static_cast<int>(weights.size()) / 2;
  for (int y = 0; y < height; ++y)
    for (int x = 0; x < width; ++x) {
      std::array<float, 3> sum{};
      for (int k = -radius; k <= radius; ++k) {
        const int sx = along_x ? std::clamp(x + k, 0, width - 1) : x;
        const int sy = along_x ? y : std::clamp(y + k, 0, height - 1);
        const auto& p = in[static_cast<size_t>(sy) * width + sx];
        for (int c = 0; c < 3; ++c) sum[c] += weights[k + radius] * p[c];
      }
      out[static_cast<size_t>(y) * width + x] = sum;
    }
}
}  // namespace

void blur(Image<Rgb8>& image, const Image<float>&, double severity, std::mt19937_64&) {
  const double sigma = severity * kSigmaPerShortSide * std::min(image.width(), image.height());
  const int radius = static_cast<int>(std::ceil(3 * sigma));
  if (radius == 0) return;
  std::vector<float> weights(2 * radius + 1);
  double total = 0;
  for (int k = -radius; k <= radius; ++k) total += std::exp(-0.5 * k * k / (sigma * sigma));
  for (int k = -radius; k <= radius; ++k)
    weights[k + radius] = static_cast<float>(std::exp(-0.5 * k * k / (sigma * sigma)) / total);

  std::vector<std::array<float, 3>> a(image.size()), b(image.size());
  for (size_t i = 0; i < image.size(); ++i)
    for (int c = 0; c < 3; ++c) a[i][c] = image.data()[i][c];
  convolve(a, b, image.width(), image.height(), true, weights);
  convolve(b, a, image.width(), image.height(), false, weights);
  for (size_t i = 0; i < image.size(); ++i)
    for (int c = 0; c < 3; ++c) image.data()[i][c] = to_u8(a[i][c]);
}

}  // namespace mapsim::degradations
