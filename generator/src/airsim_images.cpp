#include "mapsim/generator/airsim_images.hpp"

#include <cstring>
#include <opencv2/imgcodecs.hpp>

#include "mapsim/common/io.hpp"

namespace mapsim {

// OpenCV keeps 4-channel images as BGRA: PNG R is the Mat's channel 2.
constexpr int kMatChannelOfByte[4] = {2, 1, 0, 3};

std::vector<uint8_t> encode_depth_rgba_png(const Image<float>& depth) {
  // The float's bytes in memory order (little-endian host: x86-64, aarch64) are R, G, B, A.
  return encode_png(reinterpret_cast<const uint8_t*>(depth.data()), depth.width(), depth.height(),
                    PngFormat::kRgba8);
}

Image<float> read_depth_rgba_png(const std::filesystem::path& path) {
  const cv::Mat bgra = cv::imread(path.string(), cv::IMREAD_UNCHANGED);
  if (bgra.empty() || bgra.type() != CV_8UC4) throw_error("{}: not an 8-bit RGBA PNG", path.string());
  Image<float> depth(bgra.cols, bgra.rows);
  for (int y = 0; y < bgra.rows; ++y) {
    const auto* row = bgra.ptr<uint8_t>(y);
    for (int x = 0; x < bgra.cols; ++x) {
      uint8_t bytes[4];
      for (int b = 0; b < 4; ++b) bytes[b] = row[4 * x + kMatChannelOfByte[b]];
      std::memcpy(&depth(x, y), bytes, 4);
    }
  }
  return depth;
}

std::vector<uint8_t> encode_label_rgb_png(const Image<uint8_t>& labels) {
  Image<Rgb8> rgb(labels.width(), labels.height());
  for (size_t i = 0; i < labels.size(); ++i)
    rgb.data()[i] = {labels.data()[i], labels.data()[i], labels.data()[i]};
  return encode_png(rgb);
}

}  // namespace mapsim
