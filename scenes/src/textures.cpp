#include "textures.hpp"

#include <algorithm>
#include <cmath>

namespace mapsim::textures {

namespace {

uint8_t to_byte(float linear) {
  const float c = std::clamp(linear, 0.0f, 1.0f);
  const float srgb = c <= 0.0031308f ? 12.92f * c : 1.055f * std::pow(c, 1.0f / 2.4f) - 0.055f;
  return static_cast<uint8_t>(std::lround(255.0f * srgb));
}

Rgb8 to_rgb(const Vec3f& linear) { return {to_byte(linear.x()), to_byte(linear.y()), to_byte(linear.z())}; }

float uniform(std::mt19937_64& rng, float lo, float hi) {
  return std::uniform_real_distribution<float>(lo, hi)(rng);
}

}  // namespace

Texture facade(std::mt19937_64& rng, const Vec3f& wall, const Vec3f& glass, int cols, int rows, float fill) {
  constexpr int kCell = 16;
  auto image = std::make_shared<Image<Rgb8>>(cols * kCell, rows * kCell);
  const int margin_x = std::clamp(static_cast<int>(std::lround(kCell * (1.0f - fill) / 2)), 1, kCell / 2 - 1);
  const int margin_top = 3, margin_bottom = 5;
  for (int r = 0; r < rows; ++r)
    for (int c = 0; c < cols; ++c) {
      const float lit = uniform(rng, 0.6f, 1.4f);  // some windows reflect more sky, some are lit
      for (int y = 0; y < kCell; ++y)
        for (int x = 0; x < kCell; ++x) {
          const bool frame =
              x == margin_x - 1 || x == kCell - margin_x || y == margin_top - 1 || y == kCell - margin_bottom;
          const bool window =
              x >= margin_x && x < kCell - margin_x && y >= margin_top && y < kCell - margin_bottom;
          Vec3f colour = window  ? Vec3f(glass * lit * (1.0f - 0.3f * float(y - margin_top) / kCell))
                         : frame ? Vec3f(wall * 0.55f)
                                 : Vec3f(wall * uniform(rng, 0.93f, 1.07f));
          (*image)(c * kCell + x, r * kCell + y) = to_rgb(colour);
        }
    }
  return image;
}

Texture shop_front(std::mt19937_64& rng, const Vec3f& wall, const Vec3f& glass) {
  auto image = std::make_shared<Image<Rgb8>>(64, 32);
  for (int y = 0; y < 32; ++y)
    for (int x = 0; x < 64; ++x) {
      const bool sign = y < 6;
      const bool window = y >= 8 && y < 28 && (x % 32) >= 3 && (x % 32) < 29;
      const Vec3f colour = sign     ? Vec3f(0.7f, 0.15f, 0.1f) * uniform(rng, 0.9f, 1.1f)
                           : window ? Vec3f(glass * (0.8f + 0.4f * float(x % 7) / 7.0f))
                                    : Vec3f(wall * uniform(rng, 0.9f, 1.1f));
      (*image)(x, y) = to_rgb(colour);
    }
  return image;
}

Texture noise(std::mt19937_64& rng, float amplitude, int size) {
  // Two octaves of value noise on a wrapping lattice, so the tile repeats without a seam.
  auto image = std::make_shared<Image<Rgb8>>(size, size);
  constexpr int kLattice = 8;
  float coarse[kLattice][kLattice];
  for (auto& row : coarse)
    for (float& v : row) v = uniform(rng, -1.0f, 1.0f);
  for (int y = 0; y < size; ++y)
    for (int x = 0; x < size; ++x) {
      const float fx = float(x) * kLattice / size, fy = float(y) * kLattice / size;
      const int x0 = int(fx), y0 = int(fy);
      const float ax = fx - x0, ay = fy - y0;
      const auto at = [&](int i, int j) { return coarse[j % kLattice][i % kLattice]; };
      const float smooth = (1 - ay) * ((1 - ax) * at(x0, y0) + ax * at(x0 + 1, y0)) +
                           ay * ((1 - ax) * at(x0, y0 + 1) + ax * at(x0 + 1, y0 + 1));
      const float v = 0.8f + amplitude * (0.6f * smooth + 0.4f * uniform(rng, -1.0f, 1.0f));
      (*image)(x, y) = to_rgb(Vec3f::Constant(v));
    }
  return image;
}

Texture paving(std::mt19937_64& rng) {
  auto image = std::make_shared<Image<Rgb8>>(32, 32);
  for (int y = 0; y < 32; ++y)
    for (int x = 0; x < 32; ++x) {
      const bool joint = x % 16 == 0 || y % 16 == 0;
      (*image)(x, y) = to_rgb(Vec3f::Constant(joint ? 0.45f : uniform(rng, 0.75f, 0.9f)));
    }
  return image;
}

Texture roof_tiles(std::mt19937_64& rng) {
  auto image = std::make_shared<Image<Rgb8>>(32, 32);
  for (int y = 0; y < 32; ++y)
    for (int x = 0; x < 32; ++x) {
      const bool course = y % 8 == 7 || ((x + 8 * ((y / 8) % 2)) % 16 == 0);
      (*image)(x, y) = to_rgb(Vec3f::Constant(course ? 0.5f : uniform(rng, 0.8f, 0.95f)));
    }
  return image;
}

}  // namespace mapsim::textures
