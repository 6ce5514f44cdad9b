#pragma once
// When2com and its relatives (paper section 3): a key/query generator on every agent's observation, the
// general attention m_ij = k_j . (W_g q_i) / sqrt(K) (the paper; the released code: k_j . (W_g q_i + b),
// unscaled), a row softmax, then soft, activated or argmax selection. The decoder reads
// [f_i ; sum_j kept_ij f_j] (the paper), or the sum alone (the released code's When2com).
#include "mapsim/benchmark/method.hpp"

namespace mapsim::bench {

struct HandshakeVariant {
  bool exclude_self = false;  // Who2com: always links to one other agent, so self is not a candidate
  bool local_only = false;    // w/o H-Com: agent i scores all N slots from its own observation alone
  bool query = true;          // false: every query is ones (the released code's Who2com and AuxAttend)
  Selection inference = Selection::kActivated;
};

class When2com : public Method {
 public:
  When2com(const NetworkOptions& options, HandshakeVariant variant);
  Selection inference_selection() const override { return variant_.inference; }
  bool selects_links() const override { return true; }
  MessageCost message_cost() const override;

 protected:
  Fusion fuse(const torch::Tensor& images, const torch::Tensor& f, const ForwardOptions& options) override;

 private:
  torch::Tensor kept_of(const torch::Tensor& attention, const ForwardOptions& options) const;  // (B, N, N)

  HandshakeVariant variant_;
  KeyQuery key_query_{nullptr};
  // W_g (and the released code's b): Q -> K; or, local only, K -> N slot scores
  torch::nn::Linear match_{nullptr};
};

}  // namespace mapsim::bench
