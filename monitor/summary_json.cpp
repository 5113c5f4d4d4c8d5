#include "monitor/summary_json.h"

namespace rovsim {

namespace {

nlohmann::json xyz(const Vector3d& v) {
  return {{"x", v.x()}, {"y", v.y()}, {"z", v.z()}};
}

nlohmann::json or_null(const std::optional<double>& v) {
  return v ? nlohmann::json(*v) : nlohmann::json(nullptr);
}

}  // namespace

nlohmann::json to_json(const MetricsSummary& summary) {
  nlohmann::json out;
  out["max_rel_error_pct"] = xyz(summary.max_rel_error_pct);
  out["rms_error_m"] = xyz(summary.rms_error_m);
  out["max_yaw_error_rad"] = summary.max_yaw_error_rad;
  out["settle_time_s"] = or_null(summary.settle_time_s);
  out["peak_thrust_n"] = summary.peak_thrust_n;
  out["chattering_n_per_s"] = summary.chattering_n_per_s;
  out["duration_s"] = summary.duration_s;
  out["settle_after_s"] = summary.settle_after_s;
  return out;
}

nlohmann::json to_json(const LoopTimingSummary& summary) {
  nlohmann::json out;
  out["loop_latency_ms"] = {{"p50", or_null(summary.latency_p50_ms)},
                            {"p99", or_null(summary.latency_p99_ms)},
                            {"max", or_null(summary.latency_max_ms)},
                            {"matched", summary.matched}};
  out["on_time_fraction"] = or_null(summary.on_time_fraction);
  out["on_time_steps"] = summary.on_time_steps;
  return out;
}

nlohmann::json to_json(const RecordContinuitySummary& summary,
                       const std::vector<std::string>& topic_names) {
  const auto jumps = [](const std::vector<RecordJump>& list) {
    nlohmann::json out = nlohmann::json::array();
    for (const RecordJump& j : list)
      out.push_back({{"from_s", j.from_sim_s}, {"to_s", j.to_sim_s}});
    return out;
  };
  nlohmann::json outages = nlohmann::json::array();
  for (const RecordOutage& o : summary.outages) {
    outages.push_back({{"topic", topic_names.at(static_cast<std::size_t>(o.topic))},
                       {"from_s", o.from_sim_s},
                       {"to_s", o.to_sim_s},
                       {"gap_s", o.gap_s}});
  }
  nlohmann::json out;
  out["record"] = {{"starts_at_s",
                    or_null(summary.starts_at_s >= 0.0 ? std::optional<double>(summary.starts_at_s)
                                                       : std::nullopt)},
                   {"starts_late", summary.starts_late},
                   {"resets", jumps(summary.resets)},
                   {"rewinds", jumps(summary.rewinds)},
                   {"outages", outages}};
  return out;
}

}  // namespace rovsim
