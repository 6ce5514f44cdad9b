#pragma once
// Colour helpers shared by the backends (private to renderer/).
#include <algorithm>
#include <array>
#include <cmath>

#include "mapsim/common/image.hpp"
#include "mapsim/renderer/scene.hpp"

namespace mapsim::shading {

inline float linear_to_srgb(float c) {
  c = std::clamp(c, 0.0f, 1.0f);
  return c <= 0.0031308f ? 12.92f * c : 1.055f * std::pow(c, 1.0f / 2.4f) - 0.055f;
}

// 8-bit sRGB to linear, by table (it runs per texel fetch).
inline float srgb_to_linear(uint8_t c8) {
  static const std::array<float, 256> table = [] {
    std::array<float, 256> t{};
    for (int i = 0; i < 256; ++i) {
      const float c = float(i) / 255.0f;
      t[i] = c <= 0.04045f ? c / 12.92f : std::pow((c + 0.055f) / 1.055f, 2.4f);
    }
    return t;
  }();
  return table[c8];
}

// Buckets of [0, 1) the byte lookup enters by: c * kSrgb8Buckets is exact (a power of two), and the
// steps lie more than 1 / kSrgb8Buckets apart (tested), so a bucket holds at most one of them.
inline constexpr int kSrgb8Buckets = 8192;

struct Srgb8Table {
  // The linear values where the 8-bit sRGB byte steps up: steps[k] is the smallest that rounds to k + 1
  // (lround(255 * linear_to_srgb(c)) > k), found by bisection on the exact curve.
  std::array<float, 255> steps;
  std::array<uint8_t, kSrgb8Buckets> below;  // below[b]: the steps at or below b / kSrgb8Buckets
};

// One table, so that a pixel's channels pay one initialisation guard, not two each.
inline const Srgb8Table& srgb8_table() {
  static const Srgb8Table table = [] {
    Srgb8Table t{};
    for (int k = 0; k < 255; ++k) {
      float lo = 0.0f, hi = 1.0f;
      for (int it = 0; it < 40; ++it) {
        const float mid = 0.5f * (lo + hi);
        (std::lround(255.0f * linear_to_srgb(mid)) > k ? hi : lo) = mid;
      }
      t.steps[k] = hi;
    }
    for (int b = 0, k = 0; b < kSrgb8Buckets; ++b) {
      while (k < 255 && t.steps[k] <= float(b) / kSrgb8Buckets) ++k;
      t.below[b] = static_cast<uint8_t>(k);
    }
    return t;
  }();
  return table;
}

// Linear to 8-bit sRGB, equal to lround(255 * linear_to_srgb(c)): the number of steps at or below c, read
// from its bucket's count and one comparison (a pow per channel, and then a branchy binary search of
// the steps, were the shading's main cost).
inline uint8_t linear_to_srgb8(float c) {
  if (!(c < 1.0f)) return 255;  // NaN too, as the search gave
  if (!(c > 0.0f)) return 0;
  const Srgb8Table& t = srgb8_table();
  const int k = t.below[static_cast<size_t>(c * kSrgb8Buckets)];
  return static_cast<uint8_t>(k + (k < 255 && t.steps[k] <= c ? 1 : 0));
}

inline Rgb8 to_rgb8(const Vec3f& linear) {
  return {linear_to_srgb8(linear[0]), linear_to_srgb8(linear[1]), linear_to_srgb8(linear[2])};
}

// Radiance of the sky seen along a unit world direction: horizon to zenith over elevation.
inline Vec3f sky_radiance(const Sky& sky, const Vec3f& direction) {
  const float t = std::sqrt(std::clamp(direction.z(), 0.0f, 1.0f));
  return sky.horizon_color * (1.0f - t) + sky.zenith_color * t;
}

// Sky light on a surface with world normal n: zenith colour from above, ground bounce from below.
inline Vec3f sky_irradiance(const Sky& sky, const Vec3f& n) {
  const float up = 0.5f * (1.0f + n.z());
  return sky.intensity * (sky.zenith_color * up + sky.ground_color * (1.0f - up));
}

}  // namespace mapsim::shading
