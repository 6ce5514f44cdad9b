// The renderer's private colour helpers (renderer/src/shading.hpp).
#include "../../renderer/src/shading.hpp"

#include <gtest/gtest.h>

#include <cmath>

namespace mapsim {
namespace {

TEST(Shading, TabulatedSrgbEncodingEqualsTheExactCurveRounded) {
  for (int i = -100; i <= 110000; ++i) {
    const float c = float(i) / 100000.0f;
    ASSERT_EQ(int(shading::linear_to_srgb8(c)), int(std::lround(255.0f * shading::linear_to_srgb(c)))) << c;
  }
}

TEST(Shading, SrgbDecodingInvertsEncodingOnEveryByte) {
  for (int k = 0; k < 256; ++k)
    EXPECT_EQ(int(shading::linear_to_srgb8(shading::srgb_to_linear(uint8_t(k)))), k);
}

}  // namespace
}  // namespace mapsim
