#pragma once
// The road graph a city is built around and a swarm flies along (SPEC section 4): directed edges
// between intersections, in world metres (x east, y north), each with a region, a folder name and a
// train/val/test split.
#include <filesystem>
#include <string>
#include <vector>

#include "mapsim/common/math.hpp"

namespace mapsim {

enum class Region { kSkyscraper, kShopping, kSuburban };
const char* region_name(Region region);

struct RoadEdge {
  int index = 0;
  Vec2d from, to;  // metres
  double length_m = 0;
  Region region = Region::kSkyscraper;
  std::string folder;  // "{x0}_{-y0}__{x1}_{-y1}" in the reference dataset
  std::string split;   // "train", "val" or "test"
};

struct RoadGraph {
  std::vector<RoadEdge> edges;

  // The distinct endpoints of the edges, in order of first appearance.
  std::vector<Vec2d> intersections() const;
  // Edges that end at intersection `p` (within 1 cm).
  std::vector<int> edges_at(const Vec2d& p) const;
};

// The reference AirSim-MAP road graph (107 edges), built into the program.
RoadGraph reference_road_graph();

// A regular grid of nx x ny intersections `spacing_m` apart, centred on the origin; one region for all.
RoadGraph grid_road_graph(int nx, int ny, double spacing_m, Region region = Region::kShopping);

// Reads a road graph from JSON: {"edges": [{"from": [x, y], "to": [x, y], ...}]} as the reference file,
// or {"nodes": [[x, y], ...], "edges": [{"from": i, "to": j}]} with node indices. Region, folder and
// split are optional (derived by the reference rules). Throws mapsim::Error naming the file and the
// edge for a dangling node index, a zero-length, non-finite or duplicated edge, or a bad field.
RoadGraph load_road_graph(const std::filesystem::path& path);
RoadGraph parse_road_graph(const std::string& json_text, const std::string& source_name);

}  // namespace mapsim
