// AllNorm: one agent alone on clean data, the upper reference.
#include "mapsim/benchmark/method.hpp"

namespace mapsim::bench {

namespace {

class AllNorm : public Method {
 public:
  explicit AllNorm(const NetworkOptions& o) : Method(o, 1) {}
  bool clean_data() const override { return true; }

 protected:
  Fusion fuse(const torch::Tensor&, const torch::Tensor& f, const ForwardOptions&) override {
    return {f, {}, no_links(f.size(0), f.size(1), f.device())};
  }
};

}  // namespace

MethodInfo allnorm_method() {
  return {.name = "allnorm",
          .label = "AllNorm",
          .summary = "single agent on clean data (upper reference)",
          .make = construct<AllNorm>};
}

}  // namespace mapsim::bench
