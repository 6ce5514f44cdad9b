#include "mapsim/benchmark/loader.hpp"

#include <algorithm>
#include <numeric>
#include <opencv2/core/utility.hpp>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>
#include <random>

#include "mapsim/common/error.hpp"

namespace mapsim::bench {

namespace {

// The reference's per-channel means, BGR order (SPEC section 7).
constexpr float kMeanBgr[3] = {103.939f, 116.779f, 123.68f};

cv::Mat read_image(const fs::path& path, int flags) {
  cv::Mat image = cv::imread(path.string(), flags);
  if (image.empty()) throw_error("{}: not a readable image", path.string());
  return image;
}

ImageCache::Pixels pixels_of(const cv::Mat& image) {
  MAPSIM_CHECK(image.isContinuous() && image.depth() == CV_8U);
  return {image.data, image.data + image.total() * image.elemSize()};
}

// The BGR image at `path`, area-averaged to the input size.
ImageCache::Pixels read_rgb(const fs::path& path, const LoadOptions& o) {
  cv::Mat bgr = read_image(path, cv::IMREAD_COLOR);
  if (bgr.cols != o.width || bgr.rows != o.height)
    cv::resize(bgr, bgr, cv::Size(o.width, o.height), 0, 0, cv::INTER_AREA);
  return pixels_of(bgr);
}

// Class ids from a grey label PNG or an RGB one with the id in every channel, nearest to the input size.
ImageCache::Pixels read_labels(const fs::path& path, const LoadOptions& o) {
  cv::Mat labels = read_image(path, cv::IMREAD_UNCHANGED);
  if (labels.depth() != CV_8U) throw_error("{}: labels must be 8-bit", path.string());
  if (labels.channels() > 1) cv::extractChannel(labels, labels, 0);
  if (labels.cols != o.width || labels.rows != o.height)
    cv::resize(labels, labels, cv::Size(o.width, o.height), 0, 0, cv::INTER_NEAREST);
  return pixels_of(labels);
}

// `read`'s pixels of `path`, through `cache` when there is one.
template <typename Read>
std::shared_ptr<const ImageCache::Pixels> pixels(ImageCache* cache, const char* kind, const fs::path& path,
                                                 const LoadOptions& o, Read read) {
  const auto make = [&] { return read(path, o); };
  if (!cache) return std::make_shared<const ImageCache::Pixels>(make());
  return cache->get(fmt::format("{} {}x{} {}", kind, o.width, o.height, path.string()), make);
}

// Writes the image's (3, H, W) normalised planes at `out`.
void load_rgb(const fs::path& path, const LoadOptions& o, ImageCache* cache, float* out) {
  const auto bgr = pixels(cache, "rgb", path, o, read_rgb);
  const size_t plane = static_cast<size_t>(o.width) * static_cast<size_t>(o.height);
  for (size_t p = 0; p < plane; ++p)
    for (size_t c = 0; c < 3; ++c)
      out[c * plane + p] = (static_cast<float>((*bgr)[3 * p + c]) - kMeanBgr[c]) / 255.0f;
}

void load_labels(const fs::path& path, const LoadOptions& o, ImageCache* cache, int64_t* out) {
  const auto labels = pixels(cache, "labels", path, o, read_labels);
  std::copy(labels->begin(), labels->end(), out);
}

}  // namespace

size_t ImageCache::bytes() const {
  std::shared_lock lock(mutex_);
  return bytes_;
}

Batch load_batch(const DatasetIndex& index, const std::vector<size_t>& frames, const LoadOptions& o,
                 ImageCache* cache) {
  MAPSIM_CHECK(!frames.empty());
  const int64_t b = static_cast<int64_t>(frames.size()), n = index.num_agents();
  const bool segmentation = index.task == Task::kSegmentation;
  Batch batch;
  batch.frames = frames;
  batch.images = torch::empty({b, n, 3, o.height, o.width});                            // (B, N, 3, H, W)
  batch.labels = segmentation ? torch::empty({b, n, o.height, o.width}, torch::kInt64)  // (B, N, H, W)
                              : torch::empty({b, n}, torch::kInt64);                    // (B, N)
  batch.degraded = torch::empty({b, n}, torch::kBool);                                  // (B, N)
  batch.supporters = torch::zeros({b, n, n}, torch::kBool);                             // (B, N, N)
  const int64_t image_floats = 3LL * o.height * o.width,
                label_pixels = static_cast<int64_t>(o.height) * o.width;
  float* images = batch.images.data_ptr<float>();
  int64_t* labels = batch.labels.data_ptr<int64_t>();
  bool* degraded = batch.degraded.data_ptr<bool>();
  bool* supporters = batch.supporters.data_ptr<bool>();
  for (int64_t i = 0; i < b; ++i) {
    const FrameFiles& frame = index.frames.at(frames[static_cast<size_t>(i)]);
    for (int64_t a = 0; a < n; ++a) {
      const AgentFiles& files = frame.agents[static_cast<size_t>(a)];
      const int64_t slot = i * n + a;
      load_rgb(o.noisy ? files.noisy_rgb : files.clean_rgb, o, cache, images + slot * image_floats);
      if (segmentation)
        load_labels(o.noisy ? files.noisy_labels : files.clean_labels, o, cache,
                    labels + slot * label_pixels);
      else
        labels[slot] = files.class_id;
      degraded[slot] = files.degraded;
      for (int j : files.supporters) supporters[slot * n + j] = true;
    }
  }
  return batch;
}

std::vector<std::vector<size_t>> training_plan(const std::vector<size_t>& frames, int batch,
                                               int64_t first_step, int64_t steps, uint64_t seed) {
  MAPSIM_CHECK(!frames.empty() && batch > 0);
  const int64_t per_epoch = std::max<int64_t>(1, static_cast<int64_t>(frames.size()) / batch);
  std::vector<std::vector<size_t>> plan;
  std::vector<size_t> order;
  int64_t epoch = -1;
  for (int64_t step = first_step; step < steps; ++step) {
    if (step / per_epoch != epoch) {
      epoch = step / per_epoch;
      order = frames;
      std::mt19937_64 rng(seed * 1000003ULL + static_cast<uint64_t>(epoch));
      std::shuffle(order.begin(), order.end(), rng);
    }
    const size_t start = static_cast<size_t>((step % per_epoch) * batch);
    std::vector<size_t> frames_of_step;
    for (size_t k = 0; k < static_cast<size_t>(batch); ++k)
      frames_of_step.push_back(order[(start + k) % order.size()]);
    plan.push_back(std::move(frames_of_step));
  }
  return plan;
}

std::vector<std::vector<size_t>> evaluation_plan(const std::vector<size_t>& frames, int batch) {
  std::vector<std::vector<size_t>> plan;
  for (size_t start = 0; start < frames.size(); start += static_cast<size_t>(batch))
    plan.emplace_back(frames.begin() + static_cast<std::ptrdiff_t>(start),
                      frames.begin() + static_cast<std::ptrdiff_t>(
                                           std::min(frames.size(), start + static_cast<size_t>(batch))));
  return plan;
}

Prefetcher::Prefetcher(const DatasetIndex& index, std::vector<std::vector<size_t>> plan, LoadOptions options,
                       ImageCache* cache, size_t depth)
    : index_(index), plan_(std::move(plan)), options_(options), cache_(cache), depth_(depth) {
  // Loading runs beside training on one thread: OpenCV's own worker pool would take LibTorch's cores.
  cv::setNumThreads(1);
  thread_ = std::thread([this] { run(); });
}

Prefetcher::~Prefetcher() {
  {
    std::lock_guard lock(mutex_);
    stop_ = true;
  }
  changed_.notify_all();
  thread_.join();
}

void Prefetcher::run() {
  for (size_t k = 0; k < plan_.size(); ++k) {
    {
      std::unique_lock lock(mutex_);
      changed_.wait(lock, [&] { return stop_ || ready_.size() < depth_; });
      if (stop_) return;
    }
    try {
      Batch batch = load_batch(index_, plan_[k], options_, cache_);
      std::lock_guard lock(mutex_);
      ready_.push_back(std::move(batch));
    } catch (...) {
      std::lock_guard lock(mutex_);
      error_ = std::current_exception();
      changed_.notify_all();
      return;
    }
    changed_.notify_all();
  }
}

std::optional<Batch> Prefetcher::next() {
  std::unique_lock lock(mutex_);
  if (consumed_ == plan_.size()) return std::nullopt;
  changed_.wait(lock, [&] { return !ready_.empty() || error_; });
  if (ready_.empty()) std::rethrow_exception(error_);
  Batch batch = std::move(ready_.front());
  ready_.pop_front();
  ++consumed_;
  changed_.notify_all();
  return batch;
}

}  // namespace mapsim::bench
