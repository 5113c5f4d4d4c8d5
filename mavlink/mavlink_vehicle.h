// One vehicle's side of the MAVLink link, as an ArduSub vehicle answers a ground station: the
// frames it receives (counted and dropped when bad, mavlink/frame.h), the commands it answers
// with COMMAND_ACK, and the telemetry streams it sends at their rates (mavlink/streams.h). No
// DDS, no sockets: bytes in, bytes out through the callbacks, time [s] as an argument.
//
// Ids: system id = the vehicle id, component 1 (MAV_COMP_ID_AUTOPILOT1). A message addressed to
// another system (target_system neither this one nor 0, broadcast) is ignored, unanswered, as
// ArduPilot ignores it. The ground station is the system `gcs_sysid` (ArduSub's SYSID_MYGCS,
// 255 by default): its HEARTBEAT is what the GCS failsafe watches.
//
// SYS_STATUS carries the link's drop counts (common.xml leaves errors_count1..4 to the
// autopilot): errors_comm = every frame or datagram dropped, errors_count1 = bad checksums,
// errors_count2 = bad lengths and oversized datagrams, errors_count3 = unknown message ids,
// errors_count4 = garbage bytes between frames (each saturating at 65535).
#pragma once

#include <cstdint>
#include <functional>
#include <vector>

#include "command/steering_request.h"
#include "mavlink/frame.h"
#include "mavlink/parameters.h"
#include "mavlink/pilot_link.h"
#include "mavlink/streams.h"
#include "mavlink/telemetry.h"

namespace rovsim::mavlink {

// What the controller flies, from rovsim/controller_status: the HEARTBEAT's custom_mode and armed
// flag say this, not what the link commanded (a refused or overridden mode, a controller that
// is not there or not commanding).
struct ControllerReport {
  bool pilot_active = false;            // under the pilot's input (ControllerStatus.pilot_active)
  PilotMode mode = PilotMode::kManual;  // pilot_mode
  bool armed = false;                   // pilot_armed
  std::uint32_t reference_mode = 3;     // custom_mode when not under the pilot (SUB_MODE)
  bool failsafe = false;                // the controller's stale-state failsafe: not commanding
};

struct VehicleLinkSettings {
  std::uint8_t sysid = 1;
  std::uint8_t compid = 1;
  std::uint8_t gcs_sysid = 255;
  StreamRates rates;
  TelemetrySettings telemetry;
  PilotLinkSettings pilot;
  Parameters parameters;  // their starting values (mavlink.yaml); live after PARAM_SET
  // [s] a controller report older than this is none: nothing flown (disarmed, custom_mode the
  // link's own)
  double controller_timeout_s = 1.0;
};

struct LinkCounters {
  ParseCounters parse;
  std::uint64_t oversized_datagrams = 0;  // longer than any frame could be: dropped whole
  std::uint64_t other_system = 0;         // addressed to another system: ignored
  std::uint64_t commands = 0;             // COMMAND_LONG answered
  std::uint64_t gcs_heartbeats = 0;
  std::uint64_t sent = 0;             // frames sent
  std::uint64_t gcs_failsafes = 0;    // GCS heartbeat lost for FS_GCS_TIMEOUT, while armed
  std::uint64_t pilot_failsafes = 0;  // MANUAL_CONTROL lost for FS_PILOT_TIMEOUT, while armed
};

class MavlinkVehicle {
 public:
  using Send = std::function<void(const std::uint8_t* data, std::size_t size)>;

  explicit MavlinkVehicle(const VehicleLinkSettings& settings);

  // One datagram from a peer; answers (COMMAND_ACK, a requested message) go to `reply`.
  // Returns how many good frames the bytes held.
  std::size_t receive(const std::uint8_t* data, std::size_t size, double now, const Send& reply);
  // A datagram the socket had to cut (larger than its buffer): counted, nothing read.
  void oversized_datagram() { ++counters_.oversized_datagrams; }
  // The streams due at `now`, from `snapshot`, to `broadcast` (every peer).
  void tick(double now, const VehicleSnapshot& snapshot, const Send& broadcast);

