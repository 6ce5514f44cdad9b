// none: the clean image, so that a mix can leave some images untouched.
#include "kernels.hpp"

namespace mapsim::degradations {

void none(Image<Rgb8>&, const Image<float>&, double, std::mt19937_64&) {}

}  // namespace mapsim::degradations
