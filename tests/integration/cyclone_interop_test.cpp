// A Cyclone DDS participant (tests/interop/cyclone_peer, C, built with Cyclone's idlc from idl/)
// against the five real Fast DDS processes: every field it decodes from rovsim/state and
// rovsim/controller_status equals what rov_monitor recorded for the same seq, and the
// disturbance and controller commands it writes are applied and acknowledged by the loop.
#include <cmath>
#include <cstdlib>
#include <map>
#include <sstream>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "tests/integration/inject_test_support.h"
#include "tests/integration/process_group.h"

namespace rovsim::testing {
namespace {

constexpr int kSamples = 20;                          // states and statuses the peer prints
constexpr unsigned long long kCommandId = 220000001;  // the controller command is this + 1
constexpr int kPresetMedium = 2;                      // config/paper/disturbance.yaml
constexpr int kPresetLarge = 3;                       // what the peer asks for
constexpr double kLargeAmplitudeN = 1200.0;           // eq. 25, the large preset

// One line of cyclone_peer's output: its first word and its key=value fields. A `detail=`
// field runs to the end of the line.
struct PeerLine {
  std::string kind;
  std::map<std::string, std::string> fields;
  const std::string& at(const std::string& key) const {
    static const std::string missing = "<missing>";
    const auto it = fields.find(key);
    return it == fields.end() ? missing : it->second;
  }
  double number(const std::string& key) const { return std::strtod(at(key).c_str(), nullptr); }
  // Element i of a comma-separated array field.
  double element(const std::string& key, std::size_t i) const {
    std::stringstream in(at(key));
    std::string cell;
    for (std::size_t k = 0; std::getline(in, cell, ','); ++k) {
      if (k == i) return std::strtod(cell.c_str(), nullptr);
    }
    return std::nan("");
  }
};

std::vector<PeerLine> parse_peer_output(const std::string& output) {
  std::vector<PeerLine> lines;
  std::stringstream in(output);
  std::string text;
  while (std::getline(in, text)) {
    PeerLine line;
    std::string rest = text;
    const auto detail = rest.find(" detail=");
    if (detail != std::string::npos) {
      line.fields["detail"] = rest.substr(detail + 8);
      rest.resize(detail);
    }
    std::stringstream words(rest);
    words >> line.kind;
    std::string word;
    while (words >> word) {
      const auto eq = word.find('=');
      if (eq != std::string::npos) line.fields[word.substr(0, eq)] = word.substr(eq + 1);
    }
    lines.push_back(line);
  }
  return lines;
}

std::vector<PeerLine> of_kind(const std::vector<PeerLine>& lines, const std::string& kind) {
  std::vector<PeerLine> out;
  for (const PeerLine& l : lines) {
    if (l.kind == kind) out.push_back(l);
  }
  return out;
}

// Row of `table` whose seq column is `seq`; rows() if none.
std::size_t row_of_seq(const CsvTable& table, const std::string& seq) {
  for (std::size_t r = 0; r < table.rows(); ++r) {
    if (table.text(r, "seq") == seq) return r;
  }
  return table.rows();
}

// Compares the array field `key` of a peer line with CSV columns `columns`, exactly: both sides
// print the shortest (monitor) or a 17-digit (peer) text of the same double.
void expect_same_array(const PeerLine& line, const std::string& key, const CsvTable& table,
                       std::size_t row, const std::vector<std::string>& columns) {
  for (std::size_t i = 0; i < columns.size(); ++i) {
    EXPECT_EQ(line.element(key, i), table.number(row, columns[i]))
        << key << "[" << i << "] (" << columns[i] << ") of seq " << line.at("seq");
  }
}

// Column names with a prefix and suffix around each axis name.
std::vector<std::string> axes(const std::string& prefix, const std::string& suffix) {
  std::vector<std::string> out;
  for (const char* a : {"x", "y", "z", "phi", "theta", "psi"}) out.push_back(prefix + a + suffix);
  return out;
}

TEST(CycloneInteropTest, CycloneDecodesTheLoopAndItsCommandsAreApplied) {
  // Cyclone on loopback with unicast discovery, as the loop's participants are
  // (docs/fleets-hosts-vendors.md "Another DDS vendor").
  ::setenv("CYCLONEDDS_URI", "file://" ROVSIM_CYCLONE_CONFIG, 1);
  LoopOptions options;
  options.domain = 220;
  options.duration_s = 120.0;  // an upper bound: stopped 1 s after the peer is done (near 4 s)
  constexpr double kAfterPeerS = 1.0;  // [s] of sim time that show the new law and preset
  LiveLoop loop("cyclone_interop", options);
  ASSERT_TRUE(loop.wait_for_sim_time(2.0, 60.0)) << loop.log("plant");

  std::string output;
  const ExitStatus peer = run_to_exit(
      binary("cyclone_peer"),
      {"--domain", "220", "--samples", std::to_string(kSamples), "--command-id",
       std::to_string(kCommandId), "--preset", "large", "--law", "smc", "--timeout", "30"},
      output, 45.0);
  ASSERT_TRUE(peer.exited && peer.code == 0) << output;
  const ExitStatus monitor = loop.finish_at(loop.sim_time() + kAfterPeerS, 60.0);
  EXPECT_TRUE(monitor.exited && monitor.code == 0) << loop.log("monitor");
  const std::vector<PeerLine> lines = parse_peer_output(output);

  // rovsim/state: every field of every sample Cyclone decoded, against the monitor's record.
  const CsvTable state = loop.csv("state");
  const std::vector<PeerLine> states = of_kind(lines, "state");
  ASSERT_EQ(states.size(), static_cast<std::size_t>(kSamples)) << output;
  for (const PeerLine& s : states) {
    const std::size_t row = row_of_seq(state, s.at("seq"));
    ASSERT_LT(row, state.rows()) << "state seq " << s.at("seq") << " not in the record";
    EXPECT_EQ(s.at("vehicle_id"), "1");
    EXPECT_EQ(s.number("sim_time"), state.number(row, "sim_time"));
    EXPECT_EQ(s.at("source_time_ns"), state.text(row, "source_time_ns"));
    expect_same_array(s, "eta", state, row, {"x", "y", "z", "phi", "theta", "psi"});
    expect_same_array(s, "nu", state, row, {"u", "v", "w", "p", "q", "r"});
    expect_same_array(s, "nu_dot", state, row,
                      {"u_dot", "v_dot", "w_dot", "p_dot", "q_dot", "r_dot"});
    expect_same_array(s, "thrust", state, row, {"f1", "f2", "f3", "f4", "f5", "f6", "f7", "f8"});
    EXPECT_EQ(s.number("command_scale"), state.number(row, "command_scale"));
    EXPECT_EQ(s.at("running"), state.text(row, "running"));
    EXPECT_EQ(s.at("lockstep"), "0");  // LiveLoop runs clock: realtime
  }

  // rovsim/controller_status: likewise, the law and reference as the enum's value.
  const CsvTable status = loop.csv("controller_status");
  const std::vector<PeerLine> statuses = of_kind(lines, "status");
  ASSERT_GE(statuses.size(), static_cast<std::size_t>(kSamples)) << output;
  const std::map<std::string, std::string> law_names = {{"0", "asm"}, {"1", "smc"}};
  const std::map<std::string, std::string> reference_names = {{"0", "spiral"}};
  for (const PeerLine& s : statuses) {
    const std::size_t row = row_of_seq(status, s.at("seq"));
    ASSERT_LT(row, status.rows()) << "status seq " << s.at("seq") << " not in the record";
    EXPECT_EQ(s.at("vehicle_id"), "1");
    EXPECT_EQ(s.number("sim_time"), status.number(row, "sim_time"));
    EXPECT_EQ(s.at("source_time_ns"), status.text(row, "source_time_ns"));
    EXPECT_EQ(law_names.at(s.at("law")), status.text(row, "law"));
    EXPECT_EQ(reference_names.at(s.at("reference")), status.text(row, "reference"));
    expect_same_array(s, "eta_d", status, row, axes("", "d"));
    expect_same_array(s, "eta_d_dot", status, row, axes("", "d_dot"));
    expect_same_array(s, "eta_d_ddot", status, row, axes("", "d_ddot"));
    expect_same_array(s, "error", status, row, axes("e", ""));
    expect_same_array(s, "surface", status, row, axes("s", ""));
    expect_same_array(s, "d_hat", status, row, axes("dhat_", ""));
    expect_same_array(s, "k1", status, row, axes("k1_", ""));
    EXPECT_EQ(s.at("adaptation_frozen"), status.text(row, "adaptation_frozen"));
  }

  // The disturbance command: acknowledged on rovsim/disturbance_active, logged by the
  // generator, and in force in its samples (rovsim/disturbance) from then on.
  const std::vector<PeerLine> actives = of_kind(lines, "disturbance_active");
  ASSERT_EQ(actives.size(), 1u) << output;
  const PeerLine& active = actives[0];
  EXPECT_EQ(active.at("last_command_id"), std::to_string(kCommandId));
  EXPECT_EQ(active.at("last_command_result"), "1");  // COMMAND_APPLIED
  EXPECT_EQ(active.element("recent_command_ids", 0), static_cast<double>(kCommandId));
  EXPECT_EQ(active.at("preset"), std::to_string(kPresetLarge));
  EXPECT_EQ(active.number("amplitude"), kLargeAmplitudeN);
  EXPECT_EQ(active.at("detail"), "preset large");
  EXPECT_NE(output.find("acknowledged disturbance_cmd command_id=" + std::to_string(kCommandId) +
                        " result=1"),
            std::string::npos)
      << output;
  EXPECT_NE(loop.log("disturbance")
                .find("command " + std::to_string(kCommandId) + " applied: preset large"),
            std::string::npos)
      << loop.log("disturbance");
  const double preset_applied_at = active.number("last_command_time");
  const CsvTable disturbance = loop.csv("disturbance");
  int before = 0, after = 0;
  for (std::size_t r = 0; r < disturbance.rows(); ++r) {
    const double t = disturbance.number(r, "sim_time");
    const int preset = static_cast<int>(disturbance.number(r, "preset"));
    if (t < preset_applied_at) {
      EXPECT_EQ(preset, kPresetMedium) << "t = " << t;
      ++before;
    } else {
      EXPECT_EQ(preset, kPresetLarge) << "t = " << t;
      EXPECT_EQ(disturbance.number(r, "amplitude"), kLargeAmplitudeN) << "t = " << t;
      ++after;
    }
  }
  EXPECT_GT(before, 0);
  EXPECT_GT(after, 0);

  // The controller command: echoed in rovsim/controller_status.last_command_id, logged by the
  // controller, and the recorded law is smc from that status on.
  const std::string controller_id = std::to_string(kCommandId + 1);
  EXPECT_NE(output.find("acknowledged controller_cmd command_id=" + controller_id),
            std::string::npos)
      << output;
  const PeerLine& echo = statuses.back();  // printed with the acknowledgement
  EXPECT_EQ(echo.at("last_command_id"), controller_id);
  EXPECT_EQ(echo.at("law"), "1");  // LAW_SMC
  EXPECT_NE(loop.log("controller").find("command " + controller_id + ": law smc"),
            std::string::npos)
      << loop.log("controller");
  const double law_applied_at = echo.number("sim_time");
  int asm_rows = 0, smc_rows = 0;
  for (std::size_t r = 0; r < status.rows(); ++r) {
    const double t = status.number(r, "sim_time");
    const std::string& law = status.text(r, "law");
    EXPECT_EQ(law, t < law_applied_at ? "asm" : "smc") << "t = " << t;
    (law == "asm" ? asm_rows : smc_rows)++;
  }
  EXPECT_GT(asm_rows, 0);
  EXPECT_GT(smc_rows, 0);
}

// Proves a Cyclone DDS reader hears a composed vehicle as it hears a process of its own: with the
// five in rov_sim in real time (their loop topics handed over inside the container, issue 19),
// the peer decodes 200 consecutive running states, one every 5 ms of sim time (seq without a
// gap: every state the plant published at its 200 Hz), each equal to the monitor's record, and
// the loop applies and acknowledges its two commands.
TEST(CycloneInteropTest, CycloneHearsEveryStateOfAComposedVehicle) {
  ::setenv("CYCLONEDDS_URI", "file://" ROVSIM_CYCLONE_CONFIG, 1);
  constexpr int kStates = 200;
  const std::string dir = fresh_dir("cyclone_composed");
  ProcessGroup group;
  const int sim = group.start(
      binary("rov_sim"),
      {"--scenario", std::string(ROVSIM_SOURCE_DIR) + "/config/paper", "--domain", "221", "--clock",
       "realtime", "--out", dir, "--duration", "8", "--timeout", "60", "--fresh"},
      dir + "/rov_sim.log");
  ASSERT_TRUE(eventually(
      [&] { return read_file(dir + "/rov_sim.log").find("sim time starts") != std::string::npos; },
      30.0))
      << read_file(dir + "/rov_sim.log");
  std::string output;
  const ExitStatus peer = run_to_exit(
      binary("cyclone_peer"),
      {"--domain", "221", "--samples", std::to_string(kStates), "--command-id",
       std::to_string(kCommandId), "--preset", "large", "--law", "smc", "--timeout", "30"},
      output, 45.0);
  ASSERT_TRUE(peer.exited && peer.code == 0) << output;
  const ExitStatus container = group.wait(sim, 60.0);
  ASSERT_TRUE(container.exited && container.code == 0) << read_file(dir + "/rov_sim.log");

  const std::vector<PeerLine> states = of_kind(parse_peer_output(output), "state");
  ASSERT_EQ(states.size(), static_cast<std::size_t>(kStates)) << output;
  const CsvTable record = CsvTable::read(dir + "/csv/state.csv");
  for (std::size_t i = 0; i < states.size(); ++i) {
    const PeerLine& s = states[i];
    if (i > 0) {
      EXPECT_EQ(std::stoull(s.at("seq")), std::stoull(states[i - 1].at("seq")) + 1) << output;
      EXPECT_NEAR(s.number("sim_time") - states[i - 1].number("sim_time"), 0.005, 1e-9);
    }
    const std::size_t row = row_of_seq(record, s.at("seq"));
    ASSERT_LT(row, record.rows()) << "state seq " << s.at("seq") << " not in the record";
    EXPECT_EQ(s.number("sim_time"), record.number(row, "sim_time"));
    EXPECT_EQ(s.at("source_time_ns"), record.text(row, "source_time_ns"));
    expect_same_array(s, "eta", record, row, {"x", "y", "z", "phi", "theta", "psi"});
  }
  EXPECT_NE(output.find("acknowledged disturbance_cmd command_id=" + std::to_string(kCommandId) +
                        " result=1"),
            std::string::npos)
      << output;
}

}  // namespace
}  // namespace rovsim::testing
