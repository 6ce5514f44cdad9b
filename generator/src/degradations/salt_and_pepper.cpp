// salt_and_pepper: impulse noise. Exactly round(0.2 * s * W * H) distinct pixels, chosen uniformly,
// become white or black with equal odds.
#include <numeric>
#include <vector>

#include "kernels.hpp"

namespace mapsim::degradations {

namespace {
constexpr double kFractionAtSeverity1 = 0.2;
}  // namespace

void salt_and_pepper(Image<Rgb8>& image, const Image<float>&, double severity, std::mt19937_64& rng) {
  const size_t hits = static_cast<size_t>(std::llround(kFractionAtSeverity1 * severity * image.size()));
  // A partial Fisher-Yates shuffle: its first `hits` entries are a uniform sample without repeats.
  std::vector<uint32_t> order(image.size());
  std::iota(order.begin(), order.end(), 0u);
  for (size_t i = 0; i < hits; ++i) {
    std::swap(order[i], order[i + uniform_below(rng, order.size() - i)]);
    const uint8_t level = (rng() >> 63) ? 255 : 0;
    image.data()[order[i]] = Rgb8{level, level, level};
  }
}

}  // namespace mapsim::degradations
