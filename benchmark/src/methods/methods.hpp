#pragma once
// One factory per method file; the registry (src/registry.cpp) lists them by name.
#include "mapsim/benchmark/method.hpp"

namespace mapsim::bench {

std::shared_ptr<Method> make_when2com(const NetworkOptions& options);
std::shared_ptr<Method> make_when2com_no_hcom(const NetworkOptions& options);
std::shared_ptr<Method> make_who2com(const NetworkOptions& options);
std::shared_ptr<Method> make_auxattend(const NetworkOptions& options);
std::shared_ptr<Method> make_catall(const NetworkOptions& options);
std::shared_ptr<Method> make_randcom(const NetworkOptions& options);
std::shared_ptr<Method> make_commnet(const NetworkOptions& options);
std::shared_ptr<Method> make_vain(const NetworkOptions& options);
std::shared_ptr<Method> make_tarmac(const NetworkOptions& options);
std::shared_ptr<Method> make_mvcnn(const NetworkOptions& options);
std::shared_ptr<Method> make_nocom(const NetworkOptions& options);
std::shared_ptr<Method> make_allnorm(const NetworkOptions& options);

}  // namespace mapsim::bench
