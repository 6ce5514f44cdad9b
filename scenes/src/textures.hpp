#pragma once
// Procedural textures of the city (sRGB, tiled): they give the RGB images real structure to learn from.
#include <memory>
#include <random>

#include "mapsim/common/image.hpp"
#include "mapsim/common/math.hpp"

namespace mapsim::textures {

using Texture = std::shared_ptr<const Image<Rgb8>>;

// A facade of cols x rows windows: wall colour, window colour, frames; window brightness varies.
Texture facade(std::mt19937_64& rng, const Vec3f& wall, const Vec3f& glass, int cols, int rows,
               float window_fill);
// Shop fronts: one row of large windows over a plinth.
Texture shop_front(std::mt19937_64& rng, const Vec3f& wall, const Vec3f& glass);
// Grey value noise around 1 (to multiply an albedo): asphalt, concrete, grass.
Texture noise(std::mt19937_64& rng, float amplitude, int size = 64);
// Square paving slabs with darker joints.
Texture paving(std::mt19937_64& rng);
// Roof tiles: horizontal courses.
Texture roof_tiles(std::mt19937_64& rng);

}  // namespace mapsim::textures
