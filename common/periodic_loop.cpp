#include "common/periodic_loop.h"

#include <sys/resource.h>

#include <cstdio>
#include <stdexcept>

namespace rovsim {

std::string LoopStats::describe() const {
  char text[200];
  std::snprintf(text, sizeof(text),
                "%.1f Hz achieved (%llu ticks in %.1f s), %llu overruns, cpu %.2f s (%.1f %% of a "
                "core)",
                achieved_rate_hz(), static_cast<unsigned long long>(ticks), elapsed_s,
                static_cast<unsigned long long>(overruns), process_cpu_s,
                elapsed_s > 0.0 ? 100.0 * process_cpu_s / elapsed_s : 0.0);
  return text;
}

double process_cpu_seconds() {
  rusage usage{};
  getrusage(RUSAGE_SELF, &usage);
  return usage.ru_utime.tv_sec + usage.ru_stime.tv_sec +
         1e-6 * (usage.ru_utime.tv_usec + usage.ru_stime.tv_usec);
}

PeriodicLoop::PeriodicLoop(double rate_hz, ShutdownSignal& shutdown) : shutdown_(shutdown) {
  if (!(rate_hz > 0.0)) throw std::invalid_argument("PeriodicLoop: rate must be > 0");
  period_ = std::chrono::duration_cast<std::chrono::steady_clock::duration>(
      std::chrono::duration<double>(1.0 / rate_hz));
}

}  // namespace rovsim
