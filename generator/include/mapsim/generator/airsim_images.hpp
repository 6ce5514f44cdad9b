#pragma once
// The AirSim-MAP compatible image encodings (SPEC section 8).
#include <cstdint>
#include <filesystem>
#include <vector>

#include "mapsim/common/image.hpp"

namespace mapsim {

// float32 depth in an 8-bit RGBA PNG: the value's 4 little-endian bytes in R, G, B, A (R = lowest).
std::vector<uint8_t> encode_depth_rgba_png(const Image<float>& depth);
Image<float> read_depth_rgba_png(const std::filesystem::path& path);

// The class id in every channel of an 8-bit RGB PNG (segmentation_decoded).
std::vector<uint8_t> encode_label_rgb_png(const Image<uint8_t>& labels);

}  // namespace mapsim
