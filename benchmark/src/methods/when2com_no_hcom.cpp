// The "w/o H-Com" ablation (paper section 5.4): each agent decides both whether to communicate and with
// whom from its own observation, with no query sent and no match computed by the supporters.
#include "mapsim/benchmark/method.hpp"
#include "when2com.hpp"

namespace mapsim::bench {

// The released code has no such ablation: it is the paper's formula in both variants.
namespace {

std::shared_ptr<Method> make(const NetworkOptions& options) {
  NetworkOptions paper = options;
  paper.variant = Variant::kPaper;
  return std::make_shared<When2com>(
      paper, HandshakeVariant{.exclude_self = false, .local_only = true, .inference = Selection::kActivated});
}

}  // namespace

MethodInfo when2com_no_hcom_method() {
  return {.name = "when2com_no_hcom",
          .label = "When2com w/o H-Com",
          .summary = "When2com with keys and queries from the own observation only",
          .make = make};
}

}  // namespace mapsim::bench
