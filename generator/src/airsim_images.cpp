#include "mapsim/generator/airsim_images.hpp"

#include <cstring>

#include "mapsim/common/io.hpp"

namespace mapsim {

std::vector<uint8_t> encode_depth_rgba_png(const Image<float>& depth) {
  // The float's bytes in memory order (little-endian host: x86-64, aarch64) are R, G, B, A.
  return encode_png(reinterpret_cast<const uint8_t*>(depth.data()), depth.width(), depth.height(),
                    PngFormat::kRgba8);
}

Image<float> read_depth_rgba_png(const std::filesystem::path& path) {
  const DecodedPng png = decode_png(read_file(path), path.string());
  if (png.channels != 4 || png.bit_depth != 8) throw_error("{}: not an 8-bit RGBA PNG", path.string());
  Image<float> depth(png.width, png.height);
  std::memcpy(depth.data(), png.pixels.data(), png.pixels.size());  // R, G, B, A are the float's bytes
  return depth;
}

std::vector<uint8_t> encode_label_rgb_png(const Image<uint8_t>& labels) {
  Image<Rgb8> rgb(labels.width(), labels.height());
  for (size_t i = 0; i < labels.size(); ++i)
    rgb.data()[i] = {labels.data()[i], labels.data()[i], labels.data()[i]};
  return encode_png(rgb);
}

}  // namespace mapsim
