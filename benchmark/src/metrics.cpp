#include "mapsim/benchmark/metrics.hpp"

#include <cmath>
#include <limits>

#include "mapsim/common/error.hpp"

namespace mapsim::bench {

namespace {
constexpr double kNan = std::numeric_limits<double>::quiet_NaN();
double ratio(int64_t a, int64_t b) { return b == 0 ? kNan : static_cast<double>(a) / static_cast<double>(b); }
}  // namespace

ConfusionMatrix::ConfusionMatrix(int classes)
    : classes_(classes), counts_(static_cast<size_t>(classes * classes), 0) {
  MAPSIM_CHECK(classes > 0);
}

void ConfusionMatrix::add(int truth, int predicted, int64_t count) {
  MAPSIM_CHECK(truth >= 0 && truth < classes_ && predicted >= 0 && predicted < classes_);
  counts_[static_cast<size_t>(truth * classes_ + predicted)] += count;
}

void ConfusionMatrix::add(const torch::Tensor& truth, const torch::Tensor& predicted) {
  MAPSIM_CHECK(truth.sizes() == predicted.sizes());
  if (truth.numel() == 0) return;
  const torch::Tensor t = truth.reshape({-1}).to(torch::kCPU, torch::kInt64),
                      p = predicted.reshape({-1}).to(torch::kCPU, torch::kInt64);
  MAPSIM_CHECK(t.min().item<int64_t>() >= 0 && t.max().item<int64_t>() < classes_);
  const torch::Tensor bins = torch::bincount(t * classes_ + p, {}, classes_ * classes_).to(torch::kInt64);
  const int64_t* b = bins.data_ptr<int64_t>();
  for (size_t k = 0; k < counts_.size(); ++k) counts_[k] += b[k];
}

double ConfusionMatrix::iou(int c) const {
  MAPSIM_CHECK(c >= 0 && c < classes_);
  int64_t row = 0, column = 0;
  for (int k = 0; k < classes_; ++k) {
    row += at(c, k);
    column += at(k, c);
  }
  const int64_t union_ = row + column - at(c, c);
  return union_ == 0 ? kNan : static_cast<double>(at(c, c)) / static_cast<double>(union_);
}

double ConfusionMatrix::mean_iou() const {
  double sum = 0;
  int present = 0;
  for (int c = 0; c < classes_; ++c) {
    const double v = iou(c);
    if (std::isnan(v)) continue;
    sum += v;
    ++present;
  }
  return present == 0 ? kNan : sum / present;
}

double ConfusionMatrix::accuracy() const {
  int64_t trace = 0;
  for (int c = 0; c < classes_; ++c) trace += at(c, c);
  return ratio(trace, total());
}

int64_t ConfusionMatrix::total() const {
  int64_t total = 0;
  for (int64_t c : counts_) total += c;
  return total;
}

void SelectionStats::add(const torch::Tensor& attention, const torch::Tensor& kept,
                         const torch::Tensor& degraded, const torch::Tensor& supporters,
                         const std::vector<bool>& scored) {
  const int64_t b = kept.size(0), n = kept.size(1);
  MAPSIM_CHECK_EQ(static_cast<int64_t>(scored.size()), n);
  const torch::Tensor off =
      kept.detach().to(torch::kCPU, torch::kFloat).masked_fill(torch::eye(n, torch::kBool), 0);
  const torch::Tensor link_counts = (off != 0).sum(2).to(torch::kInt64);  // (B, N)
  torch::Tensor communicate, best_other;                                  // (B, N)
  if (attention.defined()) {
    const torch::Tensor m = attention.detach().to(torch::kCPU, torch::kFloat);
    communicate = m.argmax(2) != torch::arange(n).view({1, n});
    best_other = m.masked_fill(torch::eye(n, torch::kBool), -1).argmax(2);
    const torch::Tensor distance = (m.unsqueeze(2) - m.unsqueeze(1)).abs().sum(3) / 2;  // (B, N, N) rows i, k
    for (int64_t r = 0; r < n; ++r)
      for (int64_t s = r + 1; s < n; ++s)
        if (scored[static_cast<size_t>(r)] && scored[static_cast<size_t>(s)]) {
          spread_sum_ += distance.select(1, r).select(1, s).sum().item<double>();
          spread_pairs_ += b;
        }
  }
  const torch::Tensor deg = degraded.to(torch::kCPU), sup = supporters.to(torch::kCPU, torch::kBool);
  MAPSIM_CHECK(sup.sizes() == kept.sizes());
  for (int64_t i = 0; i < b; ++i)
    for (int64_t a = 0; a < n; ++a) {
      if (!scored[static_cast<size_t>(a)]) continue;
      const bool needs = deg[i][a].item<bool>();
      ++agents_[needs];
      links_[needs] += link_counts[i][a].item<int64_t>();
      if (!communicate.defined()) continue;
      const bool talks = communicate[i][a].item<bool>();
      ++when_total_;
      when_correct_ += needs == talks;
      if (needs && talks) {
        ++group_total_;
        group_correct_ += sup[i][a][best_other[i][a].item<int64_t>()].item<bool>();
        group_chance_sum_ += sup[i][a].sum().item<double>() / static_cast<double>(n - 1);
      }
    }
}

double SelectionStats::links() const { return ratio(links_[0] + links_[1], agents_[0] + agents_[1]); }
double SelectionStats::links_noisy() const { return ratio(links_[1], agents_[1]); }
double SelectionStats::links_normal() const { return ratio(links_[0], agents_[0]); }
double SelectionStats::when2com_acc() const { return ratio(when_correct_, when_total_); }
double SelectionStats::grouping_acc() const { return ratio(group_correct_, group_total_); }
double SelectionStats::grouping_chance() const {
  return group_total_ > 0 ? group_chance_sum_ / static_cast<double>(group_total_) : kNan;
}
double SelectionStats::row_spread() const {
  return spread_pairs_ > 0 ? spread_sum_ / static_cast<double>(spread_pairs_) : kNan;
}

torch::Tensor truth_links(const torch::Tensor& degraded, const torch::Tensor& supporters) {
  const int64_t b = supporters.size(0), n = supporters.size(1);
  MAPSIM_CHECK(degraded.sizes() == supporters.sizes().slice(0, 2));
  const torch::Tensor others =
      supporters.to(torch::kFloat).masked_fill(self_mask(n, supporters.device()), 0);  // (B, N, N)
  const torch::Tensor count = others.sum(2, true);                                     // (B, N, 1)
  const torch::Tensor asks = degraded.to(torch::kBool).unsqueeze(2) & (count > 0);     // (B, N, 1)
  return torch::where(asks, others / count.clamp_min(1), no_links(b, n, supporters.device()));
}

double megabytes_per_frame(double links, int64_t feature_floats, const MessageCost& cost, int64_t agents) {
  const double per_link =
      static_cast<double>(cost.rounds) * static_cast<double>(feature_floats + cost.floats_per_link);
  const double handshake =
      static_cast<double>(agents - 1) * static_cast<double>(cost.query_floats + cost.reply_floats);
  return (links * per_link + handshake) * 4.0 / (1024.0 * 1024.0);
}

}  // namespace mapsim::bench
