#include "mapsim/common/io.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>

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
