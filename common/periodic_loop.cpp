#include "common/periodic_loop.h"

#include <cstdio>
#include <stdexcept>

namespace rovsim {

std::string LoopStats::describe() const {
  char text[160];
  std::snprintf(text, sizeof(text), "%.1f Hz achieved (%llu ticks in %.1f s), %llu overruns",
                achieved_rate_hz(), static_cast<unsigned long long>(ticks), elapsed_s,
                static_cast<unsigned long long>(overruns));
  return text;
}

PeriodicLoop::PeriodicLoop(double rate_hz, ShutdownSignal& shutdown) : shutdown_(shutdown) {
  if (!(rate_hz > 0.0)) throw std::invalid_argument("PeriodicLoop: rate must be > 0");
  period_ = std::chrono::duration_cast<std::chrono::steady_clock::duration>(
      std::chrono::duration<double>(1.0 / rate_hz));
}

}  // namespace rovsim
