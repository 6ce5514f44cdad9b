#pragma once
// The benchmark's metrics (SPEC section 10, docs/benchmark.md): confusion-matrix mIoU and accuracy,
// links per agent, MB per frame, and the WhenToCom and grouping accuracies of a selection matrix.
#include <torch/torch.h>

#include <array>
#include <cstdint>
#include <vector>

#include "mapsim/benchmark/method.hpp"

namespace mapsim::bench {

// Counts of (truth, prediction) pairs over a whole split; rows are the truth.
class ConfusionMatrix {
 public:
  explicit ConfusionMatrix(int classes);
  void add(int truth, int predicted, int64_t count = 1);
  void add(const torch::Tensor& truth, const torch::Tensor& predicted);  // int64 tensors of one shape
  // IoU_c = TP / (TP + FP + FN); nan where that denominator is 0 (the class is absent).
  double iou(int c) const;
  double mean_iou() const;  // the nan-mean of iou(c); nan if every class is absent
  int classes() const { return classes_; }
  double accuracy() const;  // trace / total; nan when empty
  int64_t total() const;
  int64_t at(int truth, int predicted) const {
    return counts_[static_cast<size_t>(truth * classes_ + predicted)];
  }

 private:
  int classes_;
  std::vector<int64_t> counts_;
};

// Running sums of the communication metrics over the scored agents of a split.
class SelectionStats {
 public:
  // attention (B, N, N) may be undefined (no learned selection); kept (B, N, N); degraded (B, N);
  // supporters (B, N, N) bool, [b][i][j]: agent j holds a view agent i needs.
  void add(const torch::Tensor& attention, const torch::Tensor& kept, const torch::Tensor& degraded,
           const torch::Tensor& supporters, const std::vector<bool>& scored);
  double links() const;         // off-diagonal nonzero entries of `kept` per agent
  double links_noisy() const;   // the same per degraded agent
  double links_normal() const;  // and per normal agent
  double when2com_acc() const;  // how often "argmax_j M_ij != i" equals "agent i is degraded"; nan without M
  // Among degraded agents that communicate, how often argmax_{j != i} M_ij is an agent holding a view
  // they need (any of their supporters); nan without M or without such agents.
  double grouping_acc() const;
  // grouping_acc of a uniform pick among the N - 1 others over the same agents: the mean of
  // |supporters| / (N - 1), from the data.
  double grouping_chance() const;
  // How much M depends on the requester: the total-variation distance between two scored agents' rows,
  // averaged over every pair and frame (0 = every agent weights every supporter alike, whatever its query;
  // Who2com's masked diagonal alone keeps it above 0); nan without M or with one scored agent.
  double row_spread() const;

 private:
  std::array<int64_t, 2> agents_{}, links_{};  // [0] normal agents, [1] degraded ones
  double spread_sum_ = 0;
  int64_t spread_pairs_ = 0;
  int64_t when_total_ = 0, when_correct_ = 0;
  int64_t group_total_ = 0, group_correct_ = 0;
  double group_chance_sum_ = 0;
};

// (B, N, N) the links the ground truth asks for: a degraded agent weights its supporters alike, every
// other agent (and one without supporters) keeps itself. degraded (B, N) bool, supporters (B, N, N) bool.
torch::Tensor truth_links(const torch::Tensor& degraded, const torch::Tensor& supporters);

// MB (2^20 bytes) per agent per frame: links x rounds x (the feature map + floats_per_link) plus, to and
// from each of the N - 1 others, the query and the reply; float32 throughout (docs/benchmark.md).
double megabytes_per_frame(double links, int64_t feature_floats, const MessageCost& cost, int64_t agents);

}  // namespace mapsim::bench
