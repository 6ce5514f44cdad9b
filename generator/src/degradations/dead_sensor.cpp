// dead_sensor: a failed readout band. round(s * H) consecutive rows, at a uniformly drawn position,
// read black; at severity 1 the whole frame is black (a dead camera).
#include "kernels.hpp"

namespace mapsim::degradations {

void dead_sensor(Image<Rgb8>& image, const Image<float>&, double severity, std::mt19937_64& rng) {
  const int rows = static_cast<int>(std::lround(severity * image.height()));
  const int first = static_cast<int>(uniform_below(rng, static_cast<uint64_t>(image.height() - rows) + 1));
  for (int y = first; y < first + rows; ++y)
    for (int x = 0; x < image.width(); ++x) image(x, y) = Rgb8{0, 0, 0};
}

}  // namespace mapsim::degradations
