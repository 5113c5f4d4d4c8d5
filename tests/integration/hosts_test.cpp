// Several hosts: the dds: keys that open the loop to a network (checked at load), discovery
// without multicast (initial peers, a Fast DDS discovery server) on loopback, and the loop split
// over two network namespaces joined by a veth pair. DDS domains 225-228.
#include <unistd.h>

#include <chrono>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <functional>
#include <set>
#include <sstream>
#include <thread>

#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include "common/dds_settings.h"
#include "tests/integration/process_group.h"

namespace rovsim::testing {
namespace {

const std::string kScenario = std::string(ROVSIM_SOURCE_DIR) + "/config/paper/";

// ---- DdsSettings: the several-hosts keys ----

DdsSettings dds_from(const std::string& yaml) {
  const ConfigNode root = ConfigNode::from_string(yaml, "hosts.yaml");
  DdsSettings s = DdsSettings::from_config(root.section("dds"));
  root.reject_unknown_keys();
  return s;
}

// The error message of loading `yaml`, "" if it loads.
std::string load_error(const std::string& yaml) {
  try {
    dds_from(yaml);
  } catch (const ConfigError& e) {
    return e.what();
  }
  return "";
}

// Without the new keys nothing changes: loopback only, multicast, simple discovery.
TEST(DdsHostSettingsTest, DefaultsStayLoopbackWithMulticast) {
  const DdsSettings s = dds_from("dds: {domain_id: 3}\n");
  EXPECT_TRUE(s.loopback_only);
  EXPECT_TRUE(s.interfaces.empty());
  EXPECT_TRUE(s.initial_peers.empty());
  EXPECT_TRUE(s.multicast_discovery);
  EXPECT_TRUE(s.discovery_server.ip.empty());
  EXPECT_FALSE(s.data_sharing);
}

// Interfaces, peers with and without a port and a discovery server are read as written.
TEST(DdsHostSettingsTest, ReadsInterfacesPeersAndServer) {
  DdsSettings s = dds_from(
      "dds:\n  loopback_only: false\n  interfaces: [169.254.77.1]\n"
      "  initial_peers: [\"169.254.77.2\", \"127.0.0.1:7412\"]\n  multicast_discovery: false\n");
  ASSERT_EQ(s.interfaces, std::vector<std::string>{"169.254.77.1"});
  ASSERT_EQ(s.initial_peers.size(), 2u);
  EXPECT_EQ(s.initial_peers[0].ip, "169.254.77.2");
  EXPECT_EQ(s.initial_peers[0].port, 0);
  EXPECT_EQ(s.initial_peers[1].ip, "127.0.0.1");
  EXPECT_EQ(s.initial_peers[1].port, 7412);
  EXPECT_FALSE(s.multicast_discovery);

  s = dds_from("dds: {discovery_server: \"127.0.0.1:11811\", discovery_server_id: 2}\n");
  EXPECT_EQ(s.discovery_server.ip, "127.0.0.1");
  EXPECT_EQ(s.discovery_server.port, 11811);
  EXPECT_EQ(s.discovery_server_id, 2);
}

// Every bad value is refused at load with the file, the key and what is wrong.
TEST(DdsHostSettingsTest, RejectsBadValuesNamingFileAndKey) {
  const std::pair<const char*, const char*> cases[] = {
      {"dds: {initial_peers: [\"10.0.0\"]}", "key 'dds.initial_peers': '10.0.0' is not IPV4"},
      {"dds: {initial_peers: [\"127.0.0.1:0\"]}", "key 'dds.initial_peers': '127.0.0.1:0'"},
      {"dds: {initial_peers: [\"127.0.0.1:70000\"]}", "key 'dds.initial_peers'"},
      {"dds: {initial_peers: [\"127.0.0.1:\"]}", "key 'dds.initial_peers'"},
      {"dds: {initial_peers: \"127.0.0.1\"}", "key 'dds.initial_peers': expected a list"},
      {"dds: {initial_peers: [[1]]}", "key 'dds.initial_peers': element 0 is a list"},
      // Loopback only means loopback only: a remote peer needs loopback_only: false.
      {"dds: {initial_peers: [\"169.254.77.2\"]}", "is not a loopback address; set loopback_only"},
      {"dds: {interfaces: [169.254.77.1]}", "key 'dds.interfaces': applies only with"},
      {"dds: {loopback_only: false, interfaces: [eth0]}", "'eth0' is not an IPv4 address"},
      {"dds: {discovery_server: \"127.0.0.1\"}", "key 'dds.discovery_server': '127.0.0.1' is not"},
      {"dds: {discovery_server: \"10.1.2.3:11811\"}", "is not a loopback address"},
      {"dds: {discovery_server: \"127.0.0.1:1\", initial_peers: [\"127.0.0.1\"]}",
       "takes no initial_peers"},
      {"dds: {discovery_server_id: 256}", "key 'dds.discovery_server_id': must be in [0, 255]"},
      {"dds: {multicast_discovery: false}", "key 'dds.multicast_discovery': false needs"},
      // Memory is shared on one host only, and never with security.
      {"dds: {data_sharing: true, loopback_only: false}",
       "key 'dds.data_sharing': true needs loopback_only: true"},
      {"dds: {data_sharing: true, security: {dir: /tmp}}",
       "key 'dds.data_sharing': true cannot go with security"},
      {"dds: {data_sharing: 1.5}", "key 'dds.data_sharing'"},
  };
  for (const auto& [yaml, expected] : cases) {
    const std::string error = load_error(yaml);
    EXPECT_NE(error.find(std::string("hosts.yaml: ")), std::string::npos) << yaml << ": " << error;
    EXPECT_NE(error.find(expected), std::string::npos) << yaml << ": " << error;
  }
}

// A process given a bad peer exits 2 before it starts, naming the file and the key.
TEST(DdsHostSettingsTest, ProcessRefusesABadPeer) {
  const std::string dir = fresh_dir("hosts_bad_peer");
  const std::string config =
      scenario_copy(dir, "controller", "dds", "{initial_peers: [\"localhost\"]}");
  std::string out;
  const ExitStatus status = run_to_exit(binary("rov_controller"), {"--config", config}, out);
  EXPECT_TRUE(status.exited && status.code == 2) << out;
  EXPECT_NE(out.find(config + ": key 'dds.initial_peers': 'localhost' is not IPV4"),
            std::string::npos)
      << out;
}

// ---- the loop over real Fast DDS ----

// The UDP ports bound in this network namespace (IPv4, /proc/net/udp).
std::vector<int> bound_udp_ports() {
  std::istringstream in(read_file("/proc/net/udp"));
  std::string line;
  std::getline(in, line);  // header
  std::vector<int> ports;
  while (std::getline(in, line)) {
    std::istringstream fields(line);
    std::string slot, local;
    fields >> slot >> local;  // "0100007F:F8A2"
    const std::size_t colon = local.find(':');
    if (colon != std::string::npos)
      ports.push_back(std::stoi(local.substr(colon + 1), nullptr, 16));
  }
  return ports;
}

std::string bound_ports_text() {
  std::string text;
  for (int port : bound_udp_ports()) text += std::to_string(port) + " ";
  return text;
}

bool is_bound(int port) {
  const std::vector<int> ports = bound_udp_ports();
  return std::find(ports.begin(), ports.end(), port) != ports.end();
}

// RTPS well-known ports (PB 7400, DG 250, d0 0, d1 10, PG 2).
int multicast_discovery_port(int domain) {
  return 7400 + 250 * domain;
}
int unicast_discovery_port(int domain, int participant) {
  return 7400 + 250 * domain + 10 + 2 * participant;
}

// How many UDP ports are bound in `domain`'s block of unicast ports (participants 0..31, a
// discovery and a data port each). Each participant binds at least one.
int bound_unicast_ports(int domain) {
  int n = 0;
  for (int port : bound_udp_ports()) {
    const int first = unicast_discovery_port(domain, 0);
    n += port >= first && port < first + 2 * DdsSettings::kInitialPeerParticipants ? 1 : 0;
  }
  return n;
}

bool wait_for(const std::function<bool()>& condition, double timeout_s) {
  const auto deadline = std::chrono::steady_clock::now() +
                        std::chrono::milliseconds(static_cast<int>(timeout_s * 1000));
  while (!condition()) {
    if (std::chrono::steady_clock::now() > deadline) return false;
    std::this_thread::sleep_for(std::chrono::milliseconds(50));
  }
  return true;
}

// `binary args`, run by `prefix` (e.g. `ip netns exec NS`) unless it is empty.
struct Command {
  std::string program;
  std::vector<std::string> args;
};
Command command(const std::vector<std::string>& prefix, const std::string& binary,
                const std::vector<std::string>& args) {
  if (prefix.empty()) return {binary, args};
  Command c{prefix[0], std::vector<std::string>(prefix.begin() + 1, prefix.end())};
  c.args.push_back(binary);
  c.args.insert(c.args.end(), args.begin(), args.end());
  return c;
}

// `rov_monitor list --config FILE --for 2`, run again until it names who publishes and who
// subscribes the command topics or timeout_s have passed; the last listing. How soon a
// short-lived participant completes discovery depends on the machine's load (at a load
// average of 15 on 2 cores one listening second was sometimes not enough): what it lists is
// what is checked.
std::string list_until_loop_seen(const std::vector<std::string>& prefix, const std::string& config,
                                 double timeout_s = 60.0) {
  const auto loop_seen = [](const std::string& out) {
    return out.find("publishers:  rov_controller\n    subscribers: rov_allocator") !=
               std::string::npos &&
           out.find("publishers:  rov_allocator\n    subscribers: rov_plant") != std::string::npos;
  };
  const auto deadline = std::chrono::steady_clock::now() +
                        std::chrono::milliseconds(static_cast<int>(timeout_s * 1000));
  std::string out;
  do {
    const Command list =
        command(prefix, binary("rov_monitor"), {"list", "--for", "2", "--config", config});
    const ExitStatus status = run_to_exit(list.program, list.args, out);
    if (!(status.exited && status.code == 0)) break;
    if (loop_seen(out)) return out;
  } while (std::chrono::steady_clock::now() < deadline);
  ADD_FAILURE() << "rov_monitor list never saw the loop:\n" << out;
  return out;
}

// One process of the loop: its name ("plant"), its config and what runs it (e.g. `ip netns
// exec NS`; empty: directly).
struct LoopProcess {
  std::string name;
  std::string config;
  std::vector<std::string> prefix;
};

constexpr double kDuration = 15.0;  // [s] sim time: 10 s settling, 5 s scored

// Runs the five processes in lockstep (the point here is discovery; a lockstep loop tracks as
// the real-time one does, ComposedLoopTest, in seconds instead of 15) until the monitor has
// recorded kDuration. The four of the loop start first and `before_recording` is called: the
// plant holds t = 0 until a recorder is ready (LockstepTest.AFrozenRecorderHoldsThePlant…), so
// the loop stands there, discovered, as long as it takes to list it. Then the monitor starts
// and `while_recording` is called. Returns the monitor's summary.
nlohmann::json run_loop(const std::string& dir, const std::vector<LoopProcess>& loop,
                        const std::function<void()>& before_recording,
                        const std::function<void()>& while_recording = {}) {
  ProcessGroup group;
  std::vector<int> index(loop.size(), -1);
  const auto start = [&](std::size_t i) {
    const LoopProcess& p = loop[i];
    std::vector<std::string> args = {"--config", p.config, "--clock", "lockstep"};
    if (p.name == "monitor") {
      for (const std::string& a :
           {std::string("--duration"), std::to_string(kDuration), std::string("--timeout"),
            std::string("120"), std::string("--summary"), dir + "/summary.json"}) {
        args.push_back(a);
      }
    }
    const Command c = command(p.prefix, binary("rov_" + p.name), args);
    index[i] = group.start(c.program, c.args, dir + "/" + p.name + ".log");
  };
  std::size_t monitor = loop.size();
  for (std::size_t i = 0; i < loop.size(); ++i) {
    if (loop[i].name == "monitor") {
      monitor = i;
    } else {
      start(i);
    }
  }
  if (before_recording) before_recording();
  EXPECT_LT(monitor, loop.size()) << "no monitor in the loop";
  if (monitor == loop.size()) return nlohmann::json::object();
  start(monitor);
  if (while_recording) while_recording();
  const ExitStatus monitor_exit = group.wait(index[monitor], 150.0);
  group.stop_all();
  EXPECT_TRUE(monitor_exit.exited && monitor_exit.code == 0) << read_file(dir + "/monitor.log");
  for (std::size_t i = 0; i < loop.size(); ++i) {
    EXPECT_TRUE(group.status(index[i]).exited && group.status(index[i]).code == 0)
        << loop[i].name << " did not stop cleanly:\n"
        << read_file(dir + "/" + loop[i].name + ".log");
  }
  const std::string summary = read_file(dir + "/summary.json");
  if (summary.empty()) return nlohmann::json::object();
  return nlohmann::json::parse(summary);
}

// Within 1.0 % on every axis, as closed_loop_dds_test on one host, with the states recorded.
void expect_tracks(const nlohmann::json& summary) {
  SCOPED_TRACE(summary.dump(2));
  ASSERT_TRUE(summary.contains("max_rel_error_pct"));
  for (const char* axis : {"x", "y", "z"}) {
    EXPECT_LE(summary["max_rel_error_pct"][axis].get<double>(), 1.0) << axis;
  }
  EXPECT_GE(summary["samples"]["state"].get<int>(), 0.95 * 200 * kDuration);
}

std::vector<LoopProcess> loop_with_dds(const std::string& dir, const std::string& dds) {
  std::vector<LoopProcess> loop;
  for (const char* name : {"controller", "allocator", "monitor", "disturbance", "plant"}) {
    loop.push_back({name, scenario_copy(dir, name, "dds", dds), {}});
  }
  return loop;
}

// Multicast off, every participant announced by unicast to 127.0.0.1's discovery ports: the
// five processes find each other, track, and rov_monitor list sees them; no participant ever
// listens on the domain's multicast discovery port.
TEST(InitialPeersTest, LoopDiscoversAndTracksWithoutMulticast) {
  constexpr int kDomain = 225;
  const std::string dir = fresh_dir("hosts_initial_peers");
  const std::string dds =
      "{domain_id: 225, multicast_discovery: false, initial_peers: [\"127.0.0.1\"]}";
  ASSERT_FALSE(is_bound(multicast_discovery_port(kDomain))) << "domain 225 is in use";
  const nlohmann::json summary = run_loop(
      dir, loop_with_dds(dir, dds), [&] { list_until_loop_seen({}, dir + "/monitor.yaml"); },
      [&] {
        // The five participants' unicast ports are bound (the check sees Fast DDS's sockets),
        // the multicast discovery port is not.
        EXPECT_TRUE(wait_for([&] { return bound_unicast_ports(kDomain) >= 5; }, 20.0))
            << bound_ports_text();
        EXPECT_FALSE(is_bound(multicast_discovery_port(kDomain)));
      });
  expect_tracks(summary);
}

// Fast DDS's shared-memory files in /dev/shm (fastrtps_*, sem.fastrtps_*).
std::set<std::string> shm_files() {
  std::set<std::string> files;
  std::error_code error;
  for (const auto& entry : std::filesystem::directory_iterator("/dev/shm", error)) {
    const std::string name = entry.path().filename().string();
    if (name.find("fastrtps_") != std::string::npos) files.insert(name);
  }
  return files;
}

// A Fast DDS discovery server (`fastdds discovery`) on 127.0.0.1, the five processes its
// clients: they track, rov_monitor list (a super client) sees the whole loop, and no one
// listens on the multicast discovery port.
TEST(DiscoveryServerTest, ClientsTrackAndListSeesTheLoop) {
  constexpr int kDomain = 226;
  // Inside domain 226's port block (63900-64149), above every participant's ports.
  constexpr int kServerPort = 64100;
  const std::string fastdds = "/usr/bin/fastdds";
  if (!std::filesystem::exists(fastdds)) GTEST_SKIP() << "no " << fastdds << " (fastdds-tools)";
  const std::string dir = fresh_dir("hosts_discovery_server");
  ASSERT_FALSE(is_bound(kServerPort)) << "port " << kServerPort << " is in use";
  // UDP only, like the loop's own participants: with Fast DDS's default transports the server
  // left its shared-memory port files in /dev/shm after it stopped.
  const std::set<std::string> shm_before = shm_files();
  const std::string profile = dir + "/server-udp-only.xml";
  std::ofstream(profile) << R"(<?xml version="1.0" encoding="UTF-8"?>
<profiles xmlns="http://www.eprosima.com/XMLSchemas/fastRTPS_Profiles">
  <transport_descriptors>
    <transport_descriptor><transport_id>udp</transport_id><type>UDPv4</type></transport_descriptor>
  </transport_descriptors>
  <participant profile_name="udp_only_server" is_default_profile="true">
    <rtps>
      <builtin><discovery_config><discoveryProtocol>SERVER</discoveryProtocol></discovery_config></builtin>
      <userTransports><transport_id>udp</transport_id></userTransports>
      <useBuiltinTransports>false</useBuiltinTransports>
    </rtps>
  </participant>
</profiles>
)";
  ProcessGroup server;
  server.start(
      fastdds,
      {"discovery", "-i", "0", "-l", "127.0.0.1", "-p", std::to_string(kServerPort), "-x", profile},
      dir + "/server.log");
  ASSERT_TRUE(wait_for([&] { return is_bound(kServerPort); }, 20.0))
      << read_file(dir + "/server.log");

