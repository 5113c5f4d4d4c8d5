// The monitor's live view: a refreshing table on a terminal, one plain line otherwise.
#pragma once

#include <array>
#include <string>

#include "common/types.h"

namespace rovsim {

struct TopicActivity {
  std::string name;
  std::uint64_t samples = 0;
  double rate_hz = 0.0;  // over the last display period
  double age_s = -1.0;   // since the last sample; < 0: never seen
};

struct MonitorSnapshot {
  double sim_time = 0.0;
  bool running = false;
  std::array<TopicActivity, 5> topics;
  Vector6d eta = Vector6d::Zero();
  Vector6d eta_desired = Vector6d::Zero();
  Vector6d error = Vector6d::Zero();
  Vector3d relative_error_pct = Vector3d::Zero();  // against the amplitudes seen so far
  Vector6d d_hat = Vector6d::Zero();
  ThrustVector thrust = ThrustVector::Zero();
  std::array<bool, kThrusterCount> saturated{};
  double thrust_limit_n = 5000.0;
  std::string law = "?";
  std::string disturbance = "?";
  Vector3d current_ned = Vector3d::Zero();
  Vector6d disturbance_wrench = Vector6d::Zero();
};

// Multi-line table with ANSI clear-screen, for a terminal.
std::string render_table(const MonitorSnapshot& snapshot);
// One line for logs and pipes.
std::string render_line(const MonitorSnapshot& snapshot);

}  // namespace rovsim
