// CatAll: every agent's features stacked, the own first, then the others in ring order from it (so
// agent i sees agent i+1 second whatever i is).
#include "mapsim/benchmark/method.hpp"

namespace mapsim::bench {

namespace {

class CatAll : public Method {
 public:
  explicit CatAll(const NetworkOptions& o) : Method(o, o.agents) {}

 protected:
  Fusion fuse(const torch::Tensor&, const torch::Tensor& f, const ForwardOptions& options) override {
    const int64_t n = f.size(1);
    std::vector<torch::Tensor> stacked{own_features(f, options)};
    for (int64_t shift = 1; shift < n; ++shift)
      stacked.push_back(f.roll(-shift, 1));  // slot i holds agent (i + shift) % N
    return {torch::cat(stacked, 2), {}, all_others(f.size(0), n, f.device())};  // (B, N, N C, h, w)
  }
};

}  // namespace

MethodInfo catall_method() {
  return {.name = "catall",
          .label = "CatAll",
          .summary = "concatenates every agent's features (fully connected)",
          .make = construct<CatAll>};
}

}  // namespace mapsim::bench
