#include "mapsim/common/io.hpp"

#include <gtest/gtest.h>
#include <zlib.h>

#include <cmath>
#include <limits>
#include <opencv2/imgcodecs.hpp>
#include <random>

#include "test_support.hpp"

namespace mapsim {
namespace {

using test::TempDir;

TEST(Io, NpyRoundTripKeepsValuesIncludingInfinity) {
  TempDir dir;
  Image<float> image(3, 2);
  for (int y = 0; y < 2; ++y)
    for (int x = 0; x < 3; ++x) image(x, y) = 0.25f * float(x) + 10.0f * float(y);
  image(2, 1) = std::numeric_limits<float>::infinity();
  write_file_atomic(dir / "d.npy", encode_npy(image));
  EXPECT_EQ(read_npy_f32(dir / "d.npy"), image);
}

TEST(Io, NpyHeaderIsPaddedToSixtyFourBytes) {
  const auto bytes = encode_npy(Image<float>(5, 7));
  const size_t header = bytes[8] | (size_t(bytes[9]) << 8);
  EXPECT_EQ((10 + header) % 64, 0u);
  EXPECT_EQ(bytes.size(), 10 + header + 5 * 7 * sizeof(float));
}

// A header that disagrees with the file's bytes is refused before anything is read past them, with a
// message naming the file and the fault.
TEST(Io, NpyWhoseHeaderDisagreesWithItsBytesNamesTheFault) {
  TempDir dir;
  const std::vector<uint8_t> good = encode_npy(Image<float>(5, 7));
  const auto replaced = [&](const std::string& from, const std::string& to) {  // same length
    std::string bytes(good.begin(), good.end());
    const size_t at = bytes.find(from);
    EXPECT_NE(at, std::string::npos) << from;
    bytes.replace(at, from.size(), to);
    return std::vector<uint8_t>(bytes.begin(), bytes.end());
  };
  std::vector<uint8_t> cut_payload = good, cut_header = good;
  cut_payload.resize(good.size() - 4);
  cut_header.resize(20);
  const std::vector<std::pair<std::vector<uint8_t>, std::string>> cases = {
      {replaced("(7, 5)", "(9, 5)"), "payload size does not match the shape"},
      {cut_payload, "payload size does not match the shape"},
      {cut_header, "truncated header"},
      {replaced("(7, 5)", "(7,  )"), "shape is not (H, W)"},
      {replaced("(7, 5)", "(-7, 5"), "shape is not (H, W)"},
      {replaced("<f4", "<f8"), "dtype is not '<f4'"},
      {replaced("NUMPY", "NUMPX"), "bad magic"}};
  for (const auto& [bytes, fault] : cases) {
    write_file_atomic(dir / "d.npy", bytes);
    try {
      read_npy_f32(dir / "d.npy");
      ADD_FAILURE() << "expected an error: " << fault;
    } catch (const Error& e) {
      EXPECT_NE(std::string(e.what()).find((dir / "d.npy").string() + ": not a float32 .npy image: " + fault),
                std::string::npos)
          << e.what();
    }
  }
}

TEST(Io, PngRoundTripsEachPixelType) {
  TempDir dir;
  Image<Rgb8> rgb(4, 3);
  Image<uint8_t> grey(4, 3);
  Image<uint16_t> wide(4, 3);
  for (int i = 0; i < 12; ++i) {
    rgb.data()[i] = {uint8_t(i), uint8_t(20 * i), uint8_t(255 - i)};
    grey.data()[i] = uint8_t(7 * i);
    wide.data()[i] = uint16_t(5000 * i + 3);
  }
  write_file_atomic(dir / "rgb.png", encode_png(rgb));
  write_file_atomic(dir / "grey.png", encode_png(grey));
  write_file_atomic(dir / "wide.png", encode_png(wide));
  EXPECT_EQ(read_png_rgb(dir / "rgb.png"), rgb);
  EXPECT_EQ(read_png_u8(dir / "grey.png"), grey);
  EXPECT_EQ(read_png_u16(dir / "wide.png"), wide);
}

// Noise does not compress: the stream falls back to stored blocks inside the output's bound, and a
// 1x1 image is the smallest stream.
TEST(Io, IncompressibleAndTinyPngsRoundTrip) {
  TempDir dir;
  Image<Rgb8> noise(333, 257);
  std::mt19937 rng(3);
  for (int i = 0; i < noise.width() * noise.height(); ++i)
    noise.data()[i] = {uint8_t(rng()), uint8_t(rng()), uint8_t(rng())};
  write_file_atomic(dir / "noise.png", encode_png(noise));
  EXPECT_EQ(read_png_rgb(dir / "noise.png"), noise);
  Image<uint16_t> one(1, 1);
  one.data()[0] = 65535;
  write_file_atomic(dir / "one.png", encode_png(one));
  EXPECT_EQ(read_png_u16(dir / "one.png"), one);
}

TEST(Io, ReadingThePngOfAnotherTypeNamesTheFile) {
  TempDir dir;
  write_file_atomic(dir / "grey.png", encode_png(Image<uint8_t>(2, 2)));
  try {
    read_png_u16(dir / "grey.png");
    FAIL() << "expected an error";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("grey.png"), std::string::npos) << e.what();
  }
}

// OpenCV (libpng) is the reader users check files with: every sample it reads is the one decode_png gives.
TEST(Io, DecodedPngAgreesWithOpenCvForEveryFormatWritten) {
  Image<Rgb8> rgb(5, 3);
  std::vector<uint16_t> wide(15);
  std::vector<uint8_t> rgba(5 * 3 * 4);
  for (int i = 0; i < 15; ++i) {
    rgb.data()[i] = {uint8_t(i), uint8_t(17 * i), uint8_t(250 - i)};
    wide[i] = uint16_t(4099 * i + 1);
  }
  for (size_t i = 0; i < rgba.size(); ++i) rgba[i] = uint8_t(31 * i);
  const std::vector<uint8_t> rgb_png = encode_png(rgb);
  const DecodedPng rgb_decoded = decode_png(rgb_png, "rgb");
  cv::Mat bgr = cv::imdecode(rgb_png, cv::IMREAD_UNCHANGED);
  ASSERT_EQ(bgr.type(), CV_8UC3);
  ASSERT_EQ(rgb_decoded.channels, 3);
  for (int i = 0; i < 15; ++i)
    for (int c = 0; c < 3; ++c) EXPECT_EQ(rgb_decoded.pixels[3 * i + c], bgr.data[3 * i + 2 - c]) << i;

  const auto wide_png = encode_png(reinterpret_cast<const uint8_t*>(wide.data()), 5, 3, PngFormat::kGrey16);
  const DecodedPng wide_decoded = decode_png(wide_png, "wide");
  cv::Mat grey16 = cv::imdecode(wide_png, cv::IMREAD_UNCHANGED);
  ASSERT_EQ(grey16.type(), CV_16UC1);
  EXPECT_EQ(wide_decoded.bit_depth, 16);
  EXPECT_EQ(std::memcmp(wide_decoded.pixels.data(), grey16.data, wide.size() * 2), 0);

  const DecodedPng rgba_decoded = decode_png(encode_png(rgba.data(), 5, 3, PngFormat::kRgba8), "rgba");
  EXPECT_EQ(rgba_decoded.channels, 4);
  EXPECT_EQ(rgba_decoded.pixels, rgba);
}

TEST(Io, BrokenPngIsAnErrorNamingTheFile) {
  std::vector<uint8_t> png = encode_png(Image<uint8_t>(8, 8));
  png.resize(png.size() - 20);  // cut inside the image data
  try {
    decode_png(png, "cut.png");
    FAIL() << "expected an error";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("cut.png: not a readable PNG image"), std::string::npos) << e.what();
  }
}

