// The "w/o H-Com" ablation (paper section 5.4): each agent decides both whether to communicate and with
// whom from its own observation, with no query sent and no match computed by the supporters.
#include "methods.hpp"
#include "when2com.hpp"

namespace mapsim::bench {

// The released code has no such ablation: it is the paper's formula in both variants.
std::shared_ptr<Method> make_when2com_no_hcom(const NetworkOptions& options) {
  NetworkOptions paper = options;
  paper.variant = Variant::kPaper;
  return std::make_shared<When2com>(
      paper, HandshakeVariant{.exclude_self = false, .local_only = true, .inference = Selection::kActivated});
}

}  // namespace mapsim::bench