  const LinkCounters& counters() const { return counters_; }
  const StreamSchedule& streams() const { return streams_; }
  // [s] of the last HEARTBEAT from the ground station; < 0: none yet.
  double last_gcs_heartbeat() const { return last_gcs_heartbeat_; }
  PilotLink& pilot() { return pilot_; }
  const Parameters& parameters() const { return params_; }
  bool gcs_failsafe() const { return gcs_failsafe_; }
  bool pilot_failsafe() const { return pilot_failsafe_; }
  // What happened that a log should say (failsafes, parameters), since the last call.
  void take_events(std::vector<std::string>& out) {
    out.clear();
    out.swap(events_);
  }
  // The steering requests for the controller since the last call: a GUIDED waypoint, and the
  // pilot's input whenever it changed (each sample whole: command/pilot_input.h).
  void take_requests(std::vector<SteeringRequest>& out);
  // The controller's latest report (rovsim/controller_status), heard at `now`.
  void controller_report(const ControllerReport& report, double now) {
    report_ = report;
    report_time_ = now;
  }
  // What the HEARTBEAT says at `now`: the mode (SUB_MODE) and arming the controller flies; with
  // no report within controller_timeout_s, the link's own mode, disarmed.
  std::uint32_t reported_mode(double now) const;
  bool reported_armed(double now) const;
  bool controller_heard(double now) const {
    return report_time_ >= 0.0 && now - report_time_ <= settings_.controller_timeout_s;
  }
  // STATUSTEXT to every peer (severity: MAV_SEVERITY), e.g. a failsafe's.
  void status_text(std::uint8_t severity, const std::string& text, const Send& to);

 private:
  void handle(const Frame& frame, double now, const Send& reply);
  void handle_parameter(const Frame& frame, const Send& reply);
  void send_parameter(Param p, const Send& to);
  void apply_parameters();
  void check_failsafes(double now);
  void note(std::uint8_t severity, const std::string& text);  // STATUSTEXT and the log
  void handle_command(const CommandLong& c, double now, const Send& reply);
  void send_stream(Stream s, double now, const Send& to);
  template <typename M>
  void send(const M& message, const Send& to);
  bool for_us(std::uint8_t target_system);

  VehicleLinkSettings settings_;
  FrameParser parser_;
  StreamSchedule streams_;
  LinkCounters counters_;
  PilotLink pilot_;
  Parameters params_;
  bool gcs_failsafe_ = false;
  bool pilot_failsafe_ = false;
  std::array<double, 4> gain_params_{};  // JS_GAIN_DEFAULT, _MIN, _MAX, _STEPS last applied
  PilotFailsafe gcs_taken_ = PilotFailsafe::kNone;    // the GCS failsafe's action, while tripped
  PilotFailsafe input_taken_ = PilotFailsafe::kNone;  // the pilot-input failsafe's
  std::vector<std::string> events_;
  // pilot_.changes() last handed out; none at first, so that the first call hands the input
  // out: the vehicle boots disarmed in MANUAL, as ArduSub, and the controller hears it at once.
  std::uint64_t pilot_sent_ = ~std::uint64_t{0};
  std::vector<SteeringRequest> requests_;
  std::vector<std::pair<std::uint8_t, std::string>> texts_;  // STATUSTEXT due to every peer
  std::uint16_t text_id_ = 0;                                // of the last chunked STATUSTEXT
  VehicleSnapshot snapshot_;
  std::vector<Stream> due_;
  std::uint8_t seq_ = 0;
  double last_gcs_heartbeat_ = -1.0;
  ControllerReport report_;
  double report_time_ = -1.0;  // [s] of report_; < 0: none yet
};

}  // namespace rovsim::mavlink
