// `mapsim shapes`: the procedural library written in ModelNet's layout, in parallel, deterministically.
#include <fmt/format.h>

#include <algorithm>
#include <atomic>
#include <exception>
#include <functional>
#include <mutex>
#include <nlohmann/json.hpp>
#include <set>
#include <thread>

#include "mapsim/common/clock.hpp"
#include "mapsim/common/error.hpp"
#include "mapsim/common/io.hpp"
#include "mapsim/scenes/cad_library.hpp"
#include "mapsim/scenes/off_io.hpp"
#include "mapsim/version.hpp"

namespace mapsim {

namespace fs = std::filesystem;

namespace {

// Bumped whenever a generator changes the geometry it makes for a given (class, instance, seed).
constexpr int kCadLibraryVersion = 1;

std::vector<int> selected_classes(const std::vector<std::string>& names) {
  std::vector<int> ids;
  if (names.empty()) {
    for (int id = 0; id < kNumCadClasses; ++id) ids.push_back(id);
    return ids;
  }
  std::set<int> seen;
  for (const std::string& name : names) {
    int id = 0;
    try {
      id = modelnet40_class_id(name);
    } catch (const Error& e) {
      throw_error("--classes: {}", e.what());
    }
    if (!seen.insert(id).second) throw_error("--classes: '{}' is listed twice", name);
    ids.push_back(id);
  }
  // ModelNet40's order, whatever order they were listed in.
  std::sort(ids.begin(), ids.end());
  return ids;
}

// Runs job(0..total-1) on `threads` workers taking indices from a shared counter; the first exception
// stops the others and is rethrown.
void run_jobs(int total, int threads, const std::function<void(int)>& job) {
  std::atomic<int> next{0};
  std::exception_ptr failure;
  std::mutex failure_mutex;
  const auto work = [&] {
    for (int j = next++; j < total; j = next++) {
      try {
        job(j);
      } catch (...) {
        const std::lock_guard lock(failure_mutex);
        if (!failure) failure = std::current_exception();
        next = total;
      }
    }
  };
  std::vector<std::thread> pool;
  for (int t = 1; t < threads; ++t) pool.emplace_back(work);
  work();
  for (auto& t : pool) t.join();
  if (failure) std::rethrow_exception(failure);
}

nlohmann::json cad_meta(const CadDatasetOptions& options, const std::vector<int>& classes, int n_train,
                        int n_test) {
  const auto& names = modelnet40_classes();
  nlohmann::json class_names = nlohmann::json::array(), class_ids = nlohmann::json::array();
  for (int id : classes) {
    class_names.push_back(names[id]);
    class_ids.push_back(id);
  }
  return {
      {"format", "modelnet"},
      {"layout", "<class>/<train|test>/<class>_<nnnn>.off"},
      {"generator", "mapsim shapes"},
      {"version", MAPSIM_VERSION},
      {"cad_library_version", kCadLibraryVersion},
      {"classes", class_names},
      {"modelnet40_ids", class_ids},
      {"per_class", options.per_class},
      {"train_per_class", n_train},
      {"test_per_class", n_test},
      {"test_fraction", options.test_fraction},
      {"seed", options.seed},
      {"normalization", "bounding-box centre at the origin, largest vertex distance 1, +z up"},
  };
}

}  // namespace

CadDatasetSummary write_cad_dataset(const fs::path& out, const CadDatasetOptions& options) {
  if (options.per_class < 1 || options.per_class > 9999)
    throw_error("--per-class: must be in 1..9999 (file names have 4 digits), got {}", options.per_class);
  if (!(options.test_fraction >= 0.0 && options.test_fraction <= 1.0))
    throw_error("--test-fraction: must be in [0, 1], got {}", options.test_fraction);
  if (options.threads < 0) throw_error("--threads: must be >= 0, got {}", options.threads);
  const std::vector<int> classes = selected_classes(options.classes);
  std::error_code ec;
  if (fs::is_directory(out, ec) && !fs::is_empty(out, ec))
    throw_error("{}: folder is not empty (mapsim shapes writes into a new or empty folder)", out.string());
  ensure_writable_dir(out);

  const auto start = Clock::now();
  const int n_test = static_cast<int>(std::lround(options.test_fraction * options.per_class));
  const int n_train = options.per_class - n_test;
  const auto& names = modelnet40_classes();
  for (int id : classes) {
    if (n_train > 0) ensure_writable_dir(out / names[id] / "train");
    if (n_test > 0) ensure_writable_dir(out / names[id] / "test");
  }

  // Each model depends only on its own index.
  const int total = static_cast<int>(classes.size()) * options.per_class;
  std::atomic<size_t> triangles{0};
  const int threads = std::min(
      total, options.threads > 0 ? options.threads : std::max(1, int(std::thread::hardware_concurrency())));
  run_jobs(total, threads, [&](int job) {
    const int id = classes[job / options.per_class], index = job % options.per_class;
    const CadModel model = make_cad_model(id, index, options.seed);
    const std::string name = fmt::format("{}_{:04d}.off", names[id], index + 1);
    write_off(out / names[id] / (index < n_train ? "train" : "test") / name, model.positions,
              model.triangles);
    triangles += model.triangles.size();
  });
  // Written last: a folder with meta.json holds every model it lists.
  write_text_atomic(out / "meta.json", cad_meta(options, classes, n_train, n_test).dump(2) + "\n");
  return {total, triangles.load(), seconds_since(start)};
}

}  // namespace mapsim
