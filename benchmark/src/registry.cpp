#include <fmt/format.h>

#include "mapsim/benchmark/bench.hpp"
#include "mapsim/common/error.hpp"
#include "methods/methods.hpp"

namespace mapsim::bench {

// The order is the results table's: references first, then fully connected, then the learned groups.
const std::vector<MethodInfo>& method_registry() {
  static const std::vector<MethodInfo> methods = {
      {"allnorm", "single agent on clean data (upper reference)", false, make_allnorm},
      {"nocom", "single agent on degraded data, no communication (OccDeg, lower reference)", false,
       make_nocom},
      {"catall", "concatenates every agent's features (fully connected)", false, make_catall},
      {"auxattend", "attention over the others from their keys only, no query", false, make_auxattend, true},
      {"commnet", "mean of the others' features, two communication steps", false, make_commnet, true},
      {"vain", "exponential-kernel attention over the others", false, make_vain},
      {"tarmac", "signature/query scaled dot-product attention over the others", false, make_tarmac},
      {"mvcnn", "element-wise max over every view (3D shapes only)", true, make_mvcnn},
      {"randcom", "own features with one random other agent's", false, make_randcom, true},
      {"who2com", "handshake, argmax of exactly one other agent", false, make_who2com, true},
      {"when2com_no_hcom", "When2com with keys and queries from the own observation only", false,
       make_when2com_no_hcom},
      {"when2com", "handshake, general attention, activated pruning", false, make_when2com, true},
  };
  return methods;
}

std::vector<std::string> all_methods(Task task, bool reference_only) {
  std::vector<std::string> names;
  for (const MethodInfo& m : method_registry())
    if ((!m.shapes_only || task == Task::kClassification) && (m.has_reference || !reference_only))
      names.push_back(m.name);
  return names;
}

const MethodInfo& find_method(const std::string& name) {
  std::vector<std::string> names;
  for (const MethodInfo& m : method_registry()) {
    if (m.name == name) return m;
    names.push_back(m.name);
  }
  throw_error("unknown method '{}' (known: {})", name, fmt::join(names, ", "));
}

std::shared_ptr<Method> make_method(const std::string& name, const NetworkOptions& options) {
  return find_method(name).make(options);
}

}  // namespace mapsim::bench
