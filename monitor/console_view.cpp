#include "monitor/console_view.h"

#include <algorithm>
#include <cmath>
#include <cstdarg>
#include <cstdio>

namespace rovsim {

namespace {

std::string format(const char* fmt, ...) __attribute__((format(printf, 1, 2)));
std::string format(const char* fmt, ...) {
  char text[512];
  va_list args;
  va_start(args, fmt);
  std::vsnprintf(text, sizeof(text), fmt, args);
  va_end(args);
  return text;
}

std::string thrust_bar(double thrust, double limit, bool saturated) {
  constexpr int kHalfWidth = 10;
  const int filled =
      static_cast<int>(std::round(std::min(1.0, std::abs(thrust) / limit) * kHalfWidth));
  std::string bar(2 * kHalfWidth + 1, ' ');
  bar[kHalfWidth] = '|';
  for (int k = 1; k <= filled; ++k) bar[thrust >= 0 ? kHalfWidth + k : kHalfWidth - k] = '#';
  return "[" + bar + "]" + (saturated ? " SAT" : "");
}

}  // namespace

std::string render_table(const MonitorSnapshot& s) {
  std::string out = "\033[H\033[2J";
  out += format("rovsim monitor   t = %8.2f s   %s   law %s   disturbance %s\n\n", s.sim_time,
                s.running ? "running" : "HOLDING t=0", s.law.c_str(), s.disturbance.c_str());
  out += "topic                       samples    rate Hz   age s\n";
  for (const auto& t : s.topics) {
    const bool stale = t.age_s < 0.0 || t.age_s > 1.0;
    out += format("%s%-26s %8llu %10.1f %7s%s\n", stale ? "\033[33m" : "", t.name.c_str(),
                  static_cast<unsigned long long>(t.samples), t.rate_hz,
                  t.age_s < 0.0 ? "never" : format("%.2f", t.age_s).c_str(),
                  stale ? "  STALE\033[0m" : "");
  }
  out += "\n          x [m]     y [m]     z [m]   φ [rad]   θ [rad]   ψ [rad]\n";
  auto row = [&](const char* label, const Vector6d& v) {
    out += format("%-6s %9.3f %9.3f %9.3f %9.4f %9.4f %9.4f\n", label, v[0], v[1], v[2], v[3], v[4],
                  v[5]);
  };
  row("pose", s.eta);
  row("ref", s.eta_desired);
  row("error", s.error);
  row("d_hat", s.d_hat);
  out += format("rel. error %%   x %6.2f   y %6.2f   z %6.2f\n\n", s.relative_error_pct[0],
                s.relative_error_pct[1], s.relative_error_pct[2]);
  for (int i = 0; i < kThrusterCount; ++i) {
    out += format("T%d %8.0f N %s\n", i + 1, s.thrust[i],
                  thrust_bar(s.thrust[i], s.thrust_limit_n, s.saturated[i]).c_str());
  }
  out += format("\ncurrent NED [m/s] %6.3f %6.3f   force body [N] %7.0f %7.0f %7.0f\n",
                s.current_ned[0], s.current_ned[1], s.disturbance_wrench[0],
                s.disturbance_wrench[1], s.disturbance_wrench[2]);
  return out;
}

std::string render_line(const MonitorSnapshot& s) {
  std::string rates;
  for (const auto& t : s.topics) rates += format(" %s=%.0fHz", t.name.c_str(), t.rate_hz);
  return format("t=%.2f %s pos=(%.2f,%.2f,%.2f) ψ=%.3f err%%=(%.2f,%.2f,%.2f) maxT=%.0fN%s",
                s.sim_time, s.running ? "run" : "hold", s.eta[0], s.eta[1], s.eta[2], s.eta[5],
                s.relative_error_pct[0], s.relative_error_pct[1], s.relative_error_pct[2],
                s.thrust.cwiseAbs().maxCoeff(), rates.c_str());
}

}  // namespace rovsim
