#pragma once
// A small city on a regular street grid: ground, roads, sidewalks, buildings, trees, poles, cars,
// buses, trucks and people, every object its own instance. Used as the built-in default scene, for
// renderer tests (a scene with every class and a known size) and for the render benchmark.
#include <cstdint>

#include "mapsim/renderer/scene.hpp"

namespace mapsim {

struct GridCityOptions {
  uint64_t seed = 7;
  int blocks_x = 3;          // blocks along x
  int blocks_y = 3;          // blocks along y
  float block_size = 60.0f;  // metres, side of a block including its sidewalk
  float road_width = 12.0f;  // metres
  int detail = 1;            // tessellation multiplier of round shapes (trees, poles, people)
};

// Appends the city to `scene`; the grid is centred on the world origin, the ground is z = 0.
// Throws mapsim::Error for non-positive sizes or counts.
void add_grid_city(Scene& scene, const GridCityOptions& options);

}  // namespace mapsim
