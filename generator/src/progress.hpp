#pragma once
// Progress of a run on stderr: a bar with agent-frames/s and time left on a terminal, a plain line every
// few seconds otherwise, nothing when quiet.
#include <cstddef>
#include <string>

#include "mapsim/common/clock.hpp"

namespace mapsim {

class Progress {
 public:
  Progress(size_t total_units, size_t agents_per_unit, bool quiet, std::string label);
  void advance();  // one more unit done
  void finish();

 private:
  void print(bool final);

  size_t total_, done_ = 0, agents_;
  bool quiet_, terminal_;
  std::string label_;
  Clock::time_point start_, last_print_;
};

}  // namespace mapsim
