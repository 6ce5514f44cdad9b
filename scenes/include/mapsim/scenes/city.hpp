#pragma once
// A procedural city around a road graph (SPEC section 4): roads with lane markings, intersections,
// sidewalks, lots filled per region (skyscraper towers with setbacks, shopping blocks with shop fronts,
// suburban houses with pitched roofs and gardens), parks, trees, street lights, traffic-light poles,
// parked and driving cars, buses and trucks, people on the sidewalks, and the ground. Every object has
// its own instance id; facades, roofs, roads and vehicles vary in colour and texture.
#include <cstdint>

#include "mapsim/renderer/scene.hpp"
#include "mapsim/scenes/road_graph.hpp"

namespace mapsim {

struct CityOptions {
  uint64_t seed = 2019;
  double sidewalk_width_m = 4.0;
  double people_per_100m = 5.0;    // per sidewalk side, scaled by region (shopping x2, suburban x0.3)
  double vehicles_per_100m = 6.0;  // per lane, scaled by region
  double park_fraction = 0.08;     // share of skyscraper and shopping lots left as parks
  int detail = 1;                  // tessellation multiplier of round shapes, 1..8
};

// Width of the road (kerb to kerb) in a region, metres.
double road_width_m(Region region);

struct CityStats {
  size_t objects = 0, buildings = 0, vehicles = 0, people = 0, trees = 0, poles = 0;
};

// Appends the city to `scene`; the ground is z = 0. Throws mapsim::Error for options out of range.
CityStats add_city(Scene& scene, const RoadGraph& graph, const CityOptions& options);

}  // namespace mapsim
