#pragma once
// A dataset as its readers see it (the benchmark, the Python package): every frame's files, its split and
// its communication labels, read from a MAPSim dataset (meta.json + frames.jsonl, docs/dataset-format.md)
// or from AirSim-MAP roots alone (gt_mimo_communicate.txt / gt_when_to_communicate.txt, SPEC section 8).
#include <cstddef>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "mapsim/common/cases.hpp"

namespace mapsim {

namespace fs = std::filesystem;

// One agent's files in one frame; paths are absolute.
struct AgentFiles {
  fs::path clean_rgb, clean_labels;  // its own view; labels hold the class id (empty for shapes)
  fs::path noisy_rgb, noisy_labels;  // what it holds in the degraded experiment
  bool degraded = false;             // its own view is degraded in the noisy experiment
  std::string degradation;           // how (frames.jsonl's degradation.name); empty when not, or unknown
  int link = 0;                      // the agent holding the view it needs (own index when none does)
  // Every agent holding a view it needs (frames.jsonl's `supporters`: both clean mates of a degraded
  // 3D-shape view), else {link} where link is another agent; empty when it needs none.
  std::vector<int> supporters;
  int class_id = -1;  // shapes: the class of the model it sees
};

struct FrameFiles {
  int index = 0;
  std::string split;  // train | val | test
  std::vector<AgentFiles> agents;
};

struct DatasetIndex {
  fs::path root;
  std::string case_name;            // srms | mrms | mrmps | shapes
  Task task = Task::kSegmentation;  // case_info(case_name).task
  int num_classes = 11;
  std::vector<std::string> agent_names;
  int width = 0, height = 0;  // stored image size, pixels
  std::vector<FrameFiles> frames;

  int num_agents() const { return static_cast<int>(agent_names.size()); }
  std::vector<size_t> split_frames(const std::string& split) const;
  // The agents whose predictions are supervised and scored: only the target where the case says so.
  std::vector<bool> scored_agents() const;
  const CaseInfo& info() const { return case_info(case_name); }
};

// Reads `dir`: a MAPSim dataset (meta.json present) or a folder holding `airsim-<case>-data/` and
// `airsim-<case>-noise-data/`. Throws mapsim::Error naming the file at fault.
DatasetIndex read_dataset(const fs::path& dir);

}  // namespace mapsim