  const std::string dds =
      "{domain_id: 226, discovery_server: \"127.0.0.1:" + std::to_string(kServerPort) + "\"}";
  const nlohmann::json summary = run_loop(
      dir, loop_with_dds(dir, dds), [&] { list_until_loop_seen({}, dir + "/monitor.yaml"); },
      [&] {
        EXPECT_TRUE(wait_for([&] { return bound_unicast_ports(kDomain) >= 5; }, 20.0))
            << bound_ports_text();
        EXPECT_FALSE(is_bound(multicast_discovery_port(kDomain)));
      });
  expect_tracks(summary);
  server.stop_all();
  EXPECT_TRUE(server.status(0).exited) << read_file(dir + "/server.log");
  EXPECT_EQ(shm_files(), shm_before) << "fastrtps files left in /dev/shm";
}

// ---- two hosts: network namespaces joined by a veth pair ----

std::string ip_binary() {
  for (const char* path : {"/usr/sbin/ip", "/sbin/ip", "/usr/bin/ip", "/bin/ip"}) {
    if (std::filesystem::exists(path)) return path;
  }
  return "";
}

// Two network namespaces, "hosts" A (169.254.77.1) and B (169.254.77.2), joined by a veth
// pair, each with lo up and a multicast route over the veth. Removed again on destruction
// (deleting a namespace deletes its end of the veth, and with it the pair).
class TwoHosts {
 public:
  static constexpr const char* kAddressA = "169.254.77.1";
  static constexpr const char* kAddressB = "169.254.77.2";

