// TarMac (Das et al. 2019): each sender attaches a signature k_j, each receiver a query q_i; scaled
// dot-product attention over the others, one round; decoder input [f_i ; sum_j a_ij f_j].
#include <cmath>

#include "mapsim/benchmark/method.hpp"

namespace mapsim::bench {

namespace {

constexpr int64_t kSignatureSize = 32;

class TarMac : public Method {
 public:
  explicit TarMac(const NetworkOptions& o)
      : Method(o, 2),
        signature_(register_module("signature", torch::nn::Linear(feature_channels(), kSignatureSize))),
        query_(register_module("query", torch::nn::Linear(feature_channels(), kSignatureSize))) {}
  MessageCost message_cost() const override { return {.rounds = 1, .floats_per_link = kSignatureSize}; }

 protected:
  Fusion fuse(const torch::Tensor&, const torch::Tensor& f, const ForwardOptions& options) override {
    const int64_t b = f.size(0), n = f.size(1);
    const torch::Tensor pooled = f.mean({3, 4});  // (B, N, C)
    const torch::Tensor scores = torch::bmm(query_(pooled), signature_(pooled).transpose(1, 2)) /
                                 std::sqrt(static_cast<double>(kSignatureSize));  // (B, N, N)
    const torch::Tensor attention = torch::softmax(scores.masked_fill(self_mask(n, f.device()), -1e9), 2);
    // Every agent sends to every other: no selection, so no WhenToCom or grouping figure.
    return {torch::cat({own_features(f, options), weighted_sum(attention, f)}, 2),
            {},
            all_others(b, n, f.device())};
  }

 private:
  torch::nn::Linear signature_{nullptr}, query_{nullptr};
};

}  // namespace

MethodInfo tarmac_method() {
  return {.name = "tarmac",
          .label = "TarMac",
          .summary = "signature/query scaled dot-product attention over the others",
          .make = construct<TarMac>};
}

}  // namespace mapsim::bench
