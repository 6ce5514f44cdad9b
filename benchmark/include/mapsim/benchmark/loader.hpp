#pragma once
// Frames of a DatasetIndex as tensors, resized to the network's input, and a thread that loads the next
// batches while the current one trains.
#include <torch/torch.h>

#include <condition_variable>
#include <cstdint>
#include <deque>
#include <exception>
#include <memory>
#include <mutex>
#include <optional>
#include <shared_mutex>
#include <string>
#include <thread>
#include <unordered_map>
#include <vector>

#include "mapsim/generator/dataset_index.hpp"

namespace mapsim::bench {

struct Batch {
  torch::Tensor images;      // (B, N, 3, H, W) float32, BGR, (value - mean) / 255 (SPEC section 7)
  torch::Tensor labels;      // segmentation (B, N, H, W) int64 class ids; shapes (B, N) int64
  torch::Tensor degraded;    // (B, N) bool: the agent's own view is degraded
  torch::Tensor supporters;  // (B, N, N) bool: [b][i][j] = agent j holds a view agent i needs
  std::vector<size_t> frames;
};

struct LoadOptions {
  int width = 64, height = 64;  // network input, pixels: images are area-averaged, labels nearest
  bool noisy = true;            // the degraded experiment's files, or every agent's own clean view
};

// Images and labels as load_batch reads them (decoded, resized, 8 bits), kept for the next visit: a
// training run reads every frame many times, and decoding took a fifth of its CPU
// (docs/results/notes/2026-12-21-decoded-image-cache.md). Past `max_bytes` files are read each time.
// Safe to share between threads.
class ImageCache {
 public:
  explicit ImageCache(size_t max_bytes = size_t{2} << 30) : max_bytes_(max_bytes) {}
  ImageCache(const ImageCache&) = delete;
  ImageCache& operator=(const ImageCache&) = delete;

  // The 8-bit pixels of `key`, made by `read` on a miss; shared, and never written once made.
  using Pixels = std::vector<uint8_t>;
  template <typename Read>
  std::shared_ptr<const Pixels> get(const std::string& key, Read&& read) {
    {
      std::shared_lock lock(mutex_);
      if (const auto it = entries_.find(key); it != entries_.end()) return it->second;
    }
    auto pixels = std::make_shared<const Pixels>(read());
    std::unique_lock lock(mutex_);
    if (bytes_ + pixels->size() <= max_bytes_ && entries_.emplace(key, pixels).second)
      bytes_ += pixels->size();
    return pixels;
  }
  size_t bytes() const;

 private:
  const size_t max_bytes_;
  mutable std::shared_mutex mutex_;
  std::unordered_map<std::string, std::shared_ptr<const Pixels>> entries_;
  size_t bytes_ = 0;
};

// `cache` (may be null) keeps what is read for the next call.
Batch load_batch(const DatasetIndex& index, const std::vector<size_t>& frames, const LoadOptions& options,
                 ImageCache* cache = nullptr);

// The frames of each training step: epoch e visits `frames` in a permutation seeded by (seed, e); the
// plan depends on nothing else, so a resumed run sees the same batches from its step on.
std::vector<std::vector<size_t>> training_plan(const std::vector<size_t>& frames, int batch,
                                               int64_t first_step, int64_t steps, uint64_t seed);
// Consecutive batches covering `frames` once (the last may be short).
std::vector<std::vector<size_t>> evaluation_plan(const std::vector<size_t>& frames, int batch);

// Loads `plan`'s batches in order on its own thread, at most `depth` ahead of the consumer.
class Prefetcher {
 public:
  Prefetcher(const DatasetIndex& index, std::vector<std::vector<size_t>> plan, LoadOptions options,
             ImageCache* cache = nullptr, size_t depth = 3);
  ~Prefetcher();
  Prefetcher(const Prefetcher&) = delete;
  Prefetcher& operator=(const Prefetcher&) = delete;

  // The next batch, or nothing when the plan is done; rethrows a load error on the consumer's thread.
  std::optional<Batch> next();

 private:
  void run();

  const DatasetIndex& index_;
  std::vector<std::vector<size_t>> plan_;
  LoadOptions options_;
  ImageCache* cache_;
  size_t depth_;
  std::mutex mutex_;
  std::condition_variable changed_;
  std::deque<Batch> ready_;
  size_t consumed_ = 0;
  std::exception_ptr error_;
  bool stop_ = false;
  std::thread thread_;
};

}  // namespace mapsim::bench