  // multicast_route: a route for 224.0.0.0/4 over the veth on each host (without one, no
  // multicast leaves a host).
  explicit TwoHosts(bool multicast_route) : multicast_route_(multicast_route) {
    const std::string id = std::to_string(getpid());
    ns_a_ = "rovsim-hosts-" + id + "-a";
    ns_b_ = "rovsim-hosts-" + id + "-b";
    veth_a_ = "rvh" + id + "a";  // at most 15 characters
    veth_b_ = "rvh" + id + "b";
  }
  ~TwoHosts() { remove(); }
  TwoHosts(const TwoHosts&) = delete;
  TwoHosts& operator=(const TwoHosts&) = delete;

  // Creates everything; on failure returns the failing command and its output.
  std::string create() {
    const std::vector<std::vector<std::string>> commands = {
        {"netns", "add", ns_a_},
        {"netns", "add", ns_b_},
        {"link", "add", veth_a_, "netns", ns_a_, "type", "veth", "peer", "name", veth_b_, "netns",
         ns_b_},
        {"-n", ns_a_, "addr", "add", std::string(kAddressA) + "/24", "dev", veth_a_},
        {"-n", ns_b_, "addr", "add", std::string(kAddressB) + "/24", "dev", veth_b_},
        {"-n", ns_a_, "link", "set", "lo", "up"},
        {"-n", ns_b_, "link", "set", "lo", "up"},
        {"-n", ns_a_, "link", "set", veth_a_, "up"},
        {"-n", ns_b_, "link", "set", veth_b_, "up"},
        {"-n", ns_a_, "route", "add", "224.0.0.0/4", "dev", veth_a_},
        {"-n", ns_b_, "route", "add", "224.0.0.0/4", "dev", veth_b_},
    };
    for (const auto& args : commands) {
      if (args[0] == "netns") created_ = true;
      if (args[2] == "route" && !multicast_route_) continue;
      std::string out;
      const ExitStatus status = run_to_exit(ip_binary(), args, out);
      if (!(status.exited && status.code == 0)) {
        std::string line = "ip";
        for (const auto& a : args) line += " " + a;
        return line + ": " + out;
      }
    }
    // A veth end is "state UP" (IFF_RUNNING) a moment after both ends are set up, and until
    // then Fast DDS leaves its address out: "All whitelist interfaces were filtered out".
    const auto running = [&](const std::string& ns, const std::string& veth) {
      std::string out;
      run_to_exit(ip_binary(), {"-n", ns, "link", "show", "dev", veth}, out);
      return out.find("state UP") != std::string::npos;
    };
    if (!wait_for([&] { return running(ns_a_, veth_a_) && running(ns_b_, veth_b_); }, 10.0)) {
      return "the veth pair never came up";
    }
    return "";
  }

