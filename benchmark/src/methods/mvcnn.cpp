// MVCNN (Su et al. 2015) as the paper runs it: the element-wise max over every agent's view, so agents
// that see different objects pool them together (why it falls below NoCom in the paper's table 3).
#include "mapsim/benchmark/method.hpp"

namespace mapsim::bench {

namespace {

class Mvcnn : public Method {
 public:
  explicit Mvcnn(const NetworkOptions& o) : Method(o, 1) {}

 protected:
  Fusion fuse(const torch::Tensor&, const torch::Tensor& f, const ForwardOptions&) override {
    const torch::Tensor pooled =
        std::get<0>(f.max(1, /*keepdim=*/true)).expand(f.sizes());  // (B, N, C, h, w)
    return {pooled, {}, all_others(f.size(0), f.size(1), f.device())};
  }
};

}  // namespace

MethodInfo mvcnn_method() {
  return {.name = "mvcnn",
          .label = "MVCNN",
          .summary = "element-wise max over every view (3D shapes only)",
          .make = construct<Mvcnn>,
          .shapes_only = true};
}

}  // namespace mapsim::bench
