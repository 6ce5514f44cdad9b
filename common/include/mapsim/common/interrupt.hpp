#pragma once
// Ctrl-C (SIGINT) or SIGTERM during a long job (generation, training) as a request to stop after the
// current unit of work, whose files are then complete: the job checks `requested()` between units and
// throws Interrupted, and the same command continues where it stopped. A second signal kills at once.
#include <atomic>
#include <csignal>

#include "mapsim/common/error.hpp"

namespace mapsim {

// A user's stop request; main() prints its message and exits 130 (128 + SIGINT), like a shell.
class Interrupted : public Error {
 public:
  using Error::Error;
};

// Fault injection for the resume and interrupt tests: the environment variable's value N (read once)
// picks the N-th call of reached() over the process (counted from 1, thread-safe), where the caller then
// kills or interrupts itself; unset or 0, never.
class TestCountdown {
 public:
  explicit TestCountdown(const char* variable);
  bool reached();

 private:
  long at_ = 0;
  std::atomic<long> calls_{0};
};

class StopRequest {
 public:
  StopRequest();   // installs the handlers for SIGINT and SIGTERM
  ~StopRequest();  // puts the previous handlers back
  StopRequest(const StopRequest&) = delete;
  StopRequest& operator=(const StopRequest&) = delete;

  bool requested() const;
  // Called after each unit of work (a frame, a training step): requested(). For tests,
  // MAPSIM_TEST_SIGINT_AFTER=N makes the process send itself SIGINT after its N-th unit.
  bool after_unit() const;

 private:
  struct sigaction previous_int_ {};
  struct sigaction previous_term_ {};
};

}  // namespace mapsim
