#include "mapsim/common/interrupt.hpp"

#include <cstdlib>

namespace mapsim {

namespace {

volatile std::sig_atomic_t g_stop = 0;

void on_signal(int) { g_stop = 1; }

}  // namespace

StopRequest::StopRequest() {
  g_stop = 0;
  struct sigaction action {};
  action.sa_handler = on_signal;
  sigemptyset(&action.sa_mask);
  // SA_RESETHAND: the first signal asks politely, the next one gets the default action (terminate).
  action.sa_flags = SA_RESETHAND;
  sigaction(SIGINT, &action, &previous_int_);
  sigaction(SIGTERM, &action, &previous_term_);
}

StopRequest::~StopRequest() {
  sigaction(SIGINT, &previous_int_, nullptr);
  sigaction(SIGTERM, &previous_term_, nullptr);
}

bool StopRequest::requested() const { return g_stop != 0; }

bool StopRequest::after_unit() const {
  static TestCountdown sigint_after("MAPSIM_TEST_SIGINT_AFTER");
  if (sigint_after.reached()) ::raise(SIGINT);
  return requested();
}

TestCountdown::TestCountdown(const char* variable) {
  const char* value = std::getenv(variable);
  at_ = value ? std::atol(value) : 0L;
}

bool TestCountdown::reached() { return at_ > 0 && ++calls_ == at_; }

}  // namespace mapsim
