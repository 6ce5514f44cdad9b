#include "when2com.hpp"

#include <cmath>

#include "mapsim/benchmark/method.hpp"
#include "mapsim/common/error.hpp"

namespace mapsim::bench {

namespace {

bool reference(const NetworkOptions& o) { return o.variant == Variant::kReference; }

// Who2com's fused map never holds the agent's own features, so its decoder always reads them beside it;
// the released code's When2com decodes the fused map alone.
bool reads_own(const NetworkOptions& o, const HandshakeVariant& variant) {
  return !reference(o) || variant.exclude_self;
}

// The released code adds 0.001 I to M before pruning at 0.2, so that a tie goes to the agent itself
// (ptsemseg/models/agent.py, MIMOcom.forward and activated_select).
constexpr double kReferenceDelta = 0.2, kReferenceSelfBias = 0.001;

std::shared_ptr<Method> make(const NetworkOptions& options) {
  return std::make_shared<When2com>(options, HandshakeVariant{});
}

}  // namespace

When2com::When2com(const NetworkOptions& o, HandshakeVariant variant)
    : Method(o, reads_own(o, variant) ? 2 : 1),
      variant_(variant),
      key_query_(
          register_module("key_query", KeyQuery(o.backbone, o.key_query_width, o.key_query_stride,
                                                o.input_height, o.input_width, o.query_size, o.key_size))),
      match_(register_module(
          "match", torch::nn::Linear(torch::nn::LinearOptions(variant.local_only ? o.key_size : o.query_size,
                                                              variant.local_only ? o.agents : o.key_size)
                                         .bias(variant.local_only || reference(o))))) {}

MessageCost When2com::message_cost() const {
  // Without the handshake nothing is exchanged before linking; without a query only the scores return.
  if (variant_.local_only) return {};
  return {.rounds = 1,
          .floats_per_link = 0,
          .query_floats = variant_.query ? options_.query_size : 0,
          .reply_floats = 1};
}

torch::Tensor When2com::kept_of(const torch::Tensor& attention, const ForwardOptions& options) const {
  const int64_t n = attention.size(1);
  switch (options.selection) {
    case Selection::kSoft:
      return attention;
    case Selection::kActivated: {
      const double delta = options_.delta > 0    ? options_.delta
                           : reference(options_) ? kReferenceDelta
                                                 : 1.0 / static_cast<double>(n);
      const torch::Tensor m =
          reference(options_) ? attention + kReferenceSelfBias * self_mask(n, attention.device()) : attention;
      return m * (m > delta);
    }
    case Selection::kArgmax: {
      const torch::Tensor best_other =
          attention.masked_fill(self_mask(n, attention.device()), -1).argmax(2);  // (B, N)
      return torch::one_hot(best_other, n).to(attention.dtype());
    }
    case Selection::kGiven:
      MAPSIM_CHECK(options.given.sizes() == attention.sizes());
      return options.given.to(attention.device(), attention.scalar_type());
  }
  MAPSIM_CHECK(false);
  return {};
}

Method::Fusion When2com::fuse(const torch::Tensor& images, const torch::Tensor& f,
                              const ForwardOptions& options) {
  const int64_t b = f.size(0), n = f.size(1);
  auto [query, key] = key_query_(images.flatten(0, 1));  // (B N, Q), (B N, K)
  query = variant_.query ? query.view({b, n, -1})
                         : torch::ones({b, n, options_.query_size}, f.options());  // (B, N, Q)
  key = key.view({b, n, -1});                                                      // (B, N, K)
  torch::Tensor scores;  // (B, N, N): row i = requester i, column j = supporter j
  if (variant_.local_only) {
    scores = match_(key);
  } else {
    scores = torch::bmm(match_(query), key.transpose(1, 2));
    if (!reference(options_)) scores = scores / std::sqrt(static_cast<double>(options_.key_size));
  }
  if (variant_.exclude_self || !options.self_candidate)
    scores = scores.masked_fill(self_mask(n, f.device()), -1e9);
  const torch::Tensor attention = torch::softmax(scores, 2);  // (B, N, N), rows sum to 1
  const torch::Tensor kept = kept_of(attention, options);     // (B, N, N)
  const torch::Tensor fused = weighted_sum(kept, f);          // (B, N, C, h, w)
  return {reads_own(options_, variant_) ? torch::cat({own_features(f, options), fused}, 2) : fused, attention,
          kept};
}

MethodInfo when2com_method() {
  return {.name = "when2com",
          .label = "When2com",
          .summary = "handshake, general attention, activated pruning",
          .make = make,
          .has_reference = true};
}

}  // namespace mapsim::bench
