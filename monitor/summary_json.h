// MetricsSummary as the summary JSON of DESIGN.md §6. The monitor node adds `controller`,
// `disturbance` and `samples` itself.
//
//   {
//     "max_rel_error_pct": {"x": …, "y": …, "z": …},   [%]
//     "rms_error_m": {"x": …, "y": …, "z": …},         [m]
//     "max_yaw_error_rad": …,                          [rad]
//     "settle_time_s": … or null (never settled),      [s]
//     "peak_thrust_n": …,                              [N]
//     "chattering_n_per_s": …,                         [N/s]
//     "duration_s": …,                                 [s]
//     "settle_after_s": …                              [s]
//   }
//
// LoopTimingSummary (issue 10) adds, each value null when there is nothing to measure:
//   {
//     "loop_latency_ms": {"p50": …, "p99": …, "max": …, "matched": N},  [ms] state → thrust_cmd
//     "on_time_fraction": …,       steps that applied the thrust answering their opening state
//     "on_time_steps": N           how many such steps
//   }
//
// RecordContinuitySummary (issue 8) adds what the record says of its own completeness:
//   {
//     "record": {"starts_at_s": …, "starts_late": bool,      the first state recorded [s]
//                "resets": [{"from_s": …, "to_s": …}],       sim time began again
//                "rewinds": [{"from_s": …, "to_s": …}],      a restarted plant resumed
//                "outages": [{"topic": "state", "from_s": …, "to_s": …, "gap_s": …}]}
//   }
#pragma once

#include <nlohmann/json.hpp>

#include "monitor/loop_timing.h"
#include "monitor/record_continuity.h"
#include "monitor/run_metrics.h"

namespace rovsim {

nlohmann::json to_json(const MetricsSummary& summary);
nlohmann::json to_json(const LoopTimingSummary& summary);
// `topic_names[i]` names topic index i of the outages.
nlohmann::json to_json(const RecordContinuitySummary& summary,
                       const std::vector<std::string>& topic_names);

}  // namespace rovsim
