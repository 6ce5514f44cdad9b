#pragma once
// `mapsim generate`: renders every frame of every agent along the configured flights and writes the
// dataset of SPEC sections 8 and 12 (docs/dataset-format.md). The work is split in units, one
// (edge, frame) with all its agents, numbered in a fixed global order; a unit's files are written
// atomically and its record file last, so a killed run resumes where it stopped, and the bytes never
// depend on the thread count, the shard count or the MPI rank count.
#include <cstddef>
#include <filesystem>
#include <optional>
#include <string>

#include "mapsim/generator/config.hpp"

namespace mapsim {

// A shard I/K takes the units whose index modulo K is I.
struct Shard {
  int index = 0;
  int count = 1;
};
// Parses "I/K" (0 <= I < K); throws naming --shard otherwise.
Shard parse_shard(const std::string& spec);

struct GenerateOptions {
  std::filesystem::path out;
  int threads = 0;  // render and encode threads per process; 0 = the cores, shared by the ranks of a node
  std::optional<Shard> shard;
  bool quiet = false;  // no progress output
  bool force = false;  // write into a non-empty folder that is not a dataset (its files are left alone)
};

struct GenerateSummary {
  size_t units = 0;           // frames in the dataset (each with all its agents)
  size_t units_rendered = 0;  // by this run, over all ranks
  size_t units_skipped = 0;   // complete before this run, over all ranks
  size_t agent_frames = 0;    // rendered by this run, over all ranks
  int ranks = 1;
  double scene_s = 0;         // building the scene and the renderer (the slowest rank)
  double render_fps = 0;      // agent-frames per second of rendering alone, summed over the ranks
  double end_to_end_fps = 0;  // agent-frames per second with every file written, over all ranks
  bool complete = false;      // every unit is on disk and frames.jsonl is written
  bool reporter = true;       // this process speaks for the run (rank 0 under MPI)
};

// Throws mapsim::Error for a bad config, an output folder that is not writable or holds something other
// than a dataset of this very config, and for I/O failures.
GenerateSummary generate_dataset(GenerateConfig config, const GenerateOptions& options);

}  // namespace mapsim
