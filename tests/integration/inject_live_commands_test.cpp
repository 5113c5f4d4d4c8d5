// Every accepted rov_inject command, applied one after another to the five real processes in
// clock: lockstep (the other inject tests run in real time): each is confirmed by its
// receiver, and the loop keeps running and stays within thrust limits.
#include <chrono>
#include <cstdio>
#include <string>

#include <gtest/gtest.h>

#include "tests/integration/inject_test_support.h"

namespace rovsim::testing {
namespace {

struct Command {
  std::vector<std::string> args;
  std::string confirmation;  // in rov_inject's output
};

TEST(InjectLiveCommandsTest, EveryCommandIsConfirmedInLockstep) {
  LoopOptions options;
  options.domain = 125;
  options.clock = "lockstep";
  options.monitor = false;  // the confirmations are the evidence here
  LiveLoop loop("inject_live_commands", options);
  ASSERT_TRUE(loop.wait_for_sim_time(2.0, 60.0)) << loop.log("plant");
  const std::vector<Command> commands = {
      {{"preset", "large"}, "preset large (1200 N)"},
      {{"scale", "0.5"}, "scale 0.5"},
      {{"force", "500", "0", "0", "--moment", "0", "0", "100", "--frame", "ned", "--for", "3"},
       "N·m ned, step for 3 s"},
      {{"force", "0", "800", "0", "--for", "2", "--pulse"}, "half-sine pulse over 2 s"},
      {{"current", "0.3", "45"}, "current 0.3 m/s towards 45 deg (override)"},
      {{"current", "model"}, "current: eq. 23 model"},
      {{"thruster", "6", "efficiency", "0.5"}, "thrusters: 6 at 0.5"},
      {{"thruster", "6", "fail"}, "thrusters: 6 failed"},
      {{"thruster", "6", "restore"}, "thrusters: all healthy"},
      {{"law", "smc"}, "now: law smc"},
      {{"law", "asm"}, "now: law asm"},
      {{"hold"}, "reference hold"},
      {{"waypoint", "2", "3", "4", "90"}, "reference waypoint"},
      {{"spiral"}, "reference spiral"},
      {{"clear"}, "preset medium (800 N), scale 1"},
      {{"--no-wait", "preset", "small"}, "rov_inject: sent preset small"},
  };
  double last = 0.0;
  for (const Command& c : commands) {
    std::string line;
    for (const auto& a : c.args) line += a + " ";
    std::string output;
    const auto started = std::chrono::steady_clock::now();
    const ExitStatus status = loop.inject(c.args, output);
    std::printf("%-40s %.2f s wall\n", line.c_str(),
                std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count());
    EXPECT_TRUE(status.exited && status.code == 0) << line << "\n" << output;
    EXPECT_NE(output.find(c.confirmation), std::string::npos) << line << "\n" << output;
    const double t = applied_time(output);
    if (t >= 0.0) {
      EXPECT_GE(t, last) << line;  // applied in order, on a clock that keeps running
      last = t;
    }
  }
  loop.finish(0.0);
  // 11 disturbance commands; the last (--no-wait) may still be queued when the loop stops.
  const std::string disturbance = loop.log("disturbance");
  const auto applied = disturbance.find("commands applied ");
  ASSERT_NE(applied, std::string::npos) << disturbance;
  EXPECT_GE(std::stoi(disturbance.substr(applied + 17)), 10) << disturbance;
  EXPECT_NE(disturbance.find(", rejected 0"), std::string::npos) << disturbance;
  EXPECT_NE(loop.log("controller").find("5 steering commands"), std::string::npos)
      << loop.log("controller");
  EXPECT_EQ(loop.log("plant").find("stalled at"), std::string::npos) << loop.log("plant");
  EXPECT_NE(loop.log("allocator").find("thruster efficiency now 1 1 1 1 1 0.5 1 1"),
            std::string::npos)
      << loop.log("allocator");
}

// --interactive: one participant for a whole session of commands from stdin; a bad line is
// refused and the session goes on; each good line is confirmed.
TEST(InjectLiveCommandsTest, InteractiveSessionAppliesEachLine) {
  LoopOptions options;
  options.domain = 126;
  options.monitor = false;
  LiveLoop loop("inject_interactive", options);
  ASSERT_TRUE(loop.wait_for_sim_time(1.0, 60.0)) << loop.log("plant");
  const std::string lines =
      "scale 2\\nbogus 1\\n# a comment\\nthruster 2 efficiency 0.7\\nlaw smc\\nhold\\nquit\\n"
      "clear\\n";
  const std::string command =
      "printf '" + lines + "' | " + binary("rov_inject") + " --domain 126 --interactive";
  std::string output;
  const auto started = std::chrono::steady_clock::now();
  const ExitStatus status = run_to_exit("/bin/sh", {"-c", command}, output, 30.0);
  const double wall =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count();
  std::printf("interactive session of 4 commands: %.2f s wall\n", wall);
  EXPECT_TRUE(status.exited && status.code == 0) << output;
  for (const char* expected :
       {"applied at t = ", "scale 2", "'bogus' is not a command (nothing sent",
        "thrusters: 2 at 0.7", "now: law smc", "reference hold"}) {
    EXPECT_NE(output.find(expected), std::string::npos) << expected << "\n" << output;
  }
  EXPECT_EQ(output.find("sent clear"), std::string::npos) << "quit ends the session";
  loop.finish(0.0);
  EXPECT_NE(loop.log("disturbance").find("commands applied 2, rejected 0"), std::string::npos)
      << loop.log("disturbance");
}

}  // namespace
}  // namespace rovsim::testing
