#pragma once
// Wall-clock timing for --stats, progress lines and logs: a steady clock, so that setting the system
// clock cannot skew a figure.
#include <chrono>

namespace mapsim {

using Clock = std::chrono::steady_clock;

inline double seconds_since(Clock::time_point start) {
  return std::chrono::duration<double>(Clock::now() - start).count();
}

}  // namespace mapsim
