// The renderer's private colour helpers (renderer/src/shading.hpp).
#include "../../renderer/src/shading.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstring>

namespace mapsim {
namespace {

TEST(Shading, TabulatedSrgbEncodingEqualsTheExactCurveRounded) {
  for (int i = -100; i <= 110000; ++i) {
    const float c = float(i) / 100000.0f;
    ASSERT_EQ(int(shading::linear_to_srgb8(c)), int(std::lround(255.0f * shading::linear_to_srgb(c)))) << c;
  }
}

// The bucketed lookup equals counting the steps at or below c: near every step, where it could be off by
// one, and on every 4096th float of [0, 1].
TEST(Shading, BucketedSrgbEncodingCountsTheStepsAtOrBelow) {
  const std::array<float, 255>& steps = shading::srgb8_table().steps;
  const auto count = [&](float c) {
    return int(std::upper_bound(steps.begin(), steps.end(), c) - steps.begin());
  };
  for (size_t k = 0; k + 1 < steps.size(); ++k)
    ASSERT_GT(steps[k + 1] - steps[k], 1.0f / shading::kSrgb8Buckets) << "a bucket holds two steps: " << k;
  for (const float step : steps) {
    float c = step;
    for (int i = 0; i < 64; ++i) c = std::nextafter(c, 0.0f);
    for (int i = 0; i < 129; ++i, c = std::nextafter(c, 2.0f))
      ASSERT_EQ(int(shading::linear_to_srgb8(c)), count(c)) << c;
  }
  for (uint32_t bits = 0; bits <= 0x3f800000u; bits += 4096) {
    float c;
    std::memcpy(&c, &bits, sizeof c);
    ASSERT_EQ(int(shading::linear_to_srgb8(c)), count(c)) << c;
  }
  EXPECT_EQ(shading::linear_to_srgb8(-1.0f), 0);
  EXPECT_EQ(shading::linear_to_srgb8(2.0f), 255);
}

TEST(Shading, SrgbDecodingInvertsEncodingOnEveryByte) {
  for (int k = 0; k < 256; ++k)
    EXPECT_EQ(int(shading::linear_to_srgb8(shading::srgb_to_linear(uint8_t(k)))), k);
}

}  // namespace
}  // namespace mapsim
