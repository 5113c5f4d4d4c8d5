// The vehicle's side of the link without sockets: bytes in, frames out, time as an argument.
#include <gtest/gtest.h>

#include <cmath>
#include <map>
#include <vector>

#include "mavlink/mavlink_vehicle.h"
#include "mavlink/telemetry.h"

namespace rovsim::mavlink {
namespace {

// Every frame a Send callback received, parsed back.
struct Capture {
  FrameParser parser;
  std::vector<Frame> frames;
  MavlinkVehicle::Send send() {
    return [this](const std::uint8_t* d, std::size_t n) {
      parser.parse(d, n, [this](const Frame& f) { frames.push_back(f); });
    };
  }
  int count(std::uint32_t id) const {
    int n = 0;
    for (const Frame& f : frames) n += f.header.msgid == id;
    return n;
  }
  const Frame* last(std::uint32_t id) const {
    for (auto it = frames.rbegin(); it != frames.rend(); ++it) {
      if (it->header.msgid == id) return &*it;
    }
    return nullptr;
  }
};

template <typename M>
std::vector<std::uint8_t> from_gcs(const M& m, std::uint8_t sysid = 255) {
  FrameBytes out;
  const std::size_t n = encode_frame(m, FrameHeader{0, sysid, 190, 0}, out);
  return std::vector<std::uint8_t>(out.begin(), out.begin() + static_cast<std::ptrdiff_t>(n));
}

VehicleLinkSettings settings() {
  VehicleLinkSettings s;
  s.sysid = 3;
  s.telemetry.max_forward_n.fill(51.4);
  s.telemetry.max_reverse_n.fill(39.9);
  return s;
}

VehicleSnapshot snapshot() {
  VehicleSnapshot s;
  s.valid = true;
  s.eta << 10.0, -5.0, 2.0, 0.1, -0.05, 1.0;
  s.nu << 0.5, 0.0, 0.1, 0.01, 0.02, 0.03;
  s.thruster_count = 2;
  s.thrust = {51.4, -19.95};
  return s;
}

// Runs the vehicle for `seconds` at 100 Hz.
void run(MavlinkVehicle& v, Capture& c, double from, double seconds) {
  for (double t = from; t < from + seconds - 1e-9; t += 0.01) v.tick(t, snapshot(), c.send());
}

// The result of the COMMAND_ACK that answers `cmd`, sent to `v` at `now`.
int ack_result(MavlinkVehicle& v, CommandLong cmd, double now) {
  Capture c;
  cmd.target_system = 3;
  const auto bytes = from_gcs(cmd);
  v.receive(bytes.data(), bytes.size(), now, c.send());
  const Frame* ack = c.last(CommandAck::kId);
  return ack == nullptr ? -1 : ack->decode<CommandAck>().result;
}

// HEARTBEAT says submarine, ArduPilot, custom mode MANUAL (19), from system 3 component 1.
TEST(MavlinkVehicleTest, HeartbeatIsAnArduSubsOne) {
  MavlinkVehicle v(settings());
  Capture c;
  v.tick(0.0, snapshot(), c.send());
  const Frame* f = c.last(Heartbeat::kId);
  ASSERT_NE(f, nullptr);
  EXPECT_EQ(f->header.sysid, 3);
  EXPECT_EQ(f->header.compid, 1);
  const Heartbeat h = f->decode<Heartbeat>();
  EXPECT_EQ(h.type, kMavTypeSubmarine);
  EXPECT_EQ(h.autopilot, kMavAutopilotArdupilotmega);
  EXPECT_EQ(h.custom_mode, 19u);
  EXPECT_EQ(h.base_mode, 81);  // a disarmed ArduSub's: custom, stabilize, manual input
  EXPECT_EQ(h.mavlink_version, 3);
}

// Over 10 s each stream sends rate × 10 messages (±1 for the ends).
TEST(MavlinkVehicleTest, StreamsGoAtTheirRates) {
  MavlinkVehicle v(settings());
  Capture c;
  run(v, c, 0.0, 10.0);
  const StreamRates rates;
  for (int i = 0; i < kStreamCount; ++i) {
    const auto s = static_cast<Stream>(i);
    SCOPED_TRACE(stream_key(s));
    EXPECT_NEAR(c.count(stream_message_id(s)), rates.hz[i] * 10.0, 1.0);
  }
}

// SET_MESSAGE_INTERVAL: 50 ms makes ATTITUDE 20 Hz, -1 stops it, 0 restores its default; each
// acknowledged. An unknown message id is denied.
TEST(MavlinkVehicleTest, SetMessageIntervalChangesARate) {
  MavlinkVehicle v(settings());
  Capture c;
  CommandLong cmd;
  cmd.command = kCmdSetMessageInterval;
  cmd.target_system = 3;
  cmd.param[0] = Attitude::kId;
  cmd.param[1] = 50000.0f;
  auto bytes = from_gcs(cmd);
  v.receive(bytes.data(), bytes.size(), 0.0, c.send());
  ASSERT_NE(c.last(CommandAck::kId), nullptr);
  EXPECT_EQ(c.last(CommandAck::kId)->decode<CommandAck>().result, kResultAccepted);
  EXPECT_EQ(c.last(CommandAck::kId)->decode<CommandAck>().command, kCmdSetMessageInterval);
  run(v, c, 0.0, 10.0);
  EXPECT_NEAR(c.count(Attitude::kId), 200, 1);

  cmd.param[1] = -1.0f;
  bytes = from_gcs(cmd);
  v.receive(bytes.data(), bytes.size(), 10.0, c.send());
  c.frames.clear();
  run(v, c, 10.0, 5.0);
  EXPECT_EQ(c.count(Attitude::kId), 0);

  cmd.param[1] = 0.0f;
  bytes = from_gcs(cmd);
  v.receive(bytes.data(), bytes.size(), 15.0, c.send());
  c.frames.clear();
  run(v, c, 15.0, 5.0);
  EXPECT_NEAR(c.count(Attitude::kId), 50, 1);  // the default, 10 Hz

  cmd.param[0] = 9999.0f;
  bytes = from_gcs(cmd);
  v.receive(bytes.data(), bytes.size(), 20.0, c.send());
  EXPECT_EQ(c.last(CommandAck::kId)->decode<CommandAck>().result, kResultDenied);
}

// REQUEST_MESSAGE sends the message once, after its acknowledgement.
TEST(MavlinkVehicleTest, RequestMessageSendsItOnce) {
  MavlinkVehicle v(settings());
  Capture c;
  v.tick(0.0, snapshot(), c.send());
  c.frames.clear();
  CommandLong cmd;
  cmd.command = kCmdRequestMessage;
  cmd.param[0] = ScaledPressure2::kId;
  const auto bytes = from_gcs(cmd);
  v.receive(bytes.data(), bytes.size(), 0.001, c.send());
  ASSERT_EQ(c.frames.size(), 2u);
  EXPECT_EQ(c.frames[0].header.msgid, CommandAck::kId);
  EXPECT_EQ(c.frames[1].header.msgid, ScaledPressure2::kId);
}

// REQUEST_DATA_STREAM sets a whole group (POSITION: GLOBAL_POSITION_INT and LOCAL_POSITION_NED);
// start_stop 0 stops it.
TEST(MavlinkVehicleTest, RequestDataStreamSetsAGroup) {
  MavlinkVehicle v(settings());
  Capture c;
  RequestDataStream r;
  r.target_system = 3;
  r.req_stream_id = kStreamPosition;
  r.req_message_rate = 8;
  r.start_stop = 1;
  auto bytes = from_gcs(r);
  v.receive(bytes.data(), bytes.size(), 0.0, c.send());
  run(v, c, 0.0, 5.0);
  EXPECT_NEAR(c.count(GlobalPositionInt::kId), 40, 1);
  EXPECT_NEAR(c.count(LocalPositionNed::kId), 40, 1);
  r.start_stop = 0;
  bytes = from_gcs(r);
  v.receive(bytes.data(), bytes.size(), 5.0, c.send());
  c.frames.clear();
  run(v, c, 5.0, 5.0);
  EXPECT_EQ(c.count(GlobalPositionInt::kId), 0);
  EXPECT_GT(c.count(Attitude::kId), 0);  // other groups untouched
}

// A command for another system is ignored, unanswered, and counted; system 0 is everyone.
TEST(MavlinkVehicleTest, IgnoresCommandsForOtherSystems) {
  MavlinkVehicle v(settings());
  Capture c;
  CommandLong cmd;
  cmd.command = kCmdRequestMessage;
  cmd.target_system = 4;
  cmd.param[0] = Attitude::kId;
  auto bytes = from_gcs(cmd);
  v.receive(bytes.data(), bytes.size(), 0.0, c.send());
  EXPECT_TRUE(c.frames.empty());
  EXPECT_EQ(v.counters().other_system, 1u);
  cmd.target_system = 0;
  bytes = from_gcs(cmd);
  v.receive(bytes.data(), bytes.size(), 0.0, c.send());
  EXPECT_EQ(c.count(CommandAck::kId), 1);
}

// The ground station's heartbeat (system 255) is noted; another system's is not.
TEST(MavlinkVehicleTest, NotesTheGroundStationsHeartbeat) {
  MavlinkVehicle v(settings());
  Capture c;
  Heartbeat h;
  h.type = kMavTypeGcs;
  auto bytes = from_gcs(h, 42);
  v.receive(bytes.data(), bytes.size(), 1.0, c.send());
  EXPECT_LT(v.last_gcs_heartbeat(), 0.0);
  bytes = from_gcs(h);
  v.receive(bytes.data(), bytes.size(), 2.0, c.send());
  EXPECT_EQ(v.last_gcs_heartbeat(), 2.0);
}

// Bad frames are counted, and SYS_STATUS reports the counts.
TEST(MavlinkVehicleTest, SysStatusCountsDrops) {
  MavlinkVehicle v(settings());
  Capture c;
  Heartbeat h;
  auto bytes = from_gcs(h);
  bytes[12] ^= 0xFF;  // a payload byte: bad checksum
  v.receive(bytes.data(), bytes.size(), 0.0, c.send());
  const std::uint8_t garbage[5] = {1, 2, 3, 4, 5};
  v.receive(garbage, sizeof(garbage), 0.0, c.send());
  v.oversized_datagram();
  v.tick(0.0, snapshot(), c.send());
  const SysStatus s = c.last(SysStatus::kId)->decode<SysStatus>();
  EXPECT_EQ(s.errors_count[0], 1);  // bad checksum
  EXPECT_EQ(s.errors_count[1], 1);  // oversized
  // Garbage: the 5 bytes, and the bad frame's bytes after its magic (the parser resyncs byte by
  // byte after a bad checksum, as the reference parser does).
  const std::size_t garbage_bytes = 5 + bytes.size() - 1;
  EXPECT_EQ(s.errors_count[3], garbage_bytes);
  EXPECT_EQ(s.errors_comm, 1 + 1 + garbage_bytes);
}

// Depth as pressure: 2 m of sea water is 1025 · 9.80665 · 2 / 100 = 201.04 hPa over the
// atmosphere, and back.
TEST(MavlinkTelemetryTest, DepthAsPressureAndBack) {
  TelemetrySettings t;
  const ScaledPressure2 p = scaled_pressure2(snapshot(), t, 0);
  EXPECT_NEAR(p.press_abs, 1013.25 + 201.04, 0.01);
  EXPECT_NEAR(depth_of_pressure(p.press_abs, t), 2.0, 1e-4);
}

// PWM: 1500 µs at zero, 1900 at the forward limit, 1300 at half the reverse one.
TEST(MavlinkTelemetryTest, PwmIsLinearToEachLimit) {
  EXPECT_EQ(pwm_of_thrust(0.0, 51.4, 39.9), 1500);
  EXPECT_EQ(pwm_of_thrust(51.4, 51.4, 39.9), 1900);
  EXPECT_EQ(pwm_of_thrust(-19.95, 51.4, 39.9), 1300);
  EXPECT_EQ(pwm_of_thrust(500.0, 51.4, 39.9), 1900);
}

// lat/lon: 10 m north is 10 / 6378137 rad = 8.983e-5° = 898 degE7 more latitude; alt = −depth.
TEST(MavlinkTelemetryTest, GlobalPositionAboutTheOrigin) {
  TelemetrySettings t;
  t.origin_latitude_deg = -35.363261;
  t.origin_longitude_deg = 149.165230;
  const GlobalPositionInt g = global_position(snapshot(), t, 0);
  EXPECT_NEAR(g.lat, -353632610 + 898, 1);
  EXPECT_NEAR(g.lon,
              1491652300 - 5.0 / (6378137.0 * std::cos(-35.363261 * M_PI / 180)) * 180 / M_PI * 1e7,
              1);
  EXPECT_EQ(g.alt, -2000);
  EXPECT_EQ(g.hdg, 5730);  // 1 rad = 57.296°
}

// Arm takes 1 and disarm 0, as ArduPilot; 0.7, NaN or -3 are no request it knows (unsupported,
// the vehicle stays disarmed), and a NaN, negative or fractional mode is denied, not cast.
TEST(MavlinkVehicleTest, CommandParametersAreWholeValuesOrRefused) {
  MavlinkVehicle v(settings());
  CommandLong arm;
  arm.command = kCmdComponentArmDisarm;
  for (const float p : {0.7f, std::nanf(""), -3.0f}) {
    arm.param[0] = p;
    EXPECT_EQ(ack_result(v, arm, 0.0), kResultUnsupported) << p;
  }
  EXPECT_FALSE(v.reported_armed(0.0));
  CommandLong mode;
  mode.command = kCmdDoSetMode;
  mode.param[0] = kModeFlagCustomModeEnabled;
  for (const float p : {std::nanf(""), -1.0f, 2.5f, 1e20f}) {
    mode.param[1] = p;
    EXPECT_EQ(ack_result(v, mode, 0.0), kResultDenied) << p;
  }
  mode.param[0] = std::nanf("");
  mode.param[1] = 2.0f;
  EXPECT_EQ(ack_result(v, mode, 0.0), kResultDenied);
}

// A chunked STATUSTEXT of a whole number of chunks ends with an empty chunk, so that a receiver
// that ends the text at its NUL does: 100 characters go out as 50, 50 and 0 under one id.
TEST(MavlinkVehicleTest, AChunkedTextOfWholeChunksEndsWithAnEmptyOne) {
  MavlinkVehicle v(settings());
  Capture c;
  v.status_text(kSeverityInfo, std::string(100, 'x'), c.send());
  ASSERT_EQ(c.count(StatusText::kId), 3);
  std::vector<StatusText> chunks;
  for (const Frame& f : c.frames) {
    if (f.header.msgid == StatusText::kId) chunks.push_back(f.decode<StatusText>());
  }
  EXPECT_EQ(chunks[0].text.size(), 50u);
  EXPECT_EQ(chunks[1].text.size(), 50u);
  EXPECT_TRUE(chunks[2].text.empty());
  EXPECT_EQ(chunks[2].chunk_seq, 2);
  EXPECT_NE(chunks[0].id, 0);
  EXPECT_EQ(chunks[2].id, chunks[0].id);
  c.frames.clear();
  v.status_text(kSeverityInfo, std::string(60, 'y'), c.send());
  EXPECT_EQ(c.count(StatusText::kId), 2);  // 50 and 10: the short one ends it
}

}  // namespace
}  // namespace rovsim::mavlink
