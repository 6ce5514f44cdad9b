#pragma once
// Colour helpers shared by the backends (private to renderer/).
#include "mapsim/common/image.hpp"
#include "mapsim/renderer/scene.hpp"

#include <algorithm>
#include <cmath>

namespace mapsim::shading {

inline float linear_to_srgb(float c) {
  c = std::clamp(c, 0.0f, 1.0f);
  return c <= 0.0031308f ? 12.92f * c : 1.055f * std::pow(c, 1.0f / 2.4f) - 0.055f;
}

inline float srgb_to_linear(uint8_t c8) {
  const float c = c8 / 255.0f;
  return c <= 0.04045f ? c / 12.92f : std::pow((c + 0.055f) / 1.055f, 2.4f);
}

inline Rgb8 to_rgb8(const Vec3f& linear) {
  Rgb8 out;
  for (int k = 0; k < 3; ++k) out[k] = static_cast<uint8_t>(std::lround(255.0f * linear_to_srgb(linear[k])));
  return out;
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
