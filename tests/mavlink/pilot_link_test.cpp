// The pilot's side of the link without sockets: arming, modes, sticks, GUIDED targets.
#include <gtest/gtest.h>

#include <set>

#include "mavlink/ardusub.h"
#include "mavlink/mavlink_vehicle.h"
#include "mavlink/pilot_link.h"

namespace rovsim::mavlink {
namespace {

template <typename M>
std::vector<std::uint8_t> frame(const M& m, std::uint8_t sysid = 255) {
  FrameBytes out;
  const std::size_t n = encode_frame(m, FrameHeader{0, sysid, 190, 0}, out);
  return std::vector<std::uint8_t>(out.begin(), out.begin() + static_cast<std::ptrdiff_t>(n));
}

struct Capture {
  FrameParser parser;
  std::vector<Frame> frames;
  MavlinkVehicle::Send send() {
    return [this](const std::uint8_t* d, std::size_t n) {
      parser.parse(d, n, [this](const Frame& f) { frames.push_back(f); });
    };
  }
  const Frame* last(std::uint32_t id) const {
    for (auto it = frames.rbegin(); it != frames.rend(); ++it) {
      if (it->header.msgid == id) return &*it;
    }
    return nullptr;
  }
};

CommandLong command(std::uint16_t id, float p1, float p2 = 0) {
  CommandLong c;
  c.command = id;
  c.target_system = 1;
  c.param[0] = p1;
  c.param[1] = p2;
  return c;
}

// Arm, then ALT_HOLD: acknowledged, the heartbeat says armed (209) and custom_mode 2, and the
// controller gets one pilot sample with both.
TEST(PilotLinkTest, ArmAndModeReachTheHeartbeatAndTheController) {
  MavlinkVehicle v(VehicleLinkSettings{});
  Capture c;
  auto bytes = frame(command(kCmdComponentArmDisarm, 1));
  v.receive(bytes.data(), bytes.size(), 0.0, c.send());
  EXPECT_EQ(c.last(CommandAck::kId)->decode<CommandAck>().result, kResultAccepted);
  bytes = frame(command(kCmdDoSetMode, 1, kSubAltHold));
  v.receive(bytes.data(), bytes.size(), 0.0, c.send());
  EXPECT_EQ(c.last(CommandAck::kId)->decode<CommandAck>().result, kResultAccepted);
  // No controller heard yet: nothing is flown, so the heartbeat says disarmed (81), and, armed
  // with nobody to fly it, CRITICAL.
  v.tick(0.0, VehicleSnapshot{}, c.send());
  Heartbeat h = c.last(Heartbeat::kId)->decode<Heartbeat>();
  EXPECT_EQ(h.base_mode, 81);
  EXPECT_EQ(h.system_status, kStateCritical);
  // The controller says it flies ALT_HOLD armed: the heartbeat says so.
  ControllerReport flown;
  flown.pilot_active = true;
  flown.mode = PilotMode::kAltHold;
  flown.armed = true;
  v.controller_report(flown, 0.5);
  v.tick(1.0, VehicleSnapshot{}, c.send());
  h = c.last(Heartbeat::kId)->decode<Heartbeat>();
  EXPECT_EQ(h.base_mode, 209);
  EXPECT_EQ(h.custom_mode, kSubAltHold);
  EXPECT_EQ(h.system_status, kStateActive);
  std::vector<SteeringRequest> requests;
  v.take_requests(requests);
  ASSERT_EQ(requests.size(), 1u);
  EXPECT_EQ(requests[0].kind, SteeringKind::kPilot);
  EXPECT_EQ(requests[0].pilot.mode, PilotMode::kAltHold);
  EXPECT_TRUE(requests[0].pilot.armed);
  v.take_requests(requests);
  EXPECT_TRUE(requests.empty());  // nothing changed since
  ASSERT_NE(c.last(StatusText::kId), nullptr);
  EXPECT_EQ(c.last(StatusText::kId)->decode<StatusText>().text, "Arming motors");
}

// The heartbeat's mode and armed flag are the controller's report, not the link's command: a
// mode the controller refused (it flies STABILIZE), a controller not under the pilot (a hold
// from rov_inject: POSHOLD, armed since it drives the thrusters), its stale-state failsafe
// (disarmed, CRITICAL), and a report older than controller_timeout_s (disarmed).
TEST(PilotLinkTest, HeartbeatSaysWhatTheControllerFlies) {
  VehicleLinkSettings s;
  s.rates.hz[static_cast<int>(Stream::kHeartbeat)] = 100.0;
  MavlinkVehicle v(s);
  Capture c;
  auto bytes = frame(command(kCmdComponentArmDisarm, 1));
  v.receive(bytes.data(), bytes.size(), 0.0, c.send());
  bytes = frame(command(kCmdDoSetMode, 1, kSubAltHold));
  v.receive(bytes.data(), bytes.size(), 0.0, c.send());
  const auto beat = [&](const ControllerReport& r, double at, double now) {
    v.controller_report(r, at);
    v.tick(now, VehicleSnapshot{}, c.send());
    return c.last(Heartbeat::kId)->decode<Heartbeat>();
  };
  ControllerReport r;
  r.pilot_active = true;
  r.mode = PilotMode::kStabilize;
  r.armed = true;
  Heartbeat h = beat(r, 0.0, 0.0);
  EXPECT_EQ(h.custom_mode, kSubStabilize);  // not ALT_HOLD, which the link asked for
  EXPECT_EQ(h.base_mode, 209);
  r.armed = false;
  EXPECT_EQ(beat(r, 0.1, 0.1).base_mode, 81);
  r.pilot_active = false;
  r.reference_mode = kSubPosHold;
  h = beat(r, 0.2, 0.2);
  EXPECT_EQ(h.custom_mode, kSubPosHold);
  EXPECT_EQ(h.base_mode, 209);
  r.failsafe = true;
  h = beat(r, 0.3, 0.3);
  EXPECT_EQ(h.base_mode, 81);
  EXPECT_EQ(h.system_status, kStateCritical);
  r.failsafe = false;
  EXPECT_EQ(beat(r, 0.4, 0.4).base_mode, 209);
  v.tick(1.41, VehicleSnapshot{}, c.send());  // 1.01 s after the last report: none
  h = c.last(Heartbeat::kId)->decode<Heartbeat>();
  EXPECT_EQ(h.base_mode, 81);
  EXPECT_EQ(h.custom_mode, kSubAltHold);  // the link's own, nothing flown
  EXPECT_EQ(h.system_status, kStateCritical);
}

// ACRO is not flown; ALT_HOLD on a vehicle without pitch is refused with the reason; SET_MODE is
// acknowledged with command = 11, as ArduPilot does.
TEST(PilotLinkTest, RefusesModesItCannotFly) {
  VehicleLinkSettings s;
  s.pilot.controlled = {true, true, true, true, false, true};
  MavlinkVehicle v(s);
  Capture c;
  auto bytes = frame(command(kCmdDoSetMode, 1, kSubAcro));
  v.receive(bytes.data(), bytes.size(), 0.0, c.send());
  EXPECT_EQ(c.last(CommandAck::kId)->decode<CommandAck>().result, kResultDenied);
  v.tick(0.0, VehicleSnapshot{}, c.send());
  ASSERT_NE(c.last(StatusText::kId), nullptr);
  EXPECT_EQ(c.last(StatusText::kId)->decode<StatusText>().text, "Mode ACRO (1) not available");
  c.frames.clear();
  SetMode m;
  m.target_system = 1;
  m.base_mode = kModeFlagCustomModeEnabled;
  m.custom_mode = kSubAltHold;
  bytes = frame(m);
  v.receive(bytes.data(), bytes.size(), 0.0, c.send());
  const CommandAck ack = c.last(CommandAck::kId)->decode<CommandAck>();
  EXPECT_EQ(ack.command, SetMode::kId);
  EXPECT_EQ(ack.result, kResultDenied);
  v.tick(1.0, VehicleSnapshot{}, c.send());
  // The reason in two chunks of one id (STATUSTEXT's 50 characters).
  std::string text;
  std::uint16_t id = 0;
  for (const Frame& f : c.frames) {
    if (f.header.msgid != StatusText::kId) continue;
    const StatusText t = f.decode<StatusText>();
    text += t.text;
    id = t.id;
  }
  EXPECT_EQ(text, "Mode change refused: alt_hold needs pitch, which this vehicle does not control");
  EXPECT_NE(id, 0);
  EXPECT_EQ(v.pilot().input().mode, PilotMode::kManual);
}

// MANUAL_CONTROL in ArduSub's convention: z 500 is neutral, 1000 full up; the dead zone (0.05)
// and the gain (0.5) applied: x 500 → 0.5 × (0.5 − 0.05) / 0.95. Only system 255's count, and
// only armed.
TEST(PilotLinkTest, ManualControlBecomesSticks) {
  PilotLinkSettings s;
  PilotLink p(s);
  ManualControl m;
  m.x = 500;
  m.z = 1000;
  m.r = -1000;
  std::vector<std::pair<std::uint8_t, std::string>> texts;
  EXPECT_TRUE(p.manual_control(m, 255, 1.0, texts));
  EXPECT_EQ(p.input().sticks[0], 0.0);  // disarmed: neutral
  std::string text;
  p.arm(true, text);
  EXPECT_FALSE(p.manual_control(m, 42, 2.0, texts));
  EXPECT_EQ(p.last_manual_control(), 1.0);
  EXPECT_TRUE(p.manual_control(m, 255, 3.0, texts));
  EXPECT_NEAR(p.input().sticks[0], 0.5 * 0.45 / 0.95, 1e-12);
  EXPECT_NEAR(p.input().sticks[1], 0.0, 1e-12);
  EXPECT_NEAR(p.input().sticks[2], 0.5, 1e-12);
  EXPECT_NEAR(p.input().sticks[3], -0.5, 1e-12);
  m.z = 500;
  m.x = 30;  // inside the dead zone
  p.manual_control(m, 255, 4.0, texts);
  EXPECT_EQ(p.input().sticks[0], 0.0);
  EXPECT_EQ(p.input().sticks[2], 0.0);
  EXPECT_TRUE(texts.empty());  // no buttons
}

// GUIDED takes a local NED position target as a waypoint (the type mask's ignored fields from
// the vehicle's pose); outside GUIDED it is ignored.
TEST(PilotLinkTest, GuidedTargetsBecomeWaypoints) {
  PilotLink p(PilotLinkSettings{});
  SetPositionTarget t;
  t.coordinate_frame = kFrameLocalNed;
  t.x = 4.0;
  t.y = -2.0;
  t.z = 3.0;
  t.type_mask = kIgnoreYaw;
  const Vector6d eta = (Vector6d() << 1, 1, 1, 0, 0, 0.5).finished();
  EXPECT_FALSE(p.position_target(t, eta).has_value());
  std::string text;
  p.set_mode(kSubGuided, text);
  const auto w = p.position_target(t, eta);
  ASSERT_TRUE(w.has_value());
  EXPECT_EQ((*w)[0], 4.0);
  EXPECT_EQ((*w)[1], -2.0);
  EXPECT_EQ((*w)[2], 3.0);
  EXPECT_EQ((*w)[3], 0.5);
}

// PARAM_REQUEST_LIST: every parameter once, with its index and the count; PARAM_SET within the
// range changes it (echoed), outside it does not.
TEST(PilotLinkTest, ParameterProtocol) {
  MavlinkVehicle v(VehicleLinkSettings{});
  Capture c;
  ParamRequestList list;
  list.target_system = 1;
  auto bytes = frame(list);
  v.receive(bytes.data(), bytes.size(), 0.0, c.send());
  std::set<int> indices;
  for (const Frame& f : c.frames) {
    const ParamValue pv = f.decode<ParamValue>();
    EXPECT_EQ(pv.param_count, kParamCount);
    indices.insert(pv.param_index);
  }
  EXPECT_EQ(indices.size(), static_cast<std::size_t>(kParamCount));
  ParamSet set;
  set.target_system = 1;
  set.param_id = "FS_GCS_ENABLE";
  set.param_value = 2.0f;
  bytes = frame(set);
  v.receive(bytes.data(), bytes.size(), 0.0, c.send());
  EXPECT_EQ(c.last(ParamValue::kId)->decode<ParamValue>().param_value, 2.0f);
  set.param_value = 7.0f;
  bytes = frame(set);
  v.receive(bytes.data(), bytes.size(), 0.0, c.send());
  EXPECT_EQ(c.last(ParamValue::kId)->decode<ParamValue>().param_value, 2.0f);
  EXPECT_EQ(v.parameters().get(Param::kFsGcsEnable), 2.0);
}

// A button acts on its press only: held over frames it acts once, released and pressed again it
// acts again. While a shift button (5) is held the others give their shift functions.
TEST(JoystickButtonsTest, EdgeTriggeredWithShift) {
  const ButtonMap map = ButtonMap::ardusub_defaults();
  JoystickButtons b;
  using Pressed = std::vector<std::uint8_t>;
  EXPECT_EQ(b.press(1u << 6, map), Pressed{kBtnArm});
  EXPECT_EQ(b.press(1u << 6, map), Pressed{});                             // held
  EXPECT_EQ(b.press(1u << 6 | 1u << 2, map), Pressed{kBtnModeDepthHold});  // 2 added
  EXPECT_EQ(b.press(0, map), Pressed{});
  EXPECT_EQ(b.press(1u << 6, map), Pressed{kBtnArm});
  EXPECT_EQ(b.press(1u << 5 | 1u << 11, map), Pressed{kBtnTrimPitchDec});
  EXPECT_EQ(b.press(1u << 5 | 1u << 11, map), Pressed{});  // both held: no new press
  EXPECT_EQ(b.press(1u << 11, map), Pressed{});  // shift let go, 11 still held: no new press
  EXPECT_EQ(b.press(1u << 5, map), Pressed{});   // shift alone does nothing
  EXPECT_EQ(b.press(1u << 11, map), Pressed{kBtnGainInc});  // 11 pressed again, unshifted
  EXPECT_EQ(b.press(0, map), Pressed{});
  EXPECT_EQ(b.press(1u << 11 | 1u << 12, map), (Pressed{kBtnGainInc, kBtnGainDec}));
}

// ArduSub's default buttons from MANUAL_CONTROL: 6 arms (disarmed, which takes no sticks), 2
// depth hold, 11 steps the gain (0.5 → 0.75, "Gain is 75%"; the sticks scale with it), 4
// disarms; each once however long it is held. A button remapped by PARAM_SET acts as its new
// function; a mode button for a mode not flown says why.
TEST(PilotLinkTest, ButtonsActOnTheirPress) {
  MavlinkVehicle v(VehicleLinkSettings{});
  Capture c;
  ManualControl m;
  m.target = 1;
  m.z = 500;
  std::vector<std::string> texts;
  const auto send = [&](std::uint16_t buttons, double t) {
    m.buttons = buttons;
    const auto bytes = frame(m);
    c.frames.clear();
    v.receive(bytes.data(), bytes.size(), t, c.send());
    v.tick(t, VehicleSnapshot{}, c.send());
    for (const Frame& f : c.frames) {
      if (f.header.msgid == StatusText::kId) texts.push_back(f.decode<StatusText>().text);
    }
  };
  send(1u << 6, 0.0);
  EXPECT_TRUE(v.pilot().armed());
  send(1u << 6, 0.05);
  send(0, 0.1);
  EXPECT_EQ(texts, std::vector<std::string>{"Arming motors"});
  send(1u << 2, 0.15);
  EXPECT_EQ(v.pilot().input().mode, PilotMode::kAltHold);
  texts.clear();
  send(1u << 11, 0.2);
  send(1u << 11, 0.25);
  EXPECT_EQ(texts, std::vector<std::string>{"Gain is 75%"});
  EXPECT_DOUBLE_EQ(v.pilot().gain(), 0.75);
  m.x = 1000;
  send(0, 0.3);
  EXPECT_DOUBLE_EQ(v.pilot().input().sticks[0], 0.75);  // full stick × the stepped gain
  m.x = 0;
  send(1u << 4, 0.35);
  EXPECT_FALSE(v.pilot().armed());
  ParamSet set;
  set.target_system = 1;
  set.param_id = "BTN0_FUNCTION";
  set.param_value = kBtnModeAcro;
  auto bytes = frame(set);
  v.receive(bytes.data(), bytes.size(), 0.4, c.send());
  EXPECT_EQ(v.parameters().get(button_param(0, false)), kBtnModeAcro);
  texts.clear();
  send(1u << 0, 0.45);
  EXPECT_EQ(texts, std::vector<std::string>{"Mode ACRO (1) not available"});
  EXPECT_EQ(v.pilot().input().mode, PilotMode::kAltHold);
  // Another parameter set leaves the stepped gain; a new JS_GAIN_DEFAULT starts it over.
  EXPECT_DOUBLE_EQ(v.pilot().gain(), 0.75);
  set.param_id = "JS_GAIN_DEFAULT";
  set.param_value = 0.4f;
  bytes = frame(set);
  v.receive(bytes.data(), bytes.size(), 0.5, c.send());
  EXPECT_NEAR(v.pilot().gain(), 0.4, 1e-6);
  // Camera, lights and trims have nothing to act on: counted.
  send(1u << 7 | 1u << 13, 0.55);
  EXPECT_EQ(v.pilot().unsimulated_presses(), 2u);
}

// The buttons' parameters under ArduSub's names and defaults: BTN1_FUNCTION 5 (mode manual),
// BTN5_FUNCTION 1 (shift), BTN9_SFUNCTION 27 (mount pan left), JS_GAIN_STEPS 4.
TEST(PilotLinkTest, ButtonParameters) {
  EXPECT_EQ(param_by_name("BTN1_FUNCTION"), button_param(1, false));
  EXPECT_EQ(param_by_name("BTN15_SFUNCTION"), button_param(15, true));
  const Parameters p;
  EXPECT_EQ(p.get(*param_by_name("BTN1_FUNCTION")), 5.0);
  EXPECT_EQ(p.get(*param_by_name("BTN5_FUNCTION")), 1.0);
  EXPECT_EQ(p.get(*param_by_name("BTN9_SFUNCTION")), 27.0);
  EXPECT_EQ(p.get(Param::kJsGainSteps), 4.0);
  EXPECT_EQ(std::string(param_spec(Param::kJsGainMin).name), "JS_GAIN_MIN");
  EXPECT_EQ(kParamCount, 46);
}

// FS_GCS_ENABLE 2 (disarm): armed, the ground station's heartbeat heard at 0 s, none after:
// nothing at 5 s (FS_GCS_TIMEOUT), disarmed just after, with a STATUSTEXT; the pilot-input
// failsafe puts the sticks to neutral after FS_PILOT_TIMEOUT (3 s).
TEST(PilotLinkTest, Failsafes) {
  VehicleLinkSettings s;
  s.parameters.set(Param::kFsGcsEnable, 2);
  MavlinkVehicle v(s);
  Capture c;
  auto bytes = frame(command(kCmdComponentArmDisarm, 1));
  v.receive(bytes.data(), bytes.size(), 0.0, c.send());
  ManualControl m;
  m.target = 1;
  m.x = 800;
  m.z = 500;
  bytes = frame(m);
  v.receive(bytes.data(), bytes.size(), 0.0, c.send());  // a stick sample is a heartbeat too
  EXPECT_GT(v.pilot().input().sticks[0], 0.0);
  v.tick(2.9, VehicleSnapshot{}, c.send());
  EXPECT_FALSE(v.pilot_failsafe());
  v.tick(3.01, VehicleSnapshot{}, c.send());
  EXPECT_TRUE(v.pilot_failsafe());
  EXPECT_EQ(v.pilot().input().sticks[0], 0.0);
  EXPECT_TRUE(v.pilot().armed());  // FS_PILOT_INPUT 1: warn and neutral only
  // Each failsafe rides in the pilot's sample, for the controller to echo to the monitor.
  std::vector<SteeringRequest> requests;
  v.take_requests(requests);
  ASSERT_EQ(requests.size(), 1u);
  EXPECT_EQ(requests[0].pilot.input_failsafe, PilotFailsafe::kNeutral);
  EXPECT_EQ(requests[0].pilot.gcs_failsafe, PilotFailsafe::kNone);
  v.tick(5.0, VehicleSnapshot{}, c.send());
  EXPECT_TRUE(v.pilot().armed());
  v.tick(5.01, VehicleSnapshot{}, c.send());
  EXPECT_TRUE(v.gcs_failsafe());
  EXPECT_FALSE(v.pilot().armed());
  EXPECT_EQ(c.last(StatusText::kId)->decode<StatusText>().text,
            "Lost GCS heartbeat for 5.0 s: failsafe, disarmed");
  EXPECT_EQ(v.counters().gcs_failsafes, 1u);
  v.take_requests(requests);
  ASSERT_EQ(requests.size(), 1u);
  EXPECT_EQ(requests[0].pilot.gcs_failsafe, PilotFailsafe::kDisarm);
  EXPECT_FALSE(requests[0].pilot.armed);
  // The heartbeat again: the failsafe clears, and the sample says so.
  Heartbeat beat;
  bytes = frame(beat);
  v.receive(bytes.data(), bytes.size(), 6.0, c.send());
  v.tick(6.0, VehicleSnapshot{}, c.send());
  EXPECT_FALSE(v.gcs_failsafe());
  v.take_requests(requests);
  ASSERT_EQ(requests.size(), 1u);
  EXPECT_EQ(requests[0].pilot.gcs_failsafe, PilotFailsafe::kNone);
}

// FS_GCS_ENABLE 3 (depth hold) on a vehicle without pitch, which cannot fly alt_hold: disarmed,
// as ArduSub's failsafe_gcs_check disarms when it cannot enter the mode.
TEST(PilotLinkTest, GcsFailsafeDisarmsWhenItsModeIsRefused) {
  VehicleLinkSettings s;
  s.pilot.controlled = {true, true, true, true, false, true};
  s.parameters.set(Param::kFsGcsEnable, 3);
  s.parameters.set(Param::kFsPilotInput, 0);
  MavlinkVehicle v(s);
  Capture c;
  Heartbeat beat;
  auto bytes = frame(beat);
  v.receive(bytes.data(), bytes.size(), 0.0, c.send());
  bytes = frame(command(kCmdComponentArmDisarm, 1));
  v.receive(bytes.data(), bytes.size(), 0.0, c.send());
  v.tick(5.01, VehicleSnapshot{}, c.send());
  EXPECT_TRUE(v.gcs_failsafe());
  EXPECT_FALSE(v.pilot().armed());
  EXPECT_EQ(v.pilot().input().mode, PilotMode::kManual);
  EXPECT_EQ(v.pilot().input().gcs_failsafe, PilotFailsafe::kDisarm);
  std::string text;
  for (const Frame& f : c.frames) {
    if (f.header.msgid == StatusText::kId) text += f.decode<StatusText>().text;
  }
  EXPECT_NE(text.find("Lost GCS heartbeat for 5.0 s: failsafe, Mode change refused: alt_hold needs "
                      "pitch"),
            std::string::npos)
      << text;
  EXPECT_NE(text.find("; disarmed"), std::string::npos) << text;
}

}  // namespace
}  // namespace rovsim::mavlink
