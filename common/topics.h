// The topic table (README "Topics"): names, types, QoS, and what makes a sample valid.
#pragma once

#include <cstdint>

#include "ControllerStatusPubSubTypes.h"
#include "DisturbancePubSubTypes.h"
#include "ThrusterCommandPubSubTypes.h"
#include "VehicleStatePubSubTypes.h"
#include "WrenchCommandPubSubTypes.h"

namespace rovsim {

namespace topics {
constexpr const char* kState = "rovsim/state";
constexpr const char* kWrenchCommand = "rovsim/wrench_cmd";
constexpr const char* kThrustCommand = "rovsim/thrust_cmd";
constexpr const char* kDisturbance = "rovsim/disturbance";
constexpr const char* kControllerStatus = "rovsim/controller_status";
}  // namespace topics

// Physical bounds beyond which a sample is corrupt rather than extreme.
constexpr double kMaxThrustSampleN = 1.0e5;   // [N] per thruster
constexpr double kMaxWrenchSampleN = 1.0e6;   // [N, N·m] per component
constexpr double kMaxCurrentSampleMS = 10.0;  // [m/s]

// nullptr if the sample may be used; otherwise why it must be dropped (NaN, Inf, out of range).
const char* invalid_reason(const msg::VehicleState& sample);
const char* invalid_reason(const msg::WrenchCommand& sample);
const char* invalid_reason(const msg::ThrusterCommand& sample);
const char* invalid_reason(const msg::Disturbance& sample);
const char* invalid_reason(const msg::ControllerStatus& sample);

// Wall clock for the source_time_ns header field.
std::int64_t wall_time_ns();

}  // namespace rovsim
