// occlusion: the reference's corruption, rows H/5 to H blacked out (an obstacle over the lower four
// fifths of the view). At severity s the bottom round(s * (H - H/5)) rows are black, H/5 rounding down
// as the reference's integer slicing does.
#include "kernels.hpp"

namespace mapsim::degradations {

void occlusion(Image<Rgb8>& image, const Image<float>&, double severity, std::mt19937_64&) {
  const int height = image.height();
  const int rows = static_cast<int>(std::lround(severity * (height - height / 5)));
  for (int y = height - rows; y < height; ++y)
    for (int x = 0; x < image.width(); ++x) image(x, y) = Rgb8{0, 0, 0};
}

}  // namespace mapsim::degradations
