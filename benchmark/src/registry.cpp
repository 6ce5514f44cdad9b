#include <fmt/format.h>

#include <algorithm>

#include "mapsim/benchmark/bench.hpp"
#include "mapsim/benchmark/method.hpp"
#include "mapsim/common/error.hpp"

namespace mapsim::bench {

// One line per method, in the results table's order: references first, then fully connected, then
// the learned groups. Method `x` is src/methods/x.cpp, which defines `MethodInfo x_method()`.
#define MAPSIM_METHODS(X) \
  X(allnorm)              \
  X(nocom)                \
  X(catall)               \
  X(auxattend)            \
  X(commnet)              \
  X(vain)                 \
  X(tarmac)               \
  X(mvcnn)                \
  X(randcom)              \
  X(who2com)              \
  X(when2com_no_hcom)     \
  X(when2com)

#define MAPSIM_DECLARE_METHOD(name) MethodInfo name##_method();
MAPSIM_METHODS(MAPSIM_DECLARE_METHOD)

const std::vector<MethodInfo>& method_registry() {
#define MAPSIM_METHOD_INFO(name) name##_method(),
  static const std::vector<MethodInfo> methods = {MAPSIM_METHODS(MAPSIM_METHOD_INFO)};
  return methods;
}

std::vector<std::string> all_methods(Task task, bool reference_only) {
  std::vector<std::string> names;
  for (const MethodInfo& m : method_registry())
    if ((!m.shapes_only || task == Task::kClassification) && (m.has_reference || !reference_only))
      names.push_back(m.name);
  return names;
}

std::vector<std::vector<std::string>> method_runs(Task task, bool reference) {
  const std::vector<std::string> names = all_methods(task, reference);
  NetworkOptions options;
  options.variant = reference ? Variant::kReference : Variant::kPaper;
  const auto trainer_of = [&](const std::string& name) -> std::string {
    const MethodInfo& info = find_method(name);
    return info.trains_as ? info.trains_as(options) : "";
  };
  std::vector<std::vector<std::string>> runs;
  for (const std::string& name : names) {
    if (std::find(names.begin(), names.end(), trainer_of(name)) != names.end()) continue;  // in its trainer's
    runs.push_back({name});
    for (const std::string& other : names)
      if (trainer_of(other) == name) runs.back().push_back(other);
  }
  return runs;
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
