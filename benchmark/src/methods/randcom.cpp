// RandCom: the own features with those of one other agent drawn at random, in training and at test.
// The released code's draws among all N agents, the agent itself included (MIMO_All_agents, shuffle_flag
// 'selection', random.randint(0, agent_num - 1), in ptsemseg/models/agent.py).
#include "mapsim/benchmark/method.hpp"

namespace mapsim::bench {

namespace {

class RandCom : public Method {
 public:
  explicit RandCom(const NetworkOptions& o) : Method(o, 2) {}

 protected:
  Fusion fuse(const torch::Tensor&, const torch::Tensor& f, const ForwardOptions& options) override {
    const int64_t b = f.size(0), n = f.size(1);
    // Seeded per call, so a resumed run and an evaluation repeat the same draws.
    torch::Generator generator = at::detail::createCPUGenerator(options.seed);
    const int64_t lowest = options_.variant == Variant::kPaper ? 1 : 0;
    const torch::Tensor offset =
        torch::randint(lowest, n, {b, n}, generator, torch::kInt64);  // (B, N) in lowest..N-1
    const torch::Tensor other = ((torch::arange(n, torch::kInt64).view({1, n}) + offset) % n).to(f.device());
    const torch::Tensor kept = torch::one_hot(other, n).to(f.dtype());  // (B, N, N)
    return {torch::cat({own_features(f, options), weighted_sum(kept, f)}, 2), {}, kept};
  }
};

}  // namespace

MethodInfo randcom_method() {
  return {.name = "randcom",
          .label = "RandCom",
          .summary = "own features with one random other agent's",
          .make = construct<RandCom>,
          .has_reference = true};
}

}  // namespace mapsim::bench
