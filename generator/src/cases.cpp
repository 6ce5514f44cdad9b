#include "mapsim/generator/cases.hpp"

#include <fmt/format.h>
#include <fmt/ranges.h>

#include <algorithm>

#include "mapsim/common/error.hpp"
#include "random.hpp"

namespace mapsim {

namespace {

// Fisher-Yates with the reproducible integers of random.hpp.
void shuffle(std::vector<int>& items, std::mt19937_64& rng) {
  for (size_t i = items.size(); i > 1; --i) std::swap(items[i - 1], items[uniform_below(rng, i)]);
}

// SRMS: the target (agent 0) is degraded with probability `fraction`; then one random normal agent
// holds its clean image instead of its own.
CommunicationPlan plan_single(size_t agents, double fraction, std::mt19937_64& rng) {
  CommunicationPlan plan = CommunicationPlan::clean(agents);
  if (uniform_open01(rng) >= fraction) return plan;
  const int supporter = 1 + static_cast<int>(uniform_below(rng, agents - 1));
  plan.degraded[0] = true;
  plan.link[0] = supporter;
  plan.holds[static_cast<size_t>(supporter)] = 0;
  return plan;
}

// Each agent degraded with probability `fraction`, at most half of the swarm (a random half when more
// are drawn), so that every degraded agent can have a clean agent of its own.
std::vector<int> draw_degraded(CommunicationPlan& plan, double fraction, std::mt19937_64& rng) {
  std::vector<int> degraded;
  for (size_t a = 0; a < plan.degraded.size(); ++a)
    if (uniform_open01(rng) < fraction) degraded.push_back(static_cast<int>(a));
  shuffle(degraded, rng);
  degraded.resize(std::min(degraded.size(), plan.degraded.size() / 2));
  std::sort(degraded.begin(), degraded.end());
  for (int a : degraded) plan.degraded[static_cast<size_t>(a)] = true;
  return degraded;
}

// MRMS: each degraded agent's clean image replaces the image of a distinct random clean agent.
CommunicationPlan plan_multiple(size_t agents, double fraction, std::mt19937_64& rng) {
  CommunicationPlan plan = CommunicationPlan::clean(agents);
  const std::vector<int> degraded = draw_degraded(plan, fraction, rng);
  std::vector<int> clean;
  for (size_t a = 0; a < agents; ++a)
    if (!plan.degraded[a]) clean.push_back(static_cast<int>(a));
  shuffle(clean, rng);
  for (size_t k = 0; k < degraded.size(); ++k) {
    plan.link[static_cast<size_t>(degraded[k])] = clean[k];
    plan.holds[static_cast<size_t>(clean[k])] = degraded[k];
  }
  return plan;
}

// MRMPS: degraded agents and no clean copy anywhere; who should help is geometric.
CommunicationPlan plan_partial(size_t agents, double fraction, std::mt19937_64& rng) {
  CommunicationPlan plan = CommunicationPlan::clean(agents);
  draw_degraded(plan, fraction, rng);
  return plan;
}

// SRMS: "<index> <label> <path>", label -1 = the target holds its own clean image, k = normal{k+1}
// holds it.
int srms_label(const CommunicationPlan& plan) { return plan.degraded[0] ? plan.link[0] - 1 : -1; }

std::string when_to_communicate_line(size_t frame_index, const CommunicationPlan& plan,
                                     const std::vector<int>&, const std::string& path) {
  return fmt::format("{} {} {}", frame_index, srms_label(plan), path);
}

nlohmann::json srms_frame_label(const CommunicationPlan& plan) { return {{"srms_label", srms_label(plan)}}; }
nlohmann::json no_frame_label(const CommunicationPlan&) { return nullptr; }

// MRMS / MRMPS: "(noise flags) (link targets) <path>". MRMS links to the holder of the clean copy;
// MRMPS, which has none, links a degraded agent to its best geometric supporter.
std::string mimo_line(const std::vector<bool>& degraded, const std::vector<int>& link,
                      const std::string& path) {
  std::vector<int> flags(degraded.begin(), degraded.end());
  return fmt::format("({}) ({}) {}", fmt::join(flags, ", "), fmt::join(link, ", "), path);
}
std::string mimo_copy_line(size_t, const CommunicationPlan& plan, const std::vector<int>&,
                           const std::string& path) {
  return mimo_line(plan.degraded, plan.link, path);
}
std::string mimo_geometric_line(size_t, const CommunicationPlan& plan,
                                const std::vector<int>& best_supporters, const std::string& path) {
  std::vector<int> link = plan.link;
  for (size_t a = 0; a < link.size(); ++a)
    if (plan.degraded[a] && best_supporters[a] >= 0) link[a] = best_supporters[a];
  return mimo_line(plan.degraded, link, path);
}

// Yaw rates differ per drone so that the cameras sweep out of step ("async_rotate" in the reference).
// SRMS's target sweeps too: a target fixed along the road made the normal holding its image the one
// camera looking ahead, found from that image alone without any query
// (docs/results/notes/2026-12-18-resnet18-cpu-grids.md).
const std::vector<SwarmCase>& registry() {
  static const std::vector<SwarmCase> cases = {
      {"srms",
       {{0, 0, 0, 36}, {1, 0, 0, 12}, {-1, 0, 0, -12}, {0, 1, 0, 24}, {0, -1, 0, -24}},
       plan_single,
       when_to_communicate_line,
       srms_frame_label},
      {"mrms",
       {{1, -1, 0, 0}, {1, 0, 0, 12}, {1, 1, 0, -12}, {-1, -1, 0, 24}, {-1, 0, 0, -24}, {-1, 1, 0, 36}},
       plan_multiple,
       mimo_copy_line,
       no_frame_label},
      // N/P: the formation offset along, then across, is negative/positive; ZZ is the centre.
      {"mrmps",
       {{-1, -1, 0, 6}, {-1, 1, 0, -6}, {1, -1, 0, 6}, {1, 1, 0, -6}, {0, 0, 0, 0}},
       plan_partial,
       mimo_geometric_line,
       no_frame_label},
  };
  return cases;
}

}  // namespace

CommunicationPlan CommunicationPlan::clean(size_t agents) {
  CommunicationPlan plan;
  plan.degraded.assign(agents, false);
  for (size_t a = 0; a < agents; ++a) plan.link.push_back(static_cast<int>(a));
  plan.holds = plan.link;
  return plan;
}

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
