// Who2com (Liu et al. 2020): When2com's handshake, but every agent always takes exactly one other agent.
// The released code's sends no query (every query is ones: configs/*/mrms_who2com.yml, `query: False`),
// so the supporters' keys alone rank them.
#include "methods.hpp"
#include "when2com.hpp"

namespace mapsim::bench {

std::shared_ptr<Method> make_who2com(const NetworkOptions& options) {
  return std::make_shared<When2com>(options, HandshakeVariant{.exclude_self = true,
                                                              .local_only = false,
                                                              .query = options.variant == Variant::kPaper,
                                                              .inference = Selection::kArgmax});
}

}  // namespace mapsim::bench
