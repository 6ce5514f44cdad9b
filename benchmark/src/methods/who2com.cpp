// Who2com (Liu et al. 2020): When2com's handshake, but every agent always takes exactly one other agent.
// The released code's sends no query (every query is ones: configs/*/mrms_who2com.yml, `query: False`),
// so the supporters' keys alone rank them.
#include "mapsim/benchmark/method.hpp"
#include "when2com.hpp"

namespace mapsim::bench {

namespace {

std::shared_ptr<Method> make(const NetworkOptions& options) {
  return std::make_shared<When2com>(options, HandshakeVariant{.exclude_self = true,
                                                              .local_only = false,
                                                              .query = options.variant == Variant::kPaper,
                                                              .inference = Selection::kArgmax});
}

}  // namespace

MethodInfo who2com_method() {
  return {.name = "who2com",
          .label = "Who2com",
          .summary = "handshake, argmax of exactly one other agent",
          .make = make,
          .has_reference = true};
}

}  // namespace mapsim::bench
