// The topic table (docs/processes-and-topics.md "Topics"): names, types, QoS, and what makes a
// sample valid.
#pragma once

#include <cstdint>

#include "AhrsSamplePubSubTypes.h"
#include "AltimeterSamplePubSubTypes.h"
#include "ControllerCommandPubSubTypes.h"
#include "ControllerStatusPubSubTypes.h"
#include "DepthSamplePubSubTypes.h"
#include "DisturbanceActivePubSubTypes.h"
#include "DisturbanceCommandPubSubTypes.h"
#include "DisturbancePubSubTypes.h"
#include "DvlSamplePubSubTypes.h"
#include "NavStatePubSubTypes.h"
#include "RecorderProgressPubSubTypes.h"
#include "SeabedContactPubSubTypes.h"
#include "SensorCommandPubSubTypes.h"
#include "TetherPubSubTypes.h"
#include "ThrusterCommandPubSubTypes.h"
#include "UsblSamplePubSubTypes.h"
#include "VehicleStatePubSubTypes.h"
#include "WrenchCommandPubSubTypes.h"
#include "common/input_bounds.h"
#include "common/types.h"

namespace rovsim {

namespace topics {
constexpr const char* kState = "rovsim/state";
constexpr const char* kWrenchCommand = "rovsim/wrench_cmd";
constexpr const char* kThrustCommand = "rovsim/thrust_cmd";
constexpr const char* kDisturbance = "rovsim/disturbance";
constexpr const char* kControllerStatus = "rovsim/controller_status";
// Live operation (issue 4): commands from rov_inject and the generator's active state. All
// three are TRANSIENT_LOCAL (TopicQos::kLatched), keyed by vehicle, rarely written.
constexpr const char* kDisturbanceCommand = "rovsim/disturbance_cmd";    // DisturbanceCommand
constexpr const char* kDisturbanceActive = "rovsim/disturbance_active";  // DisturbanceActive
constexpr const char* kControllerCommand = "rovsim/controller_cmd";      // ControllerCommand
// Lockstep flow control (issue 3): how far each recorder's record is complete. TRANSIENT_LOCAL.
constexpr const char* kRecorderProgress = "rovsim/recorder_progress";  // RecorderProgress
// Sensing and navigation (issue 21): rov_sensors publishes each sensor at its own rate, every
// sample stamped with the sim time it measures; rov_navigator fuses them into nav_state.
// Loop QoS (TopicQos::kLoop writers; their readers in rov_navigator and the recorder keep all).
constexpr const char* kDvl = "rovsim/sensors/dvl";           // DvlSample
constexpr const char* kDepth = "rovsim/sensors/depth";       // DepthSample
constexpr const char* kAhrs = "rovsim/sensors/ahrs";         // AhrsSample
constexpr const char* kUsbl = "rovsim/sensors/usbl";         // UsblSample
constexpr const char* kNavState = "rovsim/nav_state";        // NavState
constexpr const char* kSensorCommand = "rovsim/sensor_cmd";  // SensorCommand, TRANSIENT_LOCAL
// The seabed (issue 29): rov_plant's contact with it, with each state, only when the scenario
// has a seabed (docs/seabed.md). Loop QoS.
constexpr const char* kSeabedContact = "rovsim/seabed_contact";  // SeabedContact
// rov_sensors' echo sounder, with a seabed and sensors.yaml altimeter.enabled. Loop QoS.
constexpr const char* kAltimeter = "rovsim/sensors/altimeter";  // AltimeterSample
// The tether (issue 30): rov_plant's cable, every 1 / tether.publish_hz of sim time, only when
// plant.yaml's tether is enabled (docs/waves-and-tether.md). Loop QoS.
constexpr const char* kTether = "rovsim/tether";  // Tether
}  // namespace topics

// The topic table: every topic, its IDL type (idl/<type_name>.idl) and whether it is latched
// (TopicQos::kLatched: TRANSIENT_LOCAL, KEEP_LAST 1 per key; else the loop QoS of
// common/topic_endpoints.h). For tools that list or bridge every topic.
struct TopicInfo {
  const char* name;
  const char* type_name;
  bool latched;
};
inline constexpr TopicInfo kTopicTable[] = {
    {topics::kState, "VehicleState", false},
    {topics::kWrenchCommand, "WrenchCommand", false},
    {topics::kThrustCommand, "ThrusterCommand", false},
    {topics::kDisturbance, "Disturbance", false},
    {topics::kControllerStatus, "ControllerStatus", false},
    {topics::kDisturbanceCommand, "DisturbanceCommand", true},
    {topics::kDisturbanceActive, "DisturbanceActive", true},
    {topics::kControllerCommand, "ControllerCommand", true},
    {topics::kRecorderProgress, "RecorderProgress", true},
    {topics::kDvl, "DvlSample", false},
    {topics::kDepth, "DepthSample", false},
    {topics::kAhrs, "AhrsSample", false},
    {topics::kUsbl, "UsblSample", false},
    {topics::kNavState, "NavState", false},
    {topics::kSensorCommand, "SensorCommand", true},
    {topics::kSeabedContact, "SeabedContact", false},
    {topics::kAltimeter, "AltimeterSample", false},
    {topics::kTether, "Tether", false},
};

// Bounds beyond which a command to rov_disturbance or rov_controller is corrupt rather than
// extreme. The loop topics (thrust, wrench, disturbance) are bounded by the vehicle instead:
// see beyond_bounds() below.
constexpr double kMaxWrenchSampleN = 1.0e6;   // [N, N·m] per component
constexpr double kMaxCurrentSampleMS = 10.0;  // [m/s]
constexpr double kMaxWaypointM = 1.0e4;       // [m, rad] per waypoint component
constexpr double kMaxAltitudeHoldM = 1000.0;  // [m] an altitude hold (no DVL sees farther)
// Bounds of the sensing topics beyond which a sample is corrupt rather than extreme.
constexpr double kMaxSensorSpeedMS = 50.0;        // [m/s] DVL velocity per axis, ν̂ per axis
constexpr double kMaxSensorPositionM = 1.0e6;     // [m] USBL fix, η̂ position per axis, depth
constexpr double kMaxSensorRateRadS = 100.0;      // [rad/s] gyro, ω̂ per axis
constexpr double kMaxSensorFaultDurationS = 1e6;  // [s] a DVL dropout command
constexpr double kMaxDepthBiasStepM = 1.0e3;      // [m] a depth bias step command
constexpr double kMaxHeadingJumpDeg = 360.0;      // [deg] a heading jump command
// rovsim/tether: node_position_ned holds 3 values per node, at most kMaxTetherNodes nodes
// (idl/Tether.idl's bound, 1503: TetherParams::kMaxSegments + 1); a tension or force beyond
// kMaxTetherForceN (breaking_strength_n's bound) or a node beyond kMaxSensorPositionM is corrupt.
constexpr int kMaxTetherNodes = 501;
constexpr double kMaxTetherForceN = 1.0e9;

// nullptr if the sample may be used; otherwise why it must be dropped (NaN, Inf, out of range).
// Every reader applies it (common/topic_endpoints.h).
const char* invalid_reason(const msg::VehicleState& sample);
const char* invalid_reason(const msg::WrenchCommand& sample);
const char* invalid_reason(const msg::ThrusterCommand& sample);
const char* invalid_reason(const msg::Disturbance& sample);
const char* invalid_reason(const msg::ControllerStatus& sample);
const char* invalid_reason(const msg::DisturbanceCommand& sample);
const char* invalid_reason(const msg::DisturbanceActive& sample);
const char* invalid_reason(const msg::ControllerCommand& sample);
const char* invalid_reason(const msg::RecorderProgress& sample);
const char* invalid_reason(const msg::DvlSample& sample);
const char* invalid_reason(const msg::DepthSample& sample);
const char* invalid_reason(const msg::AhrsSample& sample);
const char* invalid_reason(const msg::UsblSample& sample);
const char* invalid_reason(const msg::NavState& sample);
const char* invalid_reason(const msg::SensorCommand& sample);
const char* invalid_reason(const msg::SeabedContact& sample);
const char* invalid_reason(const msg::AltimeterSample& sample);
const char* invalid_reason(const msg::Tether& sample);

// The per-thruster sequences of a sample against the reader's vehicle: nullptr if they hold one
// value per thruster of `count`. invalid_reason() accepts any length kMinThrusters..kMaxThrusters;
// every reader that knows its vehicle applies these on top.
const char* thruster_count_mismatch(const msg::VehicleState& sample, int count);
const char* thruster_count_mismatch(const msg::ThrusterCommand& sample, int count);
const char* thruster_count_mismatch(const msg::Disturbance& sample, int count);
const char* thruster_count_mismatch(const msg::DisturbanceActive& sample, int count);

// What the vehicle can take on its loop inputs (docs/configuration.md "Limits and bounds"); a
// reader of rov_plant or rov_allocator applies these on top of invalid_reason(). nullptr if
// within.
//   thrust:  one per thruster, −reverse_limit_i <= f_i <= forward_limit_i (rov_plant:
//            thrust_reject_factor × max_forward_n / max_reverse_n; below that a command beyond
//            the limit is clamped by the plant and counted)
//   wrench:  |τ_i| <= limit_i per axis (rov_allocator: wrench_reject_factor × what the layout can
//            produce on that axis, ThrusterLayout::max_wrench())
//   disturbance: |current| (the NED vector's norm), |force| and |moment| (norms) within the
//            plant's input_bounds
const char* beyond_bounds(const msg::ThrusterCommand& sample, const ThrustVector& forward_limit,
                          const ThrustVector& reverse_limit);
const char* beyond_bounds(const msg::WrenchCommand& sample, const Vector6d& limit);
const char* beyond_bounds(const msg::Disturbance& sample, const DisturbanceBounds& bounds);

// Names of the enums as the configs and summaries spell them: "asm", "smc", "open_loop";
// "none", "small", "medium", "large", "custom"; "spiral", "hold", "waypoint".
const char* law_name(msg::ControlLaw law);
const char* preset_name(msg::DisturbancePreset preset);
const char* reference_name(msg::ReferenceKind kind);
// "dvl_dropout", "depth_bias", "heading_jump", "clear".
const char* sensor_command_name(msg::SensorCommandKind kind);

// Wall clock for the source_time_ns header field.
std::int64_t wall_time_ns();

}  // namespace rovsim
