#pragma once
// The segmentation cases of SPEC section 6, by name: how the swarm flies and who holds whose view;
// what the case is (its cameras, its label file) is common/cases.hpp's.
#include <cstdint>
#include <nlohmann/json.hpp>
#include <random>
#include <string>
#include <vector>

#include "mapsim/common/cases.hpp"
#include "mapsim/generator/config.hpp"

namespace mapsim {

// Who is degraded in the noise root and who holds whose clean view (SPEC section 6), per agent.
struct CommunicationPlan {
  std::vector<bool> degraded;  // its own view is degraded
  std::vector<int> link;       // the agent holding its clean view; itself when clean or when no copy exists
  std::vector<int> holds;      // whose view it holds in the noise root; itself unless it is a supporter

  static CommunicationPlan clean(size_t agents);  // nobody degraded: the clean root
};

struct SwarmCase {
  std::string name;                    // "srms", "mrms", "mrmps"
  std::vector<AgentConfig> formation;  // offsets in units of the formation spacing, in camera order
  // Draws the frame's plan: which agents are degraded (`fraction`: see GenerateConfig) and, where the
  // case keeps a clean copy, which agent holds it.
  CommunicationPlan (*plan)(size_t agents, double fraction, std::mt19937_64& rng);
  // The frame's line of `label_file`; `path` is "<prefix>/<edge folder>/<camera>/<frame>" and
  // `best_supporters` the geometric ones (overlap.hpp), which MRMPS names as the link of a degraded agent.
  std::string (*label_line)(size_t frame_index, const CommunicationPlan& plan,
                            const std::vector<int>& best_supporters, const std::string& path);
  // The frame's label in frames.jsonl beside the per-agent fields (srms: "srms_label"), or null.
  nlohmann::json (*frame_label)(const CommunicationPlan& plan);

  const CaseInfo& info() const { return case_info(name); }
};

// Throws mapsim::Error listing the known cases for an unknown name.
const SwarmCase& swarm_case(const std::string& name);
std::vector<std::string> swarm_case_names();

}  // namespace mapsim
