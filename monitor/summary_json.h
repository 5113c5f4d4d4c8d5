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
#pragma once

#include <nlohmann/json.hpp>

#include "monitor/run_metrics.h"

namespace rovsim {

nlohmann::json to_json(const MetricsSummary& summary);

}  // namespace rovsim
