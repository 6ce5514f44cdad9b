#pragma once
// Frames of a DatasetIndex as tensors, resized to the network's input, and a thread that loads the next
// batches while the current one trains.
#include <torch/torch.h>

#include <condition_variable>
#include <cstdint>
#include <deque>
#include <exception>
#include <mutex>
#include <optional>
#include <thread>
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

Batch load_batch(const DatasetIndex& index, const std::vector<size_t>& frames, const LoadOptions& options);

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
             size_t depth = 3);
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
