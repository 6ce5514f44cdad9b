// VAIN (Hoshen 2017): attention over the others with the exponential kernel w_ij ~ exp(-|a_i - a_j|^2)
// of learned attention vectors; decoder input [f_i ; sum_j w_ij f_j].
#include "mapsim/benchmark/method.hpp"

namespace mapsim::bench {

namespace {

constexpr int64_t kAttentionSize = 32;

class Vain : public Method {
 public:
  explicit Vain(const NetworkOptions& o)
      : Method(o, 2),
        embed_(register_module("embed", torch::nn::Linear(feature_channels(), kAttentionSize))) {}
  MessageCost message_cost() const override { return {.rounds = 1, .floats_per_link = kAttentionSize}; }

 protected:
  Fusion fuse(const torch::Tensor&, const torch::Tensor& f, const ForwardOptions& options) override {
    const int64_t b = f.size(0), n = f.size(1);
    const torch::Tensor a = embed_(f.mean({3, 4}));                                   // (B, N, A)
    const torch::Tensor distance2 = (a.unsqueeze(2) - a.unsqueeze(1)).pow(2).sum(3);  // (B, N, N)
    const torch::Tensor attention =
        torch::softmax((-distance2).masked_fill(self_mask(n, f.device()), -1e9), 2);
    // Every agent sends to every other: no selection, so no WhenToCom or grouping figure.
    return {torch::cat({own_features(f, options), weighted_sum(attention, f)}, 2),
            {},
            all_others(b, n, f.device())};
  }

 private:
  torch::nn::Linear embed_{nullptr};
};

}  // namespace

MethodInfo vain_method() {
  return {.name = "vain",
          .label = "VAIN",
          .summary = "exponential-kernel attention over the others",
          .make = construct<Vain>};
}

}  // namespace mapsim::bench
