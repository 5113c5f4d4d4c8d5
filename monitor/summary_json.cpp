#include "monitor/summary_json.h"

namespace rovsim {

namespace {

nlohmann::json xyz(const Vector3d& v) {
  return {{"x", v.x()}, {"y", v.y()}, {"z", v.z()}};
}

}  // namespace

nlohmann::json to_json(const MetricsSummary& summary) {
  nlohmann::json out;
  out["max_rel_error_pct"] = xyz(summary.max_rel_error_pct);
  out["rms_error_m"] = xyz(summary.rms_error_m);
  out["max_yaw_error_rad"] = summary.max_yaw_error_rad;
  out["settle_time_s"] =
      summary.settle_time_s ? nlohmann::json(*summary.settle_time_s) : nlohmann::json(nullptr);
  out["peak_thrust_n"] = summary.peak_thrust_n;
  out["chattering_n_per_s"] = summary.chattering_n_per_s;
  out["duration_s"] = summary.duration_s;
  out["settle_after_s"] = summary.settle_after_s;
  return out;
}

}  // namespace rovsim
