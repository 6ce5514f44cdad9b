#include "progress.hpp"

#include <fmt/format.h>
#include <unistd.h>

#include <cstdio>

namespace mapsim {

namespace {

std::string clock_text(double seconds) {
  const auto s = static_cast<long>(seconds + 0.5);
  return fmt::format("{}:{:02}:{:02}", s / 3600, s / 60 % 60, s % 60);
}

}  // namespace

Progress::Progress(size_t total_units, size_t agents_per_unit, bool quiet, std::string label)
    : total_(total_units),
      agents_(agents_per_unit),
      quiet_(quiet),
      terminal_(::isatty(STDERR_FILENO) == 1),
      label_(std::move(label)),
      start_(Clock::now()),
      last_print_(start_) {}

void Progress::advance() {
  ++done_;
  const auto now = Clock::now();
  const auto interval = terminal_ ? std::chrono::milliseconds(200) : std::chrono::milliseconds(10000);
  if (now - last_print_ >= interval) {
    last_print_ = now;
    print(false);
  }
}

void Progress::finish() {
  if (total_ > 0) print(true);
}

void Progress::print(bool final) {
  if (quiet_) return;
  const double elapsed = seconds_since(start_);
  const double fps = elapsed > 0 ? static_cast<double>(done_ * agents_) / elapsed : 0.0;
  const double left =
      done_ > 0 ? elapsed * static_cast<double>(total_ - done_) / static_cast<double>(done_) : 0.0;
  const double fraction = total_ > 0 ? static_cast<double>(done_) / static_cast<double>(total_) : 1.0;
  const std::string figures =
      fmt::format("{}/{} frames, {:.1f} agent-frames/s, {} left", done_, total_, fps, clock_text(left));
  if (terminal_) {
    constexpr int kWidth = 30;
    const int filled = static_cast<int>(fraction * kWidth);
    std::fprintf(stderr, "\r%s [%s%s] %3.0f%% %s", label_.c_str(), std::string(filled, '#').c_str(),
                 std::string(kWidth - filled, '.').c_str(), 100 * fraction, figures.c_str());
    if (final) std::fputc('\n', stderr);
  } else {
    std::fprintf(stderr, "%s %3.0f%% %s\n", label_.c_str(), 100 * fraction, figures.c_str());
  }
  std::fflush(stderr);
}

}  // namespace mapsim
