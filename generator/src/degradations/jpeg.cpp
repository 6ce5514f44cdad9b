// jpeg: compression artefacts of a lossy link, by re-encoding (libjpeg-turbo, 4:2:0 chroma) at quality
// 100 - round(95 s) (5 at severity 1) and decoding.
#include "mapsim/common/jpeg.hpp"

#include "kernels.hpp"
#include "mapsim/common/error.hpp"

namespace mapsim::degradations {

void jpeg(Image<Rgb8>& image, const Image<float>&, double severity, std::mt19937_64&) {
  const int quality = 100 - static_cast<int>(std::lround(95 * severity));
  Image<Rgb8> decoded = decode_jpeg(encode_jpeg(image, quality), "jpeg degradation");
  MAPSIM_CHECK(decoded.width() == image.width() && decoded.height() == image.height());
  image = std::move(decoded);
}

}  // namespace mapsim::degradations
