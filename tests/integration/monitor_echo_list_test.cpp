// rov_monitor echo and list against real processes, each test on its own DDS domain (150–170),
// and their bad command lines.
#include <chrono>
#include <functional>
#include <sstream>
#include <thread>

#include <gtest/gtest.h>

#include "common/topic_endpoints.h"
#include "tests/integration/process_group.h"

namespace rovsim::testing {
namespace {

const std::string kScenario = std::string(ROVSIM_SOURCE_DIR) + "/config/paper/";
const char* kShortNames[] = {"state", "wrench_cmd", "thrust_cmd", "disturbance",
                             "controller_status"};

std::size_t count_of(const std::string& text, const std::string& needle) {
  std::size_t n = 0;
  for (std::size_t at = text.find(needle); at != std::string::npos;
       at = text.find(needle, at + needle.size())) {
    ++n;
  }
  return n;
}

// The lines of `listing` from the topic line "  NAME  (TYPE)" to the next topic or the end.
std::string topic_block(const std::string& listing, const std::string& name,
                        const std::string& type) {
  const std::string head = "  " + name + "  (" + type + ")\n";
  const std::size_t at = listing.find(head);
  if (at == std::string::npos) return "";
  const std::size_t next = listing.find("\n  ", listing.find("subscribers:", at));
  return listing.substr(at, next == std::string::npos ? std::string::npos : next - at);
}

// `rov_monitor list --for 1`, run again until complete(listing) holds or timeout_s of wall
// time have passed; the last listing. How soon discovery completes depends on the machine's
// load and is not what these tests check: what the listing says is.
std::string list_until(const std::string& domain,
                       const std::function<bool(const std::string&)>& complete,
                       double timeout_s = 30.0) {
  const auto deadline = std::chrono::steady_clock::now() +
                        std::chrono::milliseconds(static_cast<int>(timeout_s * 1000));
  std::string out;
  do {
    const ExitStatus status =
        run_to_exit(binary("rov_monitor"), {"list", "--domain", domain, "--for", "1"}, out);
    EXPECT_TRUE(status.exited && status.code == 0) << out;
    if (complete(out)) break;
  } while (std::chrono::steady_clock::now() < deadline);
  return out;
}

// A plant alone publishes state while it holds t = 0; echo prints three of them, one field a
// line, and exits 0 by itself.
TEST(MonitorEchoListTest, EchoPrintsCountSamplesOfState) {
  const std::string domain = "150";
  const std::string dir = fresh_dir("monitor_echo_state");
  ProcessGroup group;
  group.start(binary("rov_plant"), {"--config", kScenario + "plant.yaml", "--domain", domain},
              dir + "/plant.log");
  std::string out;
  const ExitStatus status = run_to_exit(binary("rov_monitor"),
                                        {"echo", "state", "--domain", domain, "--count", "3"}, out);
  ASSERT_TRUE(status.exited) << out;
  EXPECT_EQ(status.code, 0) << out;
  EXPECT_EQ(count_of(out, "\n---\n"), 3u) << out;
  for (const char* field :
       {"vehicle_id: 1\n", "\nseq: ", "\nsim_time: 0\n", "\neta: [", "\nnu: [",
        "\nthrust: [0, 0, 0, 0, 0, 0, 0, 0]\n", "\nrunning: false\n", "\nlockstep: false\n"}) {
    EXPECT_EQ(count_of(out, field), 3u) << field << " in:\n" << out;
  }
  // The full DDS name works too.
  ASSERT_EQ(run_to_exit(binary("rov_monitor"),
                        {"echo", "rovsim/state", "--domain", domain, "--count", "1"}, out)
                .code,
            0)
      << out;
  EXPECT_EQ(count_of(out, "\n---\n"), 1u) << out;
}

// Without --count echo runs until Ctrl-C (SIGINT) and then exits 0.
TEST(MonitorEchoListTest, EchoRunsUntilInterrupted) {
  const std::string domain = "151";
  const std::string dir = fresh_dir("monitor_echo_sigint");
  ProcessGroup group;
  group.start(binary("rov_plant"), {"--config", kScenario + "plant.yaml", "--domain", domain},
              dir + "/plant.log");
  const int echo =
      group.start(binary("rov_monitor"), {"echo", "state", "--domain", domain}, dir + "/echo.log");
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(20);
  while (count_of(read_file(dir + "/echo.log"), "\n---\n") < 5 &&
         std::chrono::steady_clock::now() < deadline) {
    std::this_thread::sleep_for(std::chrono::milliseconds(50));
  }
  group.stop(echo);
  EXPECT_TRUE(group.status(echo).exited) << read_file(dir + "/echo.log");
  EXPECT_EQ(group.status(echo).code, 0) << read_file(dir + "/echo.log");
  EXPECT_GE(count_of(read_file(dir + "/echo.log"), "\n---\n"), 5u);
}

// Against the running loop (four processes, real time) every topic prints, with its enums by
// name, and list (default --for 3 s) shows who publishes and subscribes each.
TEST(MonitorEchoListTest, EchoPrintsEveryTopicOfTheLoop) {
  const std::string domain = "152";
  const std::string dir = fresh_dir("monitor_echo_loop");
  ProcessGroup group;
  for (const char* name : {"plant", "disturbance", "controller", "allocator"}) {
    group.start(binary(std::string("rov_") + name),
                {"--config", kScenario + name + ".yaml", "--domain", domain},
                dir + "/" + name + ".log");
  }
  const std::pair<const char*, const char*> expected[] = {
      {"state", "\nrunning: "},
      {"wrench_cmd", "\ntau: ["},
      {"thrust_cmd", "\nsaturated: ["},
      {"disturbance", "\npreset: PRESET_MEDIUM\n"},
      {"controller_status", "\nlaw: LAW_ASM\nreference: REFERENCE_SPIRAL\n"},
  };
  for (const auto& [topic, field] : expected) {
    std::string out;
    const ExitStatus status = run_to_exit(binary("rov_monitor"),
                                          {"echo", topic, "--domain", domain, "--count", "2"}, out);
    EXPECT_TRUE(status.exited && status.code == 0) << topic << ":\n" << out;
    EXPECT_EQ(count_of(out, "\n---\n"), 2u) << topic << ":\n" << out;
    EXPECT_EQ(count_of(out, field), 2u) << topic << ": " << field << " in:\n" << out;
  }
  // And list names who publishes and who subscribes each loop topic.
  const auto names_everyone = [](const std::string& out) {
    return topic_block(out, "rovsim/wrench_cmd", "rovsim::msg::WrenchCommand")
                   .find("publishers:  rov_controller\n    subscribers: rov_allocator") !=
               std::string::npos &&
           topic_block(out, "rovsim/thrust_cmd", "rovsim::msg::ThrusterCommand")
                   .find("publishers:  rov_allocator\n    subscribers: rov_plant") !=
               std::string::npos &&
           topic_block(out, "rovsim/disturbance", "rovsim::msg::Disturbance")
                   .find("publishers:  rov_disturbance\n") != std::string::npos;
  };
  const std::string out = list_until(domain, names_everyone);
  EXPECT_TRUE(names_everyone(out)) << out;
}

// list shows the plant's participant and topics with their types, and a topic that is not
// ours (other/thing, written by this test) with who writes it.
TEST(MonitorEchoListTest, ListShowsParticipantsTopicsAndTypes) {
  const std::string domain = "153";
  const std::string dir = fresh_dir("monitor_list");
  ProcessGroup group;
  group.start(binary("rov_plant"), {"--config", kScenario + "plant.yaml", "--domain", domain},
              dir + "/plant.log");
  DdsSettings settings;
  settings.domain_id = 153;
  DdsParticipant participant(settings, "monitor_echo_list_test");
  TopicWriter<msg::WrenchCommandPubSubType> foreign(participant, "other/thing", TopicQos::kLoop);

  const std::string out = list_until(domain, [](const std::string& listing) {
    return topic_block(listing, "rovsim/thrust_cmd", "rovsim::msg::ThrusterCommand")
                   .find("subscribers: rov_plant") != std::string::npos &&
           topic_block(listing, "other/thing", "rovsim::msg::WrenchCommand")
                   .find("publishers:  monitor_echo_list_test\n") != std::string::npos;
  });
  EXPECT_EQ(out.find("rov_monitor list"), std::string::npos) << "lists itself:\n" << out;
  EXPECT_NE(out.find("  rov_plant  [eProsima Fast DDS]\n"), std::string::npos) << out;
  EXPECT_NE(out.find("  monitor_echo_list_test  [eProsima Fast DDS]\n"), std::string::npos) << out;

  const std::string state = topic_block(out, "rovsim/state", "rovsim::msg::VehicleState");
  EXPECT_NE(state.find("publishers:  rov_plant\n"), std::string::npos) << out;
  const std::string thrust = topic_block(out, "rovsim/thrust_cmd", "rovsim::msg::ThrusterCommand");
  EXPECT_NE(thrust.find("subscribers: rov_plant"), std::string::npos) << out;
  const std::string other = topic_block(out, "other/thing", "rovsim::msg::WrenchCommand");
  EXPECT_NE(other.find("publishers:  monitor_echo_list_test\n"), std::string::npos) << out;
  EXPECT_NE(other.find("subscribers: -"), std::string::npos) << out;
}

// A bad subcommand, topic or option exits 2 and says what is accepted; nothing starts.
TEST(MonitorEchoListTest, BadCommandLinesExit2) {
  std::string out;
  ExitStatus status = run_to_exit(binary("rov_monitor"), {"echo", "bogus", "--domain", "154"}, out);
  EXPECT_EQ(status.code, 2) << out;
  EXPECT_NE(out.find("unknown topic 'bogus'"), std::string::npos) << out;
  for (const char* name : kShortNames) {
    EXPECT_NE(out.find(name), std::string::npos) << name << " not listed in:\n" << out;
    EXPECT_NE(out.find(std::string("rovsim/") + name), std::string::npos) << out;
  }
  EXPECT_EQ(out.find("echoing"), std::string::npos) << "started anyway:\n" << out;

  status = run_to_exit(binary("rov_monitor"), {"bogus", "--domain", "154"}, out);
  EXPECT_EQ(status.code, 2) << out;
  EXPECT_NE(out.find("bogus"), std::string::npos) << out;
  EXPECT_NE(out.find("commands: echo, list"), std::string::npos) << out;

  for (const std::vector<std::string>& args : {std::vector<std::string>{"echo"},
                                               {"echo", "state", "--count", "0"},
                                               {"echo", "state", "--domain", "300"},
                                               {"list", "--for", "-1"},
                                               {"list", "extra"}}) {
    status = run_to_exit(binary("rov_monitor"), args, out);
    EXPECT_EQ(status.code, 2) << args.back() << ": " << out;
  }
  // The recording run without a subcommand still needs its file.
  status = run_to_exit(binary("rov_monitor"), {"--domain", "154"}, out);
  EXPECT_EQ(status.code, 2) << out;
  EXPECT_NE(out.find("--config is required"), std::string::npos) << out;
}

}  // namespace
}  // namespace rovsim::testing
