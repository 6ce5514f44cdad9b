// CommNet (Sukhbaatar et al. 2016): h_i <- ReLU(H h_i + C mean_{j != i} h_j), two communication steps;
// decoder input [f_i ; h_i]. The released code's (MIMO_All_agents, shuffle_flag 'ComNet', in
// ptsemseg/models/agent.py) has no H or C and one step: [f_i ; mean_{j != i} f_j].
#include "mapsim/benchmark/method.hpp"

namespace mapsim::bench {

namespace {

class CommNet : public Method {
 public:
  explicit CommNet(const NetworkOptions& o) : Method(o, 2), steps_(o.variant == Variant::kPaper ? 2 : 1) {
    if (o.variant != Variant::kPaper) return;
    const int64_t c = feature_channels();
    for (int k = 0; k < steps_; ++k) {
      self_.push_back(
          register_module("self" + std::to_string(k), torch::nn::Conv2d(torch::nn::Conv2dOptions(c, c, 1))));
      comm_.push_back(
          register_module("comm" + std::to_string(k), torch::nn::Conv2d(torch::nn::Conv2dOptions(c, c, 1))));
    }
  }
  MessageCost message_cost() const override { return {.rounds = steps_}; }

 protected:
  Fusion fuse(const torch::Tensor&, const torch::Tensor& f, const ForwardOptions& options) override {
    const int64_t b = f.size(0), n = f.size(1);
    const torch::Tensor mean_others = all_others(b, n, f.device()) / static_cast<double>(n - 1);  // (B, N, N)
    torch::Tensor h = f;
    for (int k = 0; k < steps_; ++k) {
      const torch::Tensor c = weighted_sum(mean_others, h);  // (B, N, C, h, w)
      h = self_.empty() ? c
                        : torch::relu(self_[static_cast<size_t>(k)](h.flatten(0, 1)) +
                                      comm_[static_cast<size_t>(k)](c.flatten(0, 1)))
                              .view(f.sizes());
    }
    return {torch::cat({own_features(f, options), h}, 2), {}, all_others(b, n, f.device())};
  }

 private:
  int steps_;
  std::vector<torch::nn::Conv2d> self_, comm_;  // H and C of each step; none in the released code's
};

}  // namespace

MethodInfo commnet_method() {
  return {.name = "commnet",
          .label = "CommNet",
          .summary = "mean of the others' features, two communication steps",
          .make = construct<CommNet>,
          .has_reference = true};
}

}  // namespace mapsim::bench
