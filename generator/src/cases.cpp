#include "mapsim/generator/cases.hpp"

#include "mapsim/common/error.hpp"

#include <fmt/format.h>
#include <fmt/ranges.h>

#include <numeric>

namespace mapsim {

namespace {

// SRMS: "<index> <label> <path>", label -1 = the target holds its own clean image.
std::string when_to_communicate_line(size_t frame_index, size_t, const std::string& path) {
  return fmt::format("{} -1 {}", frame_index, path);
}

// MRMS / MRMPS: "(noise flags) (link targets) <path>"; clean: no noise, every agent links to itself.
std::string mimo_line(size_t, size_t agents, const std::string& path) {
  std::vector<size_t> self(agents);
  std::iota(self.begin(), self.end(), size_t{0});
  return fmt::format("({}) ({}) {}", fmt::join(std::vector<int>(agents, 0), ", "), fmt::join(self, ", "), path);
}

// Yaw rates differ per drone so that the cameras sweep out of step ("async_rotate" in the reference).
const std::vector<SwarmCase>& registry() {
  static const std::vector<SwarmCase> cases = {
      {"srms",
       {"target", "normal1", "normal2", "normal3", "normal4"},
       {{0, 0, 0, 0}, {1, 0, 0, 12}, {-1, 0, 0, -12}, {0, 1, 0, 24}, {0, -1, 0, -24}},
       "gt_when_to_communicate.txt",
       when_to_communicate_line},
      {"mrms",
       {"agent1", "agent2", "agent3", "agent4", "agent5", "agent6"},
       {{1, -1, 0, 0}, {1, 0, 0, 12}, {1, 1, 0, -12}, {-1, -1, 0, 24}, {-1, 0, 0, -24}, {-1, 1, 0, 36}},
       "gt_mimo_communicate.txt",
       mimo_line},
      // N/P: the formation offset along, then across, is negative/positive; ZZ is the centre.
      {"mrmps",
       {"DroneNN_main", "DroneNP_main", "DronePN_main", "DronePP_main", "DroneZZ_main"},
       {{-1, -1, 0, 6}, {-1, 1, 0, -6}, {1, -1, 0, 6}, {1, 1, 0, -6}, {0, 0, 0, 0}},
       "gt_mimo_communicate.txt",
       mimo_line},
  };
  return cases;
}

}  // namespace

std::vector<std::string> swarm_case_names() {
  std::vector<std::string> names;
  for (const auto& c : registry()) names.push_back(c.name);
  return names;
}

const SwarmCase& swarm_case(const std::string& name) {
  for (const auto& c : registry())
    if (c.name == name) return c;
  throw_error("case {}: unknown (known: {})", name, fmt::join(swarm_case_names(), ", "));
}

}  // namespace mapsim
