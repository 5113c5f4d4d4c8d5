#include "monitor/console_view.h"

#include <sstream>
#include <string>

#include <gtest/gtest.h>

namespace rovsim {
namespace {

// The first line of `text` that contains `needle` ("" if none).
std::string line_with(const std::string& text, const std::string& needle) {
  std::istringstream in(text);
  std::string line;
  while (std::getline(in, line)) {
    if (line.find(needle) != std::string::npos) return line;
  }
  return "";
}

TopicActivity topic(const std::string& name, double age_s, double stale_after_s = 1.0) {
  TopicActivity t;
  t.name = name;
  t.samples = age_s < 0.0 ? 0 : 100;
  t.rate_hz = age_s < 0.0 ? 0.0 : 200.0;
  t.age_s = age_s;
  t.stale_after_s = stale_after_s;
  return t;
}

// Thruster 2 at its 5000 N limit and saturated, 3 failed, 4 at 60 %, the rest healthy.
MonitorSnapshot faulty_thrusters() {
  MonitorSnapshot s;
  s.set_thruster_limits(ThrustVector::Constant(8, 5000.0), ThrustVector::Constant(8, 5000.0));
  s.running = true;
  s.thrust << 1200.0, 5000.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0;
  s.saturated[1] = true;
  s.thruster_efficiency[2] = 0.0;
  s.thruster_efficiency[3] = 0.6;
  return s;
}

// A topic silent for longer than its stale_after_s, or never heard, is marked STALE; a fresh
// one and a command topic that never spoke are not.
TEST(ConsoleViewTest, StaleTopicIsMarked) {
  MonitorSnapshot s;
  s.topics = {topic("rovsim/state", 0.01), topic("rovsim/disturbance", 2.5),
              topic("rovsim/wrench_cmd", -1.0), topic("rovsim/disturbance_cmd", -1.0, 0.0)};
  const std::string text = render_dashboard(s, false);
  EXPECT_EQ(line_with(text, "rovsim/state").find("STALE"), std::string::npos) << text;
  EXPECT_NE(line_with(text, "rovsim/disturbance ").find("STALE"), std::string::npos) << text;
  EXPECT_NE(line_with(text, "rovsim/disturbance ").find("2.50"), std::string::npos) << text;
  EXPECT_NE(line_with(text, "rovsim/wrench_cmd").find("never"), std::string::npos) << text;
  EXPECT_NE(line_with(text, "rovsim/wrench_cmd").find("STALE"), std::string::npos) << text;
  EXPECT_NE(line_with(text, "rovsim/disturbance_cmd").find("never"), std::string::npos) << text;
  EXPECT_EQ(line_with(text, "rovsim/disturbance_cmd").find("STALE"), std::string::npos) << text;
}

// The seabed line (issue 29): absent without rovsim/seabed_contact, `clear` with the altitude
// while off the bottom, `ON BOTTOM` with the points and the force on it; the plain line too.
TEST(ConsoleViewTest, SeabedLineShowsOnBottom) {
  MonitorSnapshot s;
  EXPECT_EQ(render_dashboard(s, false).find("seabed"), std::string::npos);
  s.seabed.known = true;
  s.seabed.altitude_m = 2.03;
  s.seabed.seabed_depth_m = 12.5;
  EXPECT_NE(line_with(render_dashboard(s, false), "seabed").find("clear"), std::string::npos);
  EXPECT_NE(line_with(render_dashboard(s, false), "seabed").find("altitude 2.03 m"),
            std::string::npos);
  EXPECT_EQ(render_line(s).find("ON_BOTTOM"), std::string::npos);
  s.seabed.on_bottom = true;
  s.seabed.points_in_contact = 4;
  s.seabed.normal_force_n = 176.9;
  const std::string line = line_with(render_dashboard(s, false), "seabed");
  EXPECT_NE(line.find("ON BOTTOM (4 points, 176.9 N)"), std::string::npos) << line;
  EXPECT_NE(render_line(s).find("altitude=2.03m ON_BOTTOM"), std::string::npos) << render_line(s);
}

// The tether line (issue 30): absent without rovsim/tether; the tension at the vehicle and at the
// top, the largest now and of the run against the breaking strength; past it a red warning line
// (a plain flag in the one-line view), and after it a yellow note that it was.
TEST(ConsoleViewTest, TetherLineShowsTensionAndBreakingWarning) {
  MonitorSnapshot s;
  EXPECT_EQ(render_dashboard(s, false).find("tether"), std::string::npos);
  EXPECT_EQ(render_line(s).find("tether"), std::string::npos);
  s.tether.known = true;
  s.tether.segments = 50;
  s.tether.vehicle_tension_n = 12.34;
  s.tether.top_tension_n = 15.66;
  s.tether.max_tension_n = 15.7;
  s.tether.largest_tension_n = 20.0;
  s.tether.breaking_strength_n = 1557.0;
  const std::string line = line_with(render_dashboard(s, false), "tether");
  EXPECT_NE(line.find("vehicle 12.3 N"), std::string::npos) << line;
  EXPECT_NE(line.find("top 15.7 N"), std::string::npos) << line;
  EXPECT_NE(line.find("largest 15.7 N (run 20.0 N) of 1557 N breaking"), std::string::npos) << line;
  EXPECT_EQ(render_dashboard(s, true).find("BREAKING STRENGTH"), std::string::npos);
  EXPECT_EQ(render_dashboard(s, true).find("\033[1;31m"), std::string::npos);
  EXPECT_NE(render_line(s).find("tether=12.3N/15.7N"), std::string::npos) << render_line(s);
  EXPECT_EQ(render_line(s).find("TETHER_PAST_BREAKING"), std::string::npos);

  s.tether.max_tension_n = 1600.0;
  s.tether.largest_tension_n = 1600.0;
  s.tether.over_breaking_strength = true;
  s.tether.samples_over = 1;
  const std::string warning = line_with(render_dashboard(s, true), "PAST BREAKING STRENGTH");
  EXPECT_NE(warning.find("\033[1;31m"), std::string::npos) << warning;
  EXPECT_NE(warning.find("1600.0 N > 1557 N"), std::string::npos) << warning;
  EXPECT_NE(render_line(s).find("TETHER_PAST_BREAKING"), std::string::npos) << render_line(s);

  s.tether.max_tension_n = 30.0;
  s.tether.over_breaking_strength = false;
  s.tether.samples_over = 3;
  const std::string dashboard = render_dashboard(s, true);
  EXPECT_EQ(dashboard.find("PAST BREAKING STRENGTH"), std::string::npos) << dashboard;
  const std::string note = line_with(dashboard, "was past its breaking strength");
  EXPECT_NE(note.find("in 3 samples (largest 1600.0 N)"), std::string::npos) << dashboard;
  EXPECT_EQ(note.find("\033[33m"), 0u) << note;
  EXPECT_EQ(render_line(s).find("TETHER_PAST_BREAKING"), std::string::npos);
}

// With colour, the stale row is yellow from its first character; without, there is no escape.
TEST(ConsoleViewTest, StaleRowIsHighlightedOnlyWithColour) {
  MonitorSnapshot s;
  s.topics = {topic("rovsim/state", 0.01), topic("rovsim/disturbance", 2.5)};
  const std::string coloured = render_dashboard(s, true);
  EXPECT_EQ(line_with(coloured, "rovsim/disturbance").rfind("\033[33mrovsim/disturbance", 0), 0u)
      << coloured;
  EXPECT_EQ(line_with(coloured, "rovsim/state").find('\033'), std::string::npos) << coloured;
  EXPECT_EQ(render_dashboard(s, false).find('\033'), std::string::npos);
}

// Each thruster row shows its thrust, a bar, SAT when saturated and its health.
TEST(ConsoleViewTest, SaturatedFailedAndWeakThrustersAreShown) {
  const std::string text = render_dashboard(faulty_thrusters(), false);
  const std::string t1 = line_with(text, "T1 "), t2 = line_with(text, "T2 ");
  const std::string t3 = line_with(text, "T3 "), t4 = line_with(text, "T4 ");
  // 1200 / 5000 of ten cells rounds to 2; healthy: nothing struck out.
  EXPECT_NE(t1.find("1200 N [          |##        ]      ok"), std::string::npos) << t1;
  // 5000 N fills all ten cells on the positive side.
  EXPECT_NE(t2.find("5000 N [          |##########] SAT  ok"), std::string::npos) << t2;
  // Efficiency 0: the whole range is out of reach.
  EXPECT_NE(t3.find("[----------|----------]      FAILED"), std::string::npos) << t3;
  // Efficiency 0.6: six cells each side usable, the outer four struck out.
  EXPECT_NE(t4.find("[----      |      ----]      weak  60 %"), std::string::npos) << t4;
  EXPECT_EQ(line_with(text, "T5 ").find("SAT"), std::string::npos);
  EXPECT_NE(line_with(text, "T8 ").find("ok"), std::string::npos);
}

// Saturation and failure are red, a weak thruster yellow.
TEST(ConsoleViewTest, ThrusterAlarmsAreColoured) {
  const std::string text = render_dashboard(faulty_thrusters(), true);
  EXPECT_NE(line_with(text, "T2 ").find("\033[1;31mSAT\033[0m"), std::string::npos);
  EXPECT_NE(line_with(text, "T3 ").find("\033[1;31mFAILED\033[0m"), std::string::npos);
  EXPECT_NE(line_with(text, "T4 ").find("\033[33mweak  60 %\033[0m"), std::string::npos);
}

// A wrench out of the thrusters' reach is called out with the scale the allocator achieved.
TEST(ConsoleViewTest, OutOfReachWrenchIsShown) {
  MonitorSnapshot s = faulty_thrusters();
  EXPECT_NE(render_dashboard(s, false).find("wrench scale 1.000\n"), std::string::npos);
  s.command_scale = 0.87;
  EXPECT_NE(render_dashboard(s, false).find("wrench scale 0.870 (out of reach)"),
            std::string::npos);
}

// Pose, reference, error, d̂ and the relative error each have their row.
TEST(ConsoleViewTest, PoseAndErrorsAreShown) {
  MonitorSnapshot s;
  s.eta << -4.5, 5.25, 1.0, 0.0, 0.0, 0.7854;
  s.error << 0.012, -0.034, 0.005, 0.0, 0.0, 0.001;
  s.d_hat << 0.1, 0.2, 0.3, 0.0, 0.0, 0.05;
  s.relative_error_pct = Vector3d(0.24, -0.68, 0.1);
  s.adaptation_frozen = true;
  const std::string text = render_dashboard(s, false);
  EXPECT_NE(line_with(text, "pose").find("-4.500     5.250     1.000"), std::string::npos) << text;
  EXPECT_NE(line_with(text, "error ").find("0.012    -0.034     0.005"), std::string::npos) << text;
  EXPECT_NE(line_with(text, "d_hat").find("0.100     0.200     0.300"), std::string::npos) << text;
  EXPECT_NE(line_with(text, "rel. error").find("x   0.24   y  -0.68   z   0.10"), std::string::npos)
      << text;
  EXPECT_NE(line_with(text, "rel. error").find("adaptation frozen"), std::string::npos) << text;
  EXPECT_NE(text.find("HOLDING t = 0"), std::string::npos) << "running is false";
}

// The disturbance block shows the preset, force, current and, once reported, what was injected.
TEST(ConsoleViewTest, ActiveDisturbancesAreShown) {
  MonitorSnapshot s;
  s.disturbance_preset = "medium";
  s.disturbance_amplitude_n = 800.0;
  s.disturbance_wrench << 3400.0, -120.0, 60.0, 0.0, 0.0, 0.0;
  s.current_speed = 0.153;
  s.current_direction_deg = 12.5;
  std::string text = render_dashboard(s, false);
  EXPECT_NE(text.find("disturbance  preset medium (A = 800 N)"), std::string::npos) << text;
  EXPECT_NE(text.find("X    3400   Y    -120   Z      60"), std::string::npos) << text;
  EXPECT_NE(text.find("0.153 m/s towards 12.5°"), std::string::npos) << text;
  EXPECT_EQ(text.find("injected"), std::string::npos) << "nothing reported the overrides yet";

  s.overrides.known = true;
  EXPECT_NE(render_dashboard(s, false).find("injected      none"), std::string::npos);
  s.overrides.preset_scale = 1.5;
  s.overrides.force_active = true;
  s.overrides.force << 3000.0, 0.0, 0.0, 0.0, 0.0, 0.0;
  s.overrides.force_remaining_s = 3.2;
  s.overrides.current_mode = "override";
  s.overrides.last_command = "applied: force 3000 0 0 for 5 s";
  text = render_dashboard(s, false);
  EXPECT_NE(text.find("(A = 800 N)  scale 1.50"), std::string::npos) << text;
  EXPECT_NE(text.find("injected      force (3000, 0, 0) N body  3.2 s left"), std::string::npos)
      << text;
  EXPECT_NE(line_with(text, "current").find("override"), std::string::npos) << text;
  EXPECT_NE(text.find("last command  applied: force 3000 0 0 for 5 s"), std::string::npos) << text;
}

// Before the first disturbance sample the block says so instead of showing a zero amplitude.
TEST(ConsoleViewTest, NoDisturbanceSampleYet) {
  EXPECT_NE(render_dashboard(MonitorSnapshot{}, false).find("preset ? (no sample yet)"),
            std::string::npos);
}

// A frame redraws from the top-left corner and erases what a longer earlier frame left.
TEST(ConsoleViewTest, TerminalFrameErasesEveryLine) {
  EXPECT_EQ(terminal_frame("ab\nc\n"), "\033[Hab\033[K\nc\033[K\n\033[J");
}

// The plain line keeps its fields and names only what is wrong.
TEST(ConsoleViewTest, LineNamesWhatIsWrong) {
  MonitorSnapshot s = faulty_thrusters();
  s.sim_time = 1.5;
  s.topics = {topic("rovsim/state", 0.01), topic("rovsim/disturbance", 2.5)};
  const std::string line = render_line(s);
  EXPECT_EQ(line.rfind("t=1.50 run pos=(0.00,0.00,0.00)", 0), 0u) << line;
  EXPECT_NE(line.find("maxT=5000N rovsim/state=200Hz"), std::string::npos) << line;
  EXPECT_NE(line.find(" SAT=T2 FAILED=T3 WEAK=T4 STALE=rovsim/disturbance"), std::string::npos)
      << line;
  MonitorSnapshot healthy;
  healthy.topics = {topic("rovsim/state", 0.01)};
  const std::string ok = render_line(healthy);
  for (const char* flag : {"SAT=", "FAILED=", "WEAK=", "STALE="}) {
    EXPECT_EQ(ok.find(flag), std::string::npos) << ok;
  }
}

// A loop topic heard from two writers and every tripped failsafe are named on the dashboard
// and in the plain line; a healthy snapshot shows neither.
TEST(ConsoleViewTest, SecondWritersAndFailsafesAreShown) {
  MonitorSnapshot s;
  s.topics = {topic("rovsim/state", 0.01), topic("rovsim/thrust_cmd", 0.01)};
  s.topics[1].writers = 2;
  s.controller_failsafe = true;
  s.plant_failsafe = true;
  const std::string text = render_dashboard(s, false);
  EXPECT_NE(line_with(text, "rovsim/thrust_cmd").find("2 WRITERS"), std::string::npos) << text;
  EXPECT_EQ(line_with(text, "rovsim/state").find("WRITERS"), std::string::npos) << text;
  EXPECT_NE(line_with(text, "FAILSAFE").find("controller: no state"), std::string::npos) << text;
  EXPECT_NE(line_with(text, "FAILSAFE").find("plant: zero thrust"), std::string::npos) << text;
  EXPECT_EQ(line_with(text, "FAILSAFE").find("allocator"), std::string::npos) << text;
  const std::string line = render_line(s);
  EXPECT_NE(line.find(" FAILSAFE=controller,plant WRITERS>1=rovsim/thrust_cmd"), std::string::npos)
      << line;
  MonitorSnapshot healthy;
  healthy.topics = {topic("rovsim/state", 0.01)};
  healthy.topics[0].writers = 1;
  EXPECT_EQ(render_dashboard(healthy, false).find("FAILSAFE"), std::string::npos);
  EXPECT_EQ(render_line(healthy).find("WRITERS"), std::string::npos);
}

// The pilot's link failsafes (rov_mavlink, through controller_status) are named with their
// action on the dashboard's FAILSAFE row and in the plain line, in red with colour; the mode
// flown shows in the title; a snapshot with no pilot shows neither.
TEST(ConsoleViewTest, PilotLinkFailsafesAreShown) {
  MonitorSnapshot s;
  s.pilot.known = true;
  s.pilot.active = true;
  s.pilot.mode = "surface";
  s.pilot.armed = true;
  s.pilot.gcs_failsafe = "surface";
  std::string text = render_dashboard(s, false);
  EXPECT_EQ(line_with(text, "FAILSAFE"), "FAILSAFE GCS: surface") << text;
  EXPECT_NE(line_with(text, "rovsim monitor").find("pilot surface armed"), std::string::npos)
      << text;
  EXPECT_NE(line_with(render_dashboard(s, true), "FAILSAFE").find("\033[1;31mFAILSAFE GCS"),
            std::string::npos);
  EXPECT_NE(render_line(s).find(" FAILSAFE=gcs:surface"), std::string::npos) << render_line(s);

  s.pilot.gcs_failsafe.clear();
  s.pilot.input_failsafe = "sticks neutral";
  s.pilot.mode = "alt_hold";
  s.controller_failsafe = true;
  text = render_dashboard(s, false);
  EXPECT_EQ(line_with(text, "FAILSAFE"),
            "FAILSAFE controller: no state  pilot input: sticks neutral")
      << text;
  EXPECT_NE(render_line(s).find(" FAILSAFE=controller,pilot_input:sticks_neutral"),
            std::string::npos)
      << render_line(s);

  s.pilot.input_failsafe.clear();
  s.pilot.armed = false;
  s.controller_failsafe = false;
  text = render_dashboard(s, false);
  EXPECT_EQ(text.find("FAILSAFE"), std::string::npos) << text;
  EXPECT_NE(line_with(text, "rovsim monitor").find("pilot alt_hold disarmed"), std::string::npos)
      << text;
  s.pilot.active = false;
  EXPECT_NE(line_with(render_dashboard(s, false), "rovsim monitor").find("pilot off"),
            std::string::npos);
  EXPECT_EQ(render_dashboard(MonitorSnapshot{}, false).find("pilot"), std::string::npos);
}

// The dashboard and the plain line show the loop latency and the on-time steps; a loop below
// 99 % on time is highlighted.
TEST(ConsoleViewTest, LoopTimingIsShown) {
  MonitorSnapshot s;
  EXPECT_NE(render_dashboard(s, false).find("no answer matched yet"), std::string::npos);
  s.loop.latency_p50_ms = 0.42;
  s.loop.latency_p99_ms = 1.25;
  s.loop.latency_max_ms = 3.5;
  s.loop.states = 1000;
  s.loop.on_time_steps = 995;
  s.loop.on_time_fraction = 0.995;
  const std::string text = render_dashboard(s, true);
  const std::string row = line_with(text, "loop ");
  EXPECT_NE(row.find("p50 0.42 ms  p99 1.25 ms  max 3.50 ms"), std::string::npos) << text;
  EXPECT_NE(row.find("on time 99.50 % (995 of 1000 steps)"), std::string::npos) << text;
  EXPECT_EQ(row.find('\033'), std::string::npos) << "99.5 % is not a warning";
  EXPECT_NE(render_line(s).find(" loop_ms=0.42/1.25/3.50 on_time=99.50%"), std::string::npos)
      << render_line(s);
  s.loop.on_time_steps = 900;
  s.loop.on_time_fraction = 0.9;
  EXPECT_NE(line_with(render_dashboard(s, true), "loop ").find("\033[33mon time 90.00 %"),
            std::string::npos);
}

}  // namespace
}  // namespace rovsim