  // `ip netns exec NS`, to put before a command.
  std::vector<std::string> exec_in_a() const { return {ip_binary(), "netns", "exec", ns_a_}; }
  std::vector<std::string> exec_in_b() const { return {ip_binary(), "netns", "exec", ns_b_}; }

  struct Counters {
    long long rx_packets = -1;
    long long tx_packets = -1;
  };
  // The packet counters of A's end of the veth (`ip -n A -s link show dev VETH`).
  Counters veth_a_counters() const {
    std::string out;
    run_to_exit(ip_binary(), {"-n", ns_a_, "-s", "link", "show", "dev", veth_a_}, out);
    Counters c;
    std::istringstream in(out);
    std::string line;
    while (std::getline(in, line)) {
      const bool rx = line.find("RX:") != std::string::npos;
      const bool tx = line.find("TX:") != std::string::npos;
      if (!rx && !tx) continue;
      std::string numbers;
      std::getline(in, numbers);
      long long bytes = 0, packets = 0;
      std::istringstream(numbers) >> bytes >> packets;
      (rx ? c.rx_packets : c.tx_packets) = packets;
    }
    return c;
  }

 private:
  void remove() {
    if (!created_) return;
    std::string out;
    for (const std::string& ns : {ns_a_, ns_b_})
      run_to_exit(ip_binary(), {"netns", "del", ns}, out);
  }

