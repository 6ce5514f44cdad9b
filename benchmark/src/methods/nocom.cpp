// NoCom (OccDeg in the paper's tables): one agent alone on the degraded data, the lower reference.
#include "mapsim/benchmark/method.hpp"

namespace mapsim::bench {

namespace {

class NoCom : public Method {
 public:
  explicit NoCom(const NetworkOptions& o) : Method(o, 1) {}

 protected:
  Fusion fuse(const torch::Tensor&, const torch::Tensor& f, const ForwardOptions&) override {
    return {f, {}, no_links(f.size(0), f.size(1), f.device())};
  }
};

}  // namespace

MethodInfo nocom_method() {
  return {.name = "nocom",
          .label = "OccDeg",
          .summary = "single agent on degraded data, no communication (OccDeg, lower reference)",
          .make = construct<NoCom>};
}

}  // namespace mapsim::bench
