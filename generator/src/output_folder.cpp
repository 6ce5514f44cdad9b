#include "output_folder.hpp"

#include <signal.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <charconv>
#include <cstdlib>
#include <nlohmann/json.hpp>
#include <optional>
#include <thread>

#include "layout.hpp"
#include "ranks.hpp"

namespace mapsim {

namespace {

// The first key path at which two JSON values differ, for the message that refuses a folder.
std::string first_difference(const nlohmann::json& a, const nlohmann::json& b, const std::string& path) {
  if (a.is_object() && b.is_object()) {
    for (const auto& [key, value] : a.items()) {
      const std::string sub = path.empty() ? key : path + "." + key;
      if (!b.contains(key)) return sub;
      if (auto d = first_difference(value, b[key], sub); !d.empty()) return d;
    }
    for (const auto& [key, value] : b.items())
      if (!a.contains(key)) return path.empty() ? key : path + "." + key;
    return "";
  }
  return a == b ? "" : (path.empty() ? "(whole file)" : path);
}

// The temporaries of write_file_atomic: ".<name>.<pid>.tmp".
std::optional<pid_t> temporary_owner(const std::string& name) {
  if (name.size() < 6 || name[0] != '.' || !name.ends_with(".tmp")) return std::nullopt;
  const std::string stem = name.substr(0, name.size() - 4);
  const size_t dot = stem.rfind('.');
  if (dot == std::string::npos || dot == 0) return std::nullopt;
  pid_t pid = 0;
  const auto [end, ec] = std::from_chars(stem.data() + dot + 1, stem.data() + stem.size(), pid);
  if (ec != std::errc() || end != stem.data() + stem.size()) return std::nullopt;
  return pid;
}

}  // namespace

void remove_stale_temporaries(const fs::path& out) {
  std::vector<fs::path> stale;
  for (const auto& entry : fs::recursive_directory_iterator(out)) {
    const auto owner = temporary_owner(entry.path().filename().string());
    if (owner && entry.is_regular_file() && ::kill(*owner, 0) != 0 && errno == ESRCH)
      stale.push_back(entry.path());
  }
  for (const auto& path : stale) fs::remove(path);
}

OutputState check_output(const fs::path& out, const std::string& meta_text, bool force) {
  check_can_create_dir(out);
  if (!fs::exists(out)) return OutputState::kNew;
  bool empty = true;
  for (const auto& entry : fs::directory_iterator(out))
    if (!temporary_owner(entry.path().filename().string())) empty = false;
  if (empty) return OutputState::kNew;
  const fs::path meta_path = out / DatasetLayout::kMeta;
  if (!fs::exists(meta_path)) {
    if (force) return OutputState::kNew;
    throw_error(
        "{}: not empty and not a MAPSim dataset (no {}); give a new or empty folder, or --force to write "
        "the dataset beside what is there",
        out.string(), DatasetLayout::kMeta);
  }
  const std::string existing = read_text(meta_path);
  if (existing == meta_text) return OutputState::kResume;
  nlohmann::json old_meta = nlohmann::json::parse(existing, nullptr, false);
  if (old_meta.is_discarded() || !old_meta.is_object() || old_meta.value("format", "") != kDatasetFormat)
    throw_error(
        "{}: not empty and its {} is not a MAPSim dataset's; give a new or empty folder (--force never "
        "overwrites a file)",
        out.string(), DatasetLayout::kMeta);
  throw_error(
      "{}: holds a MAPSim dataset of another config ({} differs); give a new or empty folder, or the "
      "same config to resume it",
      out.string(), first_difference(old_meta, nlohmann::json::parse(meta_text), ""));
}

void write_or_die_for_test(const fs::path& path, std::span<const uint8_t> bytes) {
  static TestCountdown kill_at("MAPSIM_TEST_KILL_AT");
  if (kill_at.reached()) {
    const auto half = bytes.first(bytes.size() / 2);
    write_file_atomic(path.parent_path() / fmt::format(".{}.{}.tmp", path.filename().string(), ::getpid()),
                      half);
    ::raise(SIGKILL);
  }
  write_file_atomic(path, bytes);
}

bool all_units_recorded(const fs::path& out, size_t units) {
  for (size_t u = 0; u < units; ++u)
    if (!fs::exists(out / DatasetLayout::unit_record(u))) return false;
  return true;
}

RunStart start_run(const Ranks& ranks, const GenerateOptions& options, const std::string& meta_text,
                   const char* units) {
  if (options.shard && ranks.size() > 1)
    throw_error("--shard: not under mpirun, whose ranks already split the {}", units);
  RunStart start;
  start.shard = options.shard.value_or(Shard{ranks.rank(), ranks.size()});
  start.resume = check_output(options.out, meta_text, options.force) == OutputState::kResume;
  ranks.barrier();
  return start;
}

void write_meta(const Ranks& ranks, const fs::path& out, const std::string& meta_text, bool resume) {
  if (ranks.rank() == 0 && !resume) {
    fs::create_directories(out);
    write_text_atomic(out / DatasetLayout::kMeta, meta_text);
  }
  ranks.barrier();
}

void add_rank_work(GenerateSummary& summary, const Ranks& ranks, const RankWork& work) {
  summary.units_rendered = static_cast<size_t>(ranks.sum(static_cast<double>(work.rendered)));
  summary.units_skipped = static_cast<size_t>(ranks.sum(static_cast<double>(work.skipped)));
  summary.agent_frames = static_cast<size_t>(ranks.sum(static_cast<double>(work.agent_frames)));
  summary.ranks = ranks.size();
  summary.render_fps =
      ranks.sum(work.render_s > 0 ? static_cast<double>(work.agent_frames) / work.render_s : 0.0);
  const double wall_s = ranks.max(work.loop_s);
  summary.end_to_end_fps = wall_s > 0 ? static_cast<double>(summary.agent_frames) / wall_s : 0.0;
  summary.reporter = ranks.rank() == 0;
}

bool write_units(const std::vector<size_t>& mine, size_t images, const fs::path& out, const StopRequest& stop,
                 Progress& progress, RankWork& work, const std::function<double(size_t)>& write) {
  for (size_t u : mine) {
    if (fs::exists(out / DatasetLayout::unit_record(u))) {
      ++work.skipped;
    } else {
      work.render_s += write(u);
      ++work.rendered;
      work.agent_frames += images;
    }
    progress.advance();
    if (stop.after_unit()) return false;
  }
  return true;
}

int worker_threads(int requested, const Ranks& ranks) {
  if (requested > 0) return requested;
  const int cores = static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
  return std::max(1, cores / ranks.local_size());
}

void throw_interrupted(const fs::path& out, size_t units) {
  size_t done = 0;
  for (size_t u = 0; u < units; ++u) done += fs::exists(out / DatasetLayout::unit_record(u));
  throw Interrupted(
      fmt::format("interrupted: {} of {} frames are complete in {}; run the same command again to "
                  "continue",
                  done, units, out.string()));
}

nlohmann::json rows(const Eigen::MatrixXd& m) {
  nlohmann::json out = nlohmann::json::array();
  for (int r = 0; r < m.rows(); ++r) {
    nlohmann::json row = nlohmann::json::array();
    for (int col = 0; col < m.cols(); ++col) row.push_back(m(r, col));
    out.push_back(row);
  }
  return out;
}

}  // namespace mapsim