  bool multicast_route_;
  std::string ns_a_, ns_b_, veth_a_, veth_b_;
  bool created_ = false;
};

// Plant and disturbance generator on host A, controller, allocator and monitor on host B,
// each process on its host's veth address only, discovery as `discovery` says (a flow map's
// keys, with SELF and OTHER for the two hosts' addresses): the run tracks within 1.0 % as on
// one host, rov_monitor list on B sees the loop, and the samples crossed the veth both ways.
void expect_split_loop_tracks(TwoHosts& hosts, const std::string& dir, int domain,
                              const std::string& discovery) {
  const auto dds_on = [&](const std::string& self, const std::string& other) {
    std::string keys = discovery;
    for (const auto& [name, value] : {std::pair{"SELF", self}, std::pair{"OTHER", other}}) {
      for (std::size_t at; (at = keys.find(name)) != std::string::npos;)
        keys.replace(at, std::strlen(name), value);
    }
    return "{domain_id: " + std::to_string(domain) + ", loopback_only: false, interfaces: [\"" +
           self + "\"]" + (keys.empty() ? "" : ", " + keys) + "}";
  };
  std::vector<LoopProcess> loop;
  for (const char* name : {"controller", "allocator", "monitor"}) {
    loop.push_back(
        {name, scenario_copy(dir, name, "dds", dds_on(TwoHosts::kAddressB, TwoHosts::kAddressA)),
         hosts.exec_in_b()});
  }
  for (const char* name : {"disturbance", "plant"}) {
    loop.push_back(
        {name, scenario_copy(dir, name, "dds", dds_on(TwoHosts::kAddressA, TwoHosts::kAddressB)),
         hosts.exec_in_a()});
  }
  const TwoHosts::Counters before = hosts.veth_a_counters();
  ASSERT_GE(before.rx_packets, 0) << "cannot read the veth's counters";
  const nlohmann::json summary = run_loop(dir, loop, [&] {
    // rov_monitor list on host B sees the plant on host A subscribe thrust_cmd.
    list_until_loop_seen(hosts.exec_in_b(), dir + "/monitor.yaml");
  });
  const TwoHosts::Counters after = hosts.veth_a_counters();
  const long long sent = after.tx_packets - before.tx_packets;
  const long long received = after.rx_packets - before.rx_packets;
  std::printf("veth of host A: %lld packets sent, %lld received\n", sent, received);
  expect_tracks(summary);
  // A sends each state to two readers on B (controller, monitor) and receives each thrust
  // command, 200 Hz for at least kDuration: at least 80 % of that. Measured in one 16 s run:
  // 10099 sent, 6247 received (multicast); heartbeats and acknowledgements make up the rest.
  EXPECT_GE(sent, 0.8 * 2 * 200 * kDuration);
  EXPECT_GE(received, 0.8 * 200 * kDuration);
}

#define SKIP_UNLESS_NAMESPACES(hosts)                                           \
  if (geteuid() != 0) GTEST_SKIP() << "needs root for ip netns and veth pairs"; \
  if (ip_binary().empty()) GTEST_SKIP() << "no ip command (iproute2)";          \
  if (const std::string failure = (hosts).create(); !failure.empty()) {         \
    GTEST_SKIP() << "cannot make network namespaces: " << failure;              \
  }

// Discovery by multicast over the veth (a multicast route on each host).
TEST(TwoHostsTest, LoopSplitOverTwoNamespacesTracks) {
  TwoHosts hosts(true);  // declared before anything that runs in it, so it is removed last
  SKIP_UNLESS_NAMESPACES(hosts);
  expect_split_loop_tracks(hosts, fresh_dir("hosts_two_namespaces"), 227, "");
}

// No multicast route and multicast discovery off: each process finds the others through the
// initial peers of both hosts' addresses.
TEST(TwoHostsTest, InitialPeersFindTheOtherHostWithoutMulticast) {
  TwoHosts hosts(false);
  SKIP_UNLESS_NAMESPACES(hosts);
  expect_split_loop_tracks(hosts, fresh_dir("hosts_two_namespaces_peers"), 228,
                           "multicast_discovery: false, initial_peers: [\"SELF\", \"OTHER\"]");
}

}  // namespace
}  // namespace rovsim::testing
