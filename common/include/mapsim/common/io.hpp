#pragma once
// File I/O with the guarantee that a file appears complete under its final name or not at all.
#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "mapsim/common/image.hpp"

namespace mapsim {

namespace fs = std::filesystem;

// Writes bytes to `path.tmp`, flushes, then renames onto `path`. Throws mapsim::Error naming the path.
void write_file_atomic(const fs::path& path, std::span<const uint8_t> bytes);
void write_text_atomic(const fs::path& path, const std::string& text);
std::vector<uint8_t> read_file(const fs::path& path);
std::string read_text(const fs::path& path);

// The file name's extension in lower case (".YAML" -> ".yaml"): formats are chosen by it, whatever the case.
std::string lower_extension(const fs::path& path);

// Creates `dir` (and parents) and checks that a file can be created in it; throws naming `dir`.
void ensure_writable_dir(const fs::path& dir);
// Checks, without creating anything, that `dir` is a writable folder or could be created as one.
void check_can_create_dir(const fs::path& dir);

// PNG, deterministic bytes. `pixels` rows are tightly packed; 16-bit samples in host (little-endian)
// order.
enum class PngFormat { kGrey8, kGrey16, kRgb8, kRgba8 };
std::vector<uint8_t> encode_png(const uint8_t* pixels, int width, int height, PngFormat format);
std::vector<uint8_t> encode_png(const Image<Rgb8>& image);
std::vector<uint8_t> encode_png(const Image<uint8_t>& image);
std::vector<uint8_t> encode_png(const Image<uint16_t>& image);

// Images MAPSim reads (PNG, JPEG, textures) are refused beyond these, before their pixels are allocated.
inline constexpr uint32_t kMaxImageSide = 1u << 15;
inline constexpr size_t kMaxImageBytes = size_t{1} << 30;

// Throws mapsim::Error naming `what` unless the image is 1 to kMaxImageSide pixels a side; `kind` names
// it in the message ("JPEG", "texture").
void check_image_sides(int64_t width, int64_t height, std::string_view kind, const std::string& what);

// A decoded PNG: rows tightly packed, `channels` samples a pixel (grey, grey+alpha, RGB, RGBA; palettes
// become RGB), 16-bit samples in host order. Throws mapsim::Error naming `what` for a broken file.
struct DecodedPng {
  int width = 0, height = 0, channels = 0, bit_depth = 8;
  std::vector<uint8_t> pixels;
};
DecodedPng decode_png(std::span<const uint8_t> bytes, const std::string& what);
// The PNG at `path`, which must be of the type named.
Image<Rgb8> read_png_rgb(const fs::path& path);
Image<uint8_t> read_png_u8(const fs::path& path);
Image<uint16_t> read_png_u16(const fs::path& path);

// NumPy .npy (format 1.0, little-endian float32), shape (H, W) or (H, W, C).
std::vector<uint8_t> encode_npy(const float* data, std::span<const size_t> shape);
std::vector<uint8_t> encode_npy(const Image<float>& image);
Image<float> read_npy_f32(const fs::path& path);

}  // namespace mapsim
