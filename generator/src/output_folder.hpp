#pragma once
// The output folder of `mapsim generate`, shared by every case: refusing a folder that holds something
// else, resuming this very dataset, unit records, atomic writes with the resume tests' fault injection.
#include <Eigen/Core>
#include <cstddef>
#include <functional>
#include <nlohmann/json.hpp>
#include <span>
#include <string>
#include <vector>

#include "mapsim/common/interrupt.hpp"
#include "mapsim/common/io.hpp"
#include "mapsim/generator/dataset.hpp"
#include "progress.hpp"

namespace mapsim {

class Ranks;

inline constexpr const char* kDatasetFormat = "mapsim-dataset";

enum class OutputState { kNew, kResume };

// A new or empty folder is filled; one with this very dataset's meta.json is resumed; anything else is
// refused before a file is touched, except that `force` fills a folder of other files (never one with a
// meta.json of its own, which would be overwritten).
OutputState check_output(const fs::path& out, const std::string& meta_text, bool force);

// Leftovers of killed writers: their process is gone (a live one, even another user's, is left alone).
void remove_stale_temporaries(const fs::path& out);

// write_file_atomic, with fault injection for the resume tests: MAPSIM_TEST_KILL_AT=N makes the process
// SIGKILL itself in the middle of its N-th file write (unit files and records counted from 1), leaving
// half the bytes in the temporary as a kill inside write_file_atomic would.
void write_or_die_for_test(const fs::path& path, std::span<const uint8_t> bytes);

bool all_units_recorded(const fs::path& out, size_t units);

// After the ranks' barrier, when any rank stopped early: throws Interrupted saying what is on disk and
// how to continue.
[[noreturn]] void throw_interrupted(const fs::path& out, size_t units);

// This process's share of a run's units and whether the folder holds this very dataset already; every
// rank has checked the folder (check_output) when it returns, and nothing is written yet. `units` names
// them in the error for a --shard under mpirun.
struct RunStart {
  Shard shard;
  bool resume = false;
};
RunStart start_run(const Ranks& ranks, const GenerateOptions& options, const std::string& meta_text,
                   const char* units);

// Rank 0 writes a new folder's meta.json; every rank waits for it.
void write_meta(const Ranks& ranks, const fs::path& out, const std::string& meta_text, bool resume);

// What this process did in the unit loop, summed and maxed over the ranks into `summary` (whose units,
// complete and scene_s are the caller's).
struct RankWork {
  size_t rendered = 0, skipped = 0;  // units
  size_t agent_frames = 0;           // images rendered
  double render_s = 0, loop_s = 0;   // rendering alone; the whole loop, files written
};
void add_rank_work(GenerateSummary& summary, const Ranks& ranks, const RankWork& work);

// Writes the units of `mine` that have no record yet: `write(u)` renders and writes one, `images`
// agent-frames, and returns its render seconds. Advances `progress` per unit; returns false when `stop`
// asked to stop after one.
bool write_units(const std::vector<size_t>& mine, size_t images, const fs::path& out, const StopRequest& stop,
                 Progress& progress, RankWork& work, const std::function<double(size_t)>& write);

// Threads per process: `requested`, or the cores shared by the ranks of this node.
int worker_threads(int requested, const Ranks& ranks);

inline std::vector<uint8_t> bytes_of(const std::string& text) { return {text.begin(), text.end()}; }

// A matrix (K, a pose, the overlap) as meta.json and frames.jsonl write it: a list of rows.
nlohmann::json rows(const Eigen::MatrixXd& m);

}  // namespace mapsim
