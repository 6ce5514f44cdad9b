#include "../../common/src/deflate.hpp"

#include <gtest/gtest.h>
#include <zlib.h>

#include <random>
#include <vector>

namespace mapsim {
namespace {

// zlib's inflater is the reference: it checks the stream, its Huffman trees and the Adler-32.
std::vector<uint8_t> inflate_all(const std::vector<uint8_t>& stream, size_t size) {
  std::vector<uint8_t> out(size + 1);
  uLongf out_size = static_cast<uLongf>(out.size());
  EXPECT_EQ(uncompress(out.data(), &out_size, stream.data(), static_cast<uLong>(stream.size())), Z_OK);
  out.resize(out_size);
  return out;
}

void expect_round_trip(const std::vector<uint8_t>& data, size_t distance) {
  const std::vector<uint8_t> stream = zlib_compress_runs(data, distance);
  EXPECT_EQ(inflate_all(stream, data.size()), data) << data.size() << " bytes, distance " << distance;
}

TEST(Deflate, EmptyAndTinyInputs) {
  expect_round_trip({}, 1);
  expect_round_trip({7}, 1);
  expect_round_trip({1, 2, 3}, 3);
  expect_round_trip({0, 0, 0, 0, 0}, 1);
}

// One byte value throughout: every token past the first is a match, and only one literal is used.
TEST(Deflate, OneValueIsRunsOfTheLongestMatch) {
  const std::vector<uint8_t> zeros(1 << 20, 0);
  const std::vector<uint8_t> stream = zlib_compress_runs(zeros, 4);
  EXPECT_LT(stream.size(), zeros.size() / 100);
  EXPECT_EQ(inflate_all(stream, zeros.size()), zeros);
}

// Random bytes: all literals, 256 symbols of about equal weight; a match at the distance is rare.
TEST(Deflate, RandomBytesStayNearTheirSize) {
  std::mt19937 rng(1337);
  std::vector<uint8_t> noise(300000);
  for (uint8_t& b : noise) b = static_cast<uint8_t>(rng());
  const std::vector<uint8_t> stream = zlib_compress_runs(noise, 3);
  EXPECT_LT(stream.size(), noise.size() + noise.size() / 50);
  EXPECT_EQ(inflate_all(stream, noise.size()), noise);
}

// Skewed frequencies (a geometric distribution over all 256 values) make the optimal code deeper than
// deflate's 15 bits, so the length limit must repair it; the blocks span several of kBlockInput.
TEST(Deflate, SkewedBytesNeedTheLengthLimit) {
  std::mt19937 rng(7);
  std::geometric_distribution<int> skew(0.5);
  std::vector<uint8_t> data(400000);
  for (uint8_t& b : data) b = static_cast<uint8_t>(std::min(skew(rng), 255));
  for (const size_t distance : {1, 2, 3, 4, 8, 1000, 32768}) expect_round_trip(data, distance);
}

// Runs of pixels at every length around the match limits (3, 4, 258, 259), at a pixel's distance.
TEST(Deflate, PixelRunsOfEveryLengthAroundTheLimits) {
  std::vector<uint8_t> data;
  std::mt19937 rng(3);
  for (const int run : {1, 2, 3, 4, 5, 85, 86, 87, 258, 259, 260, 517, 1000}) {
    const uint8_t pixel[3] = {static_cast<uint8_t>(rng()), static_cast<uint8_t>(rng()),
                              static_cast<uint8_t>(rng())};
    for (int k = 0; k < run; ++k) data.insert(data.end(), pixel, pixel + 3);
    data.push_back(static_cast<uint8_t>(rng()));
  }
  expect_round_trip(data, 3);
  expect_round_trip(data, 1);
}

// The bytes depend on the input alone: the same input twice, and after another input in between.
TEST(Deflate, SameInputSameBytes) {
  std::vector<uint8_t> a(200000), b(150000, 9);
  std::mt19937 rng(5);
  for (uint8_t& x : a) x = static_cast<uint8_t>(rng() % 7);
  const std::vector<uint8_t> first = zlib_compress_runs(a, 3);
  (void)zlib_compress_runs(b, 3);
  EXPECT_EQ(zlib_compress_runs(a, 3), first);
}

}  // namespace
}  // namespace mapsim
