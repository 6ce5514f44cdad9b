#pragma once
// JPEG through libjpeg-turbo's TurboJPEG API: baseline, 4:2:0 chroma, accurate DCT, the bytes OpenCV's
// imencode/imdecode give for the same quality (tests/common/jpeg_test.cpp holds them to it).
#include <span>
#include <string>
#include <vector>

#include "mapsim/common/image.hpp"

namespace mapsim {

std::vector<uint8_t> encode_jpeg(const Image<Rgb8>& image, int quality);
// Throws mapsim::Error naming `what` for bytes that are not a JPEG this reads, or one too large.
Image<Rgb8> decode_jpeg(std::span<const uint8_t> bytes, const std::string& what);

}  // namespace mapsim
