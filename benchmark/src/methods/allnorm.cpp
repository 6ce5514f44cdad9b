// AllNorm: one agent alone on clean data, the upper reference.
#include "methods.hpp"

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

std::shared_ptr<Method> make_allnorm(const NetworkOptions& options) {
  return std::make_shared<AllNorm>(options);
}

}  // namespace mapsim::bench
