// Road-graph JSON: parse_road_graph must return a graph or throw mapsim::Error.
#include <string>

#include "mapsim/common/error.hpp"
#include "mapsim/scenes/road_graph.hpp"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  try {
    (void)mapsim::parse_road_graph(std::string(reinterpret_cast<const char*>(data), size), "fuzz.json");
  } catch (const mapsim::Error&) {
  }
  return 0;
}
