#include "mapsim/common/error.hpp"

#include <cstdio>
#include <cstdlib>

namespace mapsim {

void check_failed(const char* file, int line, const std::string& what) {
  std::fprintf(stderr, "mapsim: internal error at %s:%d: %s\n", file, line, what.c_str());
  std::fflush(stderr);
  std::abort();
}

}  // namespace mapsim
