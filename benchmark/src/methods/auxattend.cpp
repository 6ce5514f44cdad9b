// AuxAttend: attention over the other agents from their keys alone (no query), decoder input [aux ; own].
// The paper's: a score from each agent's pooled features. The released code's (MIMOcomWho in
// ptsemseg/models/agent.py, query = ones): Who2com's handshake network with every query ones, the soft
// attention over the others kept at test.
#include "mapsim/benchmark/method.hpp"
#include "when2com.hpp"

namespace mapsim::bench {

namespace {

class AuxAttend : public Method {
 public:
  explicit AuxAttend(const NetworkOptions& o)
      : Method(o, 2), key_(register_module("key", torch::nn::Linear(feature_channels(), 1))) {}

 protected:
  Fusion fuse(const torch::Tensor&, const torch::Tensor& f, const ForwardOptions& options) override {
    const int64_t b = f.size(0), n = f.size(1);
    const torch::Tensor score =
        key_(f.mean({3, 4})).view({b, 1, n}).expand({b, n, n});  // (B, N, N): column j = key of j
    const torch::Tensor attention = torch::softmax(score.masked_fill(self_mask(n, f.device()), -1e9), 2);
    // Every agent sends to every other: no selection, so no WhenToCom or grouping figure.
    return {torch::cat({weighted_sum(attention, f), own_features(f, options)}, 2),
            {},
            all_others(b, n, f.device())};
  }

 private:
  torch::nn::Linear key_{nullptr};
};

std::shared_ptr<Method> make(const NetworkOptions& options) {
  if (options.variant == Variant::kReference)
    return std::make_shared<When2com>(
        options,
        HandshakeVariant{
            .exclude_self = true, .local_only = false, .query = false, .inference = Selection::kSoft});
  return std::make_shared<AuxAttend>(options);
}

}  // namespace

MethodInfo auxattend_method() {
  return {
      .name = "auxattend",
      .label = "AuxAttend",
      .summary = "attention over the others from their keys only, no query",
      .make = make,
      .has_reference = true,
      .trains_as = [](const NetworkOptions& o) { return o.variant == Variant::kReference ? "who2com" : ""; }};
}

}  // namespace mapsim::bench
