// Scheduled events in lockstep (issue 19 item 6, domains 91-92): a scenario's `schedule:` lands
// at exactly its sim time, in the node that owns it, and two runs record the same samples.
#include <string>

#include <gtest/gtest.h>

#include "tests/integration/inject_test_support.h"
#include "tests/integration/process_group.h"

namespace rovsim::testing {
namespace {

const char* kTopics[] = {"state", "wrench_cmd", "thrust_cmd", "disturbance", "controller_status"};
constexpr double kFailAt = 5.0;  // [s] thruster 1 fails (disturbance.yaml)
constexpr double kLawAt = 7.0;   // [s] ASM → SMC (controller.yaml)
constexpr double kDuration = 10.0;
constexpr double kTimeTolerance = 1e-9;  // [s] sim times are k · 5 ms, printed exactly

// rov_sim with all five in lockstep on `domain`; the record in out/csv, the log in out/rov_sim.log.
void run(const std::string& scenario, int domain, const std::string& out) {
  const ExitStatus status = run_lockstep_sim(scenario, domain, out, kDuration);
  ASSERT_TRUE(status.exited && status.code == 0) << read_file(out + "/rov_sim.log");
}

// Sim time of the first row of `table` where `is` holds, or -1.
template <typename Predicate>
double first_time(const CsvTable& table, Predicate is) {
  for (std::size_t i = 0; i < table.rows(); ++i) {
    if (is(table, i)) return table.number(i, "sim_time");
  }
  return -1.0;
}

// Proves a scheduled thruster failure lands at exactly its sim time in lockstep: the last state
// with thrust on thruster 1 is the one at 5 s (it closes [4.995, 5)), the first with f1 = 0 the
// one after (it closes [5, 5.005), the first step with the failure), and f1 stays 0; the
// scheduled law switch shows in the status from 7 s on; both are logged with their sim time;
// and a second run records the same samples value for value (wall clock aside).
TEST(ScheduledEventsTest, LandAtTheirSimTimeAndRunsAreEqual) {
  // A copy of config/paper with a thruster failure and a law switch scheduled.
  const std::string scenario =
      scheduled_scenario("scheduled_scenario", "[{at_s: 5, command: \"thruster 1 fail\"}]",
                         "[{at_s: 7, command: \"law smc\"}]");
  const std::string runs[2] = {fresh_dir("scheduled_run1"), fresh_dir("scheduled_run2")};
  run(scenario, 91, runs[0]);
  run(scenario, 92, runs[1]);
  for (const std::string& out : runs) {
    const CsvTable state = CsvTable::read(out + "/csv/state.csv");
    ASSERT_GT(state.rows(), 1000u) << out;
    const double first_zero = first_time(
        state, [](const CsvTable& t, std::size_t i) { return t.number(i, "f1") == 0.0; });
    EXPECT_NEAR(first_zero, kFailAt + 0.005, kTimeTolerance) << out;
    for (std::size_t i = 0; i < state.rows(); ++i) {
      const double t = state.number(i, "sim_time");
      if (t <= kFailAt + kTimeTolerance) {
        EXPECT_NE(state.number(i, "f1"), 0.0) << out << " t = " << t;
      } else {
        EXPECT_EQ(state.number(i, "f1"), 0.0) << out << " t = " << t;
      }
    }
    const CsvTable status = CsvTable::read(out + "/csv/controller_status.csv");
    const double smc = first_time(
        status, [](const CsvTable& t, std::size_t i) { return t.text(i, "law") == "smc"; });
    EXPECT_NEAR(smc, kLawAt, kTimeTolerance) << out;
    const std::string log = read_file(out + "/rov_sim.log");
    EXPECT_NE(log.find("t = 5.000 s: scheduled event 1/1 (at_s 5) 'thruster 1 fail' applied"),
              std::string::npos)
        << log;
    EXPECT_NE(log.find("t = 7.000 s: scheduled event 1/1 (at_s 7) 'law smc' applied"),
              std::string::npos)
        << log;
  }
  for (const char* topic : kTopics) {
    const std::string a = without_wall_clock(read_file(runs[0] + "/csv/" + topic + ".csv"));
    const std::string b = without_wall_clock(read_file(runs[1] + "/csv/" + topic + ".csv"));
    EXPECT_GT(a.size(), 1000u) << topic;
    EXPECT_TRUE(a == b) << topic << " differs between the two runs";
  }
}

}  // namespace
}  // namespace rovsim::testing