// A header may claim any size: one past the limit is refused before its pixels are allocated.
TEST(Io, PngLargerThanTheLimitIsRefusedFromItsHeader) {
  std::vector<uint8_t> png = encode_png(Image<uint8_t>(1, 1));
  const uint32_t width = kMaxImageSide + 1;  // IHDR's width: bytes 16-19, its CRC at 29-32
  for (int b = 0; b < 4; ++b) png[16 + b] = uint8_t(width >> (24 - 8 * b));
  const uint32_t crc = uint32_t(crc32(0, png.data() + 12, 17));
  for (int b = 0; b < 4; ++b) png[29 + b] = uint8_t(crc >> (24 - 8 * b));
  EXPECT_THROW(decode_png(png, "huge.png"), Error);
}

TEST(Io, AtomicWriteLeavesOnlyTheFinalFile) {
  TempDir dir;
  write_text_atomic(dir / "a.txt", "hello");
  EXPECT_EQ(test::list_files(dir.path()), std::vector<std::string>{"a.txt"});
  EXPECT_EQ(read_text(dir / "a.txt"), "hello");
}

TEST(Io, AtomicWriteIntoAMissingFolderThrowsAndLeavesNothing) {
  TempDir dir;
  EXPECT_THROW(write_text_atomic(dir / "missing" / "a.txt", "x"), Error);
  EXPECT_TRUE(test::list_files(dir.path()).empty());
}

TEST(Io, CheckCanCreateDirRefusesAPathUnderAFile) {
  TempDir dir;
  write_text_atomic(dir / "file", "x");
  EXPECT_THROW(check_can_create_dir(dir / "file" / "out"), Error);
  EXPECT_NO_THROW(check_can_create_dir(dir / "new" / "deeper"));
  EXPECT_FALSE(std::filesystem::exists(dir / "new"));
}

TEST(Io, CheckCanCreateDirRefusesProc) { EXPECT_THROW(check_can_create_dir("/proc/mapsim-out"), Error); }

}  // namespace
}  // namespace mapsim
