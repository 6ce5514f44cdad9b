#include "when2com.hpp"

#include <cmath>

#include "methods.hpp"

namespace mapsim::bench {

namespace {
// Who2com's fused map never holds the agent's own features, so its decoder always reads them beside it.
bool reads_own(const NetworkOptions& o, const HandshakeVariant& variant) {
  return o.concat_own || variant.exclude_self;
}
}  // namespace

When2com::When2com(const NetworkOptions& o, HandshakeVariant variant)
    : Method(o, reads_own(o, variant) ? 2 : 1),
      variant_(variant),
      key_query_(register_module("key_query", KeyQuery(o.width, o.key_query_stride, o.input_height, o.input_width,
                                                       o.query_size, o.key_size))),
      match_(register_module("match", torch::nn::Linear(torch::nn::LinearOptions(
                                                            variant.local_only ? o.key_size : o.query_size,
                                                            variant.local_only ? o.agents : o.key_size)
                                                            .bias(variant.local_only || o.match_bias)))) {}

MessageCost When2com::message_cost() const {
  // Without the handshake nothing is exchanged before linking.
  if (variant_.local_only) return {};
  return {.rounds = 1, .floats_per_link = 0, .query_floats = options_.query_size, .reply_floats = 1};
}

Method::Fusion When2com::fuse(const torch::Tensor& images, const torch::Tensor& f, const ForwardOptions& options) {
  const int64_t b = f.size(0), n = f.size(1);
  auto [query, key] = key_query_(images.flatten(0, 1));  // (B N, Q), (B N, K)
  query = query.view({b, n, -1});                        // (B, N, Q)
  key = key.view({b, n, -1});                            // (B, N, K)
  torch::Tensor scores;                                  // (B, N, N): row i = requester i, column j = supporter j
  if (variant_.local_only) {
    scores = match_(key);
  } else {
    scores = torch::bmm(match_(query), key.transpose(1, 2));
    if (options_.scale_by_sqrt_k) scores = scores / std::sqrt(static_cast<double>(options_.key_size));
  }
  if (variant_.exclude_self || !options.self_candidate)
    scores = scores.masked_fill(self_mask(n, f.device()), -1e9);
  const torch::Tensor attention = torch::softmax(scores, 2);  // (B, N, N), rows sum to 1

  torch::Tensor kept;  // (B, N, N)
  switch (options.selection) {
    case Selection::kSoft:
      kept = attention;
      break;
    case Selection::kActivated: {
      const double delta = options_.delta > 0 ? options_.delta : 1.0 / static_cast<double>(n);
      kept = attention * (attention > delta);
      break;
    }
    case Selection::kArgmax: {
      const torch::Tensor best_other = attention.masked_fill(self_mask(n, f.device()), -1).argmax(2);  // (B, N)
      kept = torch::one_hot(best_other, n).to(f.dtype());
      break;
    }
  }
  const torch::Tensor fused = weighted_sum(kept, f);  // (B, N, C, h, w)
  return {reads_own(options_, variant_) ? torch::cat({f, fused}, 2) : fused, attention, kept};
}

std::shared_ptr<Method> make_when2com(const NetworkOptions& options) {
  return std::make_shared<When2com>(options, HandshakeVariant{});
}

}  // namespace mapsim::bench
