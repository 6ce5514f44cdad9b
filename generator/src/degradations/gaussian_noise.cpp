// gaussian_noise: the reference's corruption. It adds N(0, 0.8) to the network input, i.e. to
// (BGR - mean) / 255; here the noisy input is mapped back (x * 255 + mean) and stored in 8 bits, so
// values beyond [0, 255] clamp (at sigma 0.8, i.e. 204 levels, about half of a mid-grey image does).
#include "kernels.hpp"

namespace mapsim::degradations {

namespace {
constexpr double kReferenceSigma = 0.8;
// The reference's ImageNet mean, (B, G, R) = (103.939, 116.779, 123.68), in our R, G, B order.
constexpr std::array<double, 3> kMeanRgb = {123.68, 116.779, 103.939};
}  // namespace

void gaussian_noise(Image<Rgb8>& image, const Image<float>&, double severity, std::mt19937_64& rng) {
  const double sigma = kReferenceSigma * severity;
  NormalSource normal(rng);
  // Row-major pixels, channels R, G, B: the order of the draws.
  for (size_t i = 0; i < image.size(); ++i)
    for (int c = 0; c < 3; ++c) {
      uint8_t& v = image.data()[i][c];
      const double normalised = (v - kMeanRgb[c]) / 255.0 + sigma * normal();
      v = to_u8(normalised * 255.0 + kMeanRgb[c]);
    }
}

}  // namespace mapsim::degradations
