#include "monitor/console_view.h"

#include <algorithm>
#include <cmath>
#include <cstdarg>
#include <cstdio>

namespace rovsim {

namespace {

const char* const kYellow = "\033[33m";
const char* const kRed = "\033[1;31m";
const char* const kReset = "\033[0m";

std::string format(const char* fmt, ...) __attribute__((format(printf, 1, 2)));
std::string format(const char* fmt, ...) {
  char text[512];
  va_list args;
  va_start(args, fmt);
  std::vsnprintf(text, sizeof(text), fmt, args);
  va_end(args);
  return text;
}

// `text` in `code` when colour is on.
std::string paint(bool colour, const char* code, const std::string& text) {
  return colour ? code + text + kReset : text;
}

bool failed(double efficiency) {
  return efficiency < kFailedEfficiency;
}
bool weak(double efficiency) {
  return !failed(efficiency) && efficiency < 1.0 - kFailedEfficiency;
}

// [----  ###|          ]: '#' the thrust (right positive), '-' the part of the range a weak or
// failed thruster cannot deliver.
std::string thrust_bar(double thrust, double limit, double efficiency) {
  constexpr int kHalfWidth = 10;
  const int filled =
      static_cast<int>(std::round(std::min(1.0, std::abs(thrust) / limit) * kHalfWidth));
  std::string bar(2 * kHalfWidth + 1, ' ');
  bar[kHalfWidth] = '|';
  for (int k = 1; k <= kHalfWidth; ++k) {
    if (static_cast<double>(k - 1) / kHalfWidth >= efficiency - kFailedEfficiency) {
      bar[kHalfWidth + k] = bar[kHalfWidth - k] = '-';
    }
  }
  for (int k = 1; k <= filled; ++k) bar[thrust >= 0 ? kHalfWidth + k : kHalfWidth - k] = '#';
  return "[" + bar + "]";
}

std::string health(double efficiency, bool colour) {
  if (failed(efficiency)) return paint(colour, kRed, "FAILED");
  if (weak(efficiency)) return paint(colour, kYellow, format("weak %3.0f %%", 100.0 * efficiency));
  return "ok";
}

std::string topic_rows(const MonitorSnapshot& s, bool colour) {
  std::string out = "topic                          samples   rate Hz    age s\n";
  for (const auto& t : s.topics) {
    const std::string age = t.age_s < 0.0 ? "never" : format("%.2f", t.age_s);
    const std::string row =
        format("%-28s %9llu %9.1f %8s", t.name.c_str(), static_cast<unsigned long long>(t.samples),
               t.rate_hz, age.c_str());
    out += t.stale() ? paint(colour, kYellow, row + "  STALE") : row;
    if (t.writers > 1) out += paint(colour, kRed, format("  %d WRITERS", t.writers));
    out += "\n";
  }
  // "FAILSAFE GCS: surface  pilot input: sticks neutral": each tripped failsafe and what it does
  std::string failsafes;
  const auto add = [&failsafes](const std::string& item) {
    failsafes += (failsafes.empty() ? " " : "  ") + item;
  };
  if (s.controller_failsafe) add("controller: no state");
  if (s.allocator_failsafe) add("allocator: zero thrust (no wrench)");
  if (s.plant_failsafe) add("plant: zero thrust (no thrust_cmd)");
  if (!s.pilot.gcs_failsafe.empty()) add("GCS: " + s.pilot.gcs_failsafe);
  if (!s.pilot.input_failsafe.empty()) add("pilot input: " + s.pilot.input_failsafe);
  if (!failsafes.empty()) out += paint(colour, kRed, "FAILSAFE" + failsafes) + "\n";
  return out;
}

std::string loop_row(const MonitorSnapshot& s, bool colour) {
  const LoopTimingSummary& l = s.loop;
  std::string out = "loop  state -> thrust_cmd  ";
  out += l.latency_p50_ms ? format("p50 %.2f ms  p99 %.2f ms  max %.2f ms", *l.latency_p50_ms,
                                   *l.latency_p99_ms, *l.latency_max_ms)
                          : std::string("no answer matched yet");
  if (l.on_time_fraction) {
    const std::string on_time =
        format("on time %.2f %% (%llu of %llu steps)", 100.0 * *l.on_time_fraction,
               static_cast<unsigned long long>(l.on_time_steps),
               static_cast<unsigned long long>(l.states));
    out +=
        "   " + (*l.on_time_fraction < kOnTimeWarning ? paint(colour, kYellow, on_time) : on_time);
  }
  return out + "\n";
}

std::string pose_rows(const MonitorSnapshot& s, bool colour) {
  std::string out = "               x [m]     y [m]     z [m]   φ [rad]   θ [rad]   ψ [rad]\n";
  auto row = [&](const char* label, const Vector6d& v) {
    out += format("%-10s %9.3f %9.3f %9.3f %9.4f %9.4f %9.4f\n", label, v[0], v[1], v[2], v[3],
                  v[4], v[5]);
  };
  row("pose", s.eta);
  row("reference", s.eta_desired);
  row("error", s.error);
  row("d_hat", s.d_hat);
  out += format("rel. error [%%]  x %6.2f   y %6.2f   z %6.2f", s.relative_error_pct[0],
                s.relative_error_pct[1], s.relative_error_pct[2]);
  if (s.adaptation_frozen) out += "   " + paint(colour, kYellow, "adaptation frozen");
  return out + "\n";
}

std::string thruster_rows(const MonitorSnapshot& s, bool colour) {
  const int n = static_cast<int>(s.thrust.size());
  std::string out = n == 0 ? std::string("thrusters  ")
                           : format("thrusters  limits +%.0f / -%.0f N   ",
                                    s.max_forward.maxCoeff(), s.max_reverse.maxCoeff());
  const std::string scale = format("wrench scale %.3f", s.command_scale);
  out += s.command_scale < 1.0 ? paint(colour, kRed, scale + " (out of reach)") : scale;
  out += "\n";
  for (int i = 0; i < n; ++i) {
    const double e = s.thruster_efficiency[i];
    const double limit = s.thrust[i] >= 0.0 ? s.max_forward[i] : s.max_reverse[i];
    out += format("T%-2d %7.0f N ", i + 1, s.thrust[i]) + thrust_bar(s.thrust[i], limit, e) + " " +
           (s.saturated[i] ? paint(colour, kRed, "SAT") : "   ") + "  " + health(e, colour) + "\n";
  }
  return out;
}

std::string disturbance_rows(const MonitorSnapshot& s, bool colour) {
  const DisturbanceOverrides& o = s.overrides;
  std::string out = "disturbance  preset " + s.disturbance_preset;
  out += s.disturbance_preset == "?" ? " (no sample yet)"
                                     : format(" (A = %.0f N)", s.disturbance_amplitude_n);
  if (o.known && o.preset_scale != 1.0) {
    out += "  " + paint(colour, kYellow, format("scale %.2f", o.preset_scale));
  }
  const Vector6d& w = s.disturbance_wrench;
  out += format("\n  force  [N]    X %7.0f   Y %7.0f   Z %7.0f\n", w[0], w[1], w[2]);
  out += format("  moment [N·m]  K %7.0f   M %7.0f   N %7.0f\n", w[3], w[4], w[5]);
  out += format("  current       %.3f m/s towards %.1f°  (N %.3f, E %.3f m/s)", s.current_speed,
                s.current_direction_deg, s.current_ned[0], s.current_ned[1]);
  if (o.known && o.current_mode != "model") out += "  " + paint(colour, kYellow, o.current_mode);
  out += "\n";
  if (!o.known) return out;
  if (!o.force_active) {
    out += "  injected      none\n";
  } else {
    const Vector6d& f = o.force;
    std::string added = format("force (%.0f, %.0f, %.0f) N", f[0], f[1], f[2]);
    if (!f.tail<3>().isZero()) added += format("  moment (%.0f, %.0f, %.0f) N·m", f[3], f[4], f[5]);
    added += " " + o.force_frame + (o.force_pulse ? "  pulse" : "");
    added += o.force_remaining_s >= 0.0 ? format("  %.1f s left", o.force_remaining_s)
                                        : std::string("  until cleared");
    out += "  injected      " + paint(colour, kYellow, added) + "\n";
  }
  if (!o.last_command.empty()) out += "  last command  " + o.last_command + "\n";
  return out;
}

}  // namespace

std::string render_dashboard(const MonitorSnapshot& s, bool colour) {
  std::string out = format("rovsim monitor   vehicle %u   t = %.2f s   ", s.vehicle_id, s.sim_time);
  out += s.running ? "running" : paint(colour, kYellow, "HOLDING t = 0");
  out += format("   %s   law %s   reference %s", s.lockstep ? "lockstep" : "realtime",
                s.law.c_str(), s.reference.c_str());
  if (s.pilot.known) {
    out += s.pilot.active ? "   pilot " + s.pilot.mode + (s.pilot.armed ? " armed" : " disarmed")
                          : std::string("   pilot off");
  }
  out += "\n\n";
  out += topic_rows(s, colour);
  out += loop_row(s, colour) + "\n";
  for (const std::string& note : s.record_notes) {
    out += paint(colour, kYellow, "record: " + note) + "\n";
  }
  out += pose_rows(s, colour) + "\n";
  out += thruster_rows(s, colour) + "\n";
  out += disturbance_rows(s, colour);
  if (s.navigation.known) {
    const NavigationView& n = s.navigation;
    out += format(
        "\nnav error  x %+.3f (3σ %.3f)  y %+.3f (3σ %.3f)  z %+.3f (3σ %.3f) m   ψ %+.2f (3σ "
        "%.2f) deg   position RMS %.3f m\n",
        n.eta_error[0], n.eta_three_sigma[0], n.eta_error[1], n.eta_three_sigma[1], n.eta_error[2],
        n.eta_three_sigma[2], n.eta_error[5] * 180.0 / M_PI, n.eta_three_sigma[5] * 180.0 / M_PI,
        n.position_rms_m);
  }
  if (s.seabed.known) {
    const SeabedView& b = s.seabed;
    out +=
        "\nseabed     " +
        (b.on_bottom
             ? paint(colour, kYellow,
                     format("ON BOTTOM (%d points, %.1f N)", b.points_in_contact, b.normal_force_n))
             : std::string("clear")) +
        format("   altitude %.2f m   seabed at %.2f m\n", b.altitude_m, b.seabed_depth_m);
  }
  if (s.tether.known) {
    const TetherView& t = s.tether;
    out += format(
        "\ntether     vehicle %.1f N   top %.1f N   largest %.1f N (run %.1f N) of %.0f N "
        "breaking\n",
        t.vehicle_tension_n, t.top_tension_n, t.max_tension_n, t.largest_tension_n,
        t.breaking_strength_n);
    if (t.over_breaking_strength) {
      out += paint(colour, kRed,
                   format("           PAST BREAKING STRENGTH: %.1f N > %.0f N", t.max_tension_n,
                          t.breaking_strength_n)) +
             "\n";
    } else if (t.samples_over > 0) {
      out += paint(colour, kYellow,
                   format("           was past its breaking strength in %llu samples (largest "
                          "%.1f N)",
                          static_cast<unsigned long long>(t.samples_over), t.largest_tension_n)) +
             "\n";
    }
  }
  return out;
}

std::string terminal_frame(const std::string& dashboard) {
  // Home, then each line erased to its end and the rest of the screen below: no flicker from a
  // full clear, and no leftovers from a longer previous frame.
  std::string out = "\033[H";
  std::size_t start = 0;
  while (start < dashboard.size()) {
    const std::size_t end = dashboard.find('\n', start);
    const std::size_t stop = end == std::string::npos ? dashboard.size() : end;
    out.append(dashboard, start, stop - start);
    out += "\033[K\n";
    start = stop + 1;
  }
  return out + "\033[J";
}

std::string render_line(const MonitorSnapshot& s) {
  std::string rates;
  for (const auto& t : s.topics) rates += format(" %s=%.0fHz", t.name.c_str(), t.rate_hz);
  std::string line =
      format("t=%.2f %s pos=(%.2f,%.2f,%.2f) ψ=%.3f err%%=(%.2f,%.2f,%.2f) maxT=%.0fN%s",
             s.sim_time, s.running ? "run" : "hold", s.eta[0], s.eta[1], s.eta[2], s.eta[5],
             s.relative_error_pct[0], s.relative_error_pct[1], s.relative_error_pct[2],
             s.thrust.size() > 0 ? s.thrust.cwiseAbs().maxCoeff() : 0.0, rates.c_str());
  if (s.loop.latency_p50_ms) {
    line += format(" loop_ms=%.2f/%.2f/%.2f", *s.loop.latency_p50_ms, *s.loop.latency_p99_ms,
                   *s.loop.latency_max_ms);
  }
  if (s.loop.on_time_fraction) line += format(" on_time=%.2f%%", 100.0 * *s.loop.on_time_fraction);
  if (s.navigation.known) {
    const NavigationView& n = s.navigation;
    line +=
        format(" nav_err=(%.3f,%.3f,%.3f)m/3σ(%.3f,%.3f,%.3f) ψ_err=%.2f/3σ%.2fdeg nav_rms=%.3fm",
               n.eta_error[0], n.eta_error[1], n.eta_error[2], n.eta_three_sigma[0],
               n.eta_three_sigma[1], n.eta_three_sigma[2], n.eta_error[5] * 180.0 / M_PI,
               n.eta_three_sigma[5] * 180.0 / M_PI, n.position_rms_m);
  }
  if (s.seabed.known) {
    line += format(" altitude=%.2fm", s.seabed.altitude_m);
    if (s.seabed.on_bottom) line += " ON_BOTTOM";
  }
  if (s.tether.known) {
    line += format(" tether=%.1fN/%.1fN", s.tether.vehicle_tension_n, s.tether.top_tension_n);
    if (s.tether.over_breaking_strength) line += " TETHER_PAST_BREAKING";
  }
  // Only what is wrong, so that a healthy run's line stays short.
  auto flag = [&line](const char* label, const std::string& items) {
    if (!items.empty()) line += std::string(" ") + label + "=" + items.substr(1);
  };
  std::string saturated, failed_list, weak_list, stale, writers, failsafe;
  for (int i = 0; i < s.thrust.size(); ++i) {
    const std::string name = ",T" + std::to_string(i + 1);
    if (s.saturated[i]) saturated += name;
    if (failed(s.thruster_efficiency[i])) failed_list += name;
    if (weak(s.thruster_efficiency[i])) weak_list += name;
  }
  for (const auto& t : s.topics) {
    if (t.stale()) stale += "," + t.name;
    if (t.writers > 1) writers += "," + t.name;
  }
  if (s.controller_failsafe) failsafe += ",controller";
  if (s.allocator_failsafe) failsafe += ",allocator";
  if (s.plant_failsafe) failsafe += ",plant";
  // "FAILSAFE=gcs:surface": the action, with its spaces as '_' so that the line splits on ' '
  const auto action = [](std::string a) {
    std::replace(a.begin(), a.end(), ' ', '_');
    return a;
  };
  if (!s.pilot.gcs_failsafe.empty()) failsafe += ",gcs:" + action(s.pilot.gcs_failsafe);
  if (!s.pilot.input_failsafe.empty()) failsafe += ",pilot_input:" + action(s.pilot.input_failsafe);
  flag("SAT", saturated);
  flag("FAILED", failed_list);
  flag("WEAK", weak_list);
  flag("STALE", stale);
  flag("FAILSAFE", failsafe);
  flag("WRITERS>1", writers);
  return line;
}

}  // namespace rovsim
