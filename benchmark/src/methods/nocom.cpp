// NoCom (OccDeg in the paper's tables): one agent alone on the degraded data, the lower reference.
#include "methods.hpp"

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

std::shared_ptr<Method> make_nocom(const NetworkOptions& options) { return std::make_shared<NoCom>(options); }

}  // namespace mapsim::bench
