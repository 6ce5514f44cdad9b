#pragma once
// Looking at a generated dataset through its files only (meta.json, frames.jsonl and what they name).
#include <array>
#include <cstdint>
#include <filesystem>
#include <map>
#include <string>

#include "mapsim/common/labels.hpp"

namespace mapsim {

// A contact sheet of frame `frame` (0-based line of frames.jsonl) as an RGB PNG: one row per agent, its
// RGB, the image it holds in the noise root (where the dataset has one), its depth in colour (near = warm,
// inverse depth, sky black) and its labels in the palette of SPEC section 3 (where it has a label image: the
// shapes case has none). Throws naming the dataset or the frame.
void write_preview(const std::filesystem::path& dataset, size_t frame, const std::filesystem::path& out_png);

struct DatasetStats {
  std::string case_name;
  size_t frames = 0;  // lines of frames.jsonl
  size_t agents = 0;
  size_t edges = 0;
  std::map<std::string, size_t> frames_per_split;
  size_t degraded = 0;                         // agent-frames whose own view is degraded in the noise root
  size_t copies = 0;                           // agent-frames holding another agent's clean view there
  std::map<std::string, size_t> degradations;  // degraded agent-frames by degradation name
  std::array<uint64_t, kNumClasses> class_pixels{};  // over every agent's labels
  std::map<std::string, size_t> agents_per_class;    // the shapes case: agent-frames by model class
};

DatasetStats dataset_stats(const std::filesystem::path& dataset);
// The figures as the `mapsim stats` table: counts, then each class's share of the pixels.
std::string format_stats(const DatasetStats& stats);

}  // namespace mapsim
