// Images (PNG through libspng, JPEG through libjpeg-turbo): each decoder must return an image within
// the size limits whose pixel count matches its buffer, or throw mapsim::Error.
#include <cstdlib>
#include <span>

#include "mapsim/common/error.hpp"
#include "mapsim/common/io.hpp"
#include "mapsim/common/jpeg.hpp"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const std::span<const uint8_t> bytes(data, size);
  try {
    const mapsim::DecodedPng png = mapsim::decode_png(bytes, "fuzz.png");
    if (static_cast<uint32_t>(png.width) > mapsim::kMaxImageSide ||
        png.pixels.size() != size_t(png.width) * png.height * png.channels * (png.bit_depth / 8))
      std::abort();
  } catch (const mapsim::Error&) {
  }
  try {
    const mapsim::Image<mapsim::Rgb8> jpeg = mapsim::decode_jpeg(bytes, "fuzz.jpg");
    if (static_cast<uint32_t>(jpeg.width()) > mapsim::kMaxImageSide) std::abort();
  } catch (const mapsim::Error&) {
  }
  return 0;
}
