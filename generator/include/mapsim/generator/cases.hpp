#pragma once
// The segmentation cases of SPEC section 6, by name: the swarm's camera names, its default formation
// and the AirSim-MAP communication label file of its roots.
#include "mapsim/generator/config.hpp"

#include <string>
#include <vector>

namespace mapsim {

struct SwarmCase {
  std::string name;                       // "srms", "mrms", "mrmps"
  std::vector<std::string> cameras;       // the reference loader's camera folder names, in agent order
  std::vector<AgentConfig> formation;     // offsets in units of the formation spacing
  std::string label_file;                 // gt_when_to_communicate.txt or gt_mimo_communicate.txt
  // One label line of a frame whose agents all hold their own clean image; `path` is
  // "<prefix>/<edge folder>/<camera>/<frame>".
  std::string (*clean_label_line)(size_t frame_index, size_t agents, const std::string& path);
};

// Throws mapsim::Error listing the known cases for an unknown name.
const SwarmCase& swarm_case(const std::string& name);
std::vector<std::string> swarm_case_names();

}  // namespace mapsim
