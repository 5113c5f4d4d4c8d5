// The floor a lockstep tick starts from: a bare ring of three processes over Fast DDS with the
// loop's own types and QoS (common/topic_endpoints.h, TopicQos::kLoop), without any of the
// loop's work. P0 writes a VehicleState, P1 answers it with a WrenchCommand from its listener
// callback, P2 that with a ThrusterCommand, and P0, in its callback, times the lap and writes
// the next state. Prints p50 / p99 / max per lap and laps per second (a measurement, not a test).
//
//   dds_ring_benchmark [--laps N] [--warmup N] [--domain D] [--data-sharing | --in-process]
//
// --data-sharing: the three processes share memory (dds.data_sharing), as the loop does with it.
// --in-process: the three in one process, as rov_sim composes the loop (run_in_process_ring).
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <condition_variable>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <mutex>
#include <string>
#include <thread>
#include <vector>

#include "common/topic_endpoints.h"

namespace rovsim {
namespace {

using Clock = std::chrono::steady_clock;

// [s] P0 writes the lap's state again if no answer came this long after it (discovery, loss).
constexpr double kResendS = 0.1;

volatile sig_atomic_t g_stop = 0;
void on_signal(int) {
  g_stop = 1;
}

bool g_data_sharing = false;  // --data-sharing

DdsSettings ring_settings(int domain) {
  DdsSettings s;
  s.domain_id = domain;
  s.data_sharing = g_data_sharing;
  return s;
}

// P1 (the controller's place) answers each state with a wrench, P2 (the allocator's) each
// wrench with a thrust command, from their reader callbacks.
class ControllerHop {
 public:
  explicit ControllerHop(DdsParticipant& participant)
      : writer_(participant, topics::kWrenchCommand, TopicQos::kLoop),
        reader_(participant, topics::kState, TopicQos::kLoop, [this](const msg::VehicleState& s) {
          out_.sim_time(s.sim_time());
          out_.state_seq(s.seq());
          writer_.write(out_);
        }) {}

 private:
  TopicWriter<msg::WrenchCommandPubSubType> writer_;
  msg::WrenchCommand out_;
  TopicReader<msg::VehicleStatePubSubType> reader_;
};

class AllocatorHop {
 public:
  explicit AllocatorHop(DdsParticipant& participant)
      : writer_(participant, topics::kThrustCommand, TopicQos::kLoop),
        reader_(participant, topics::kWrenchCommand, TopicQos::kLoop,
                [this](const msg::WrenchCommand& s) {
                  out_.sim_time(s.sim_time());
                  out_.wrench_seq(s.seq());
                  out_.state_seq(s.state_seq());
                  writer_.write(out_);
                }) {
    out_.scale(1.0);
    out_.thrust().assign(8, 0.0);  // the paper's vehicle: the loop's sample size
    out_.saturated().assign(8, false);
  }

 private:
  TopicWriter<msg::ThrusterCommandPubSubType> writer_;
  msg::ThrusterCommand out_;
  TopicReader<msg::WrenchCommandPubSubType> reader_;
};

// A child process holding one hop until SIGTERM.
template <typename Hop>
void run_hop(int domain, const char* name) {
  DdsParticipant participant(ring_settings(domain), name);
  Hop hop(participant);
  while (!g_stop) std::this_thread::sleep_for(std::chrono::milliseconds(20));
}

struct RingResult {
  std::vector<double> laps_us;
  double wall_s = 0.0;
  int resends = 0;
};

// P0 (the plant's place): warmup + laps laps, each started by the previous one's answer.
RingResult run_plant_hop(int domain, int warmup, int laps) {
  DdsParticipant participant(ring_settings(domain), "ring_p0");
  TopicWriter<msg::VehicleStatePubSubType> writer(participant, topics::kState, TopicQos::kLoop);
  std::mutex mutex;
  std::condition_variable done_cv;
  msg::VehicleState state;
  state.thrust().assign(8, 0.0);  // the paper's vehicle
  std::uint64_t waiting_seq = 0;  // seq of the state the current lap waits an answer to
  int lap = 0;
  Clock::time_point lap_start, timed_start;
  RingResult result;
  result.laps_us.reserve(laps);
  bool done = false;
  auto write_state = [&] {  // with mutex held
    state.sim_time(lap);
    waiting_seq = writer.written();  // TopicWriter numbers its samples 0, 1, 2, …
    lap_start = Clock::now();
    writer.write(state);
  };
  TopicReader<msg::ThrusterCommandPubSubType> reader(
      participant, topics::kThrustCommand, TopicQos::kLoop, [&](const msg::ThrusterCommand& s) {
        const auto now = Clock::now();
        std::lock_guard<std::mutex> lock(mutex);
        if (done || s.state_seq() != waiting_seq) return;  // a stale answer
        if (lap >= warmup) {
          result.laps_us.push_back(
              std::chrono::duration<double, std::micro>(now - lap_start).count());
        }
        ++lap;
        if (lap == warmup) timed_start = now;
        if (lap == warmup + laps) {
          result.wall_s = std::chrono::duration<double>(now - timed_start).count();
          done = true;
          done_cv.notify_all();
          return;
        }
        write_state();
      });
  std::unique_lock<std::mutex> lock(mutex);
  write_state();
  while (!done && !g_stop) {
    const std::uint64_t seq = waiting_seq;
    if (done_cv.wait_for(lock, std::chrono::duration<double>(kResendS)) ==
            std::cv_status::timeout &&
        !done && waiting_seq == seq) {
      if (lap > 0) ++result.resends;  // before the first answer it is discovery, not loss
      write_state();
    }
  }
  return result;
}

// --in-process: the three hops in this process, as rov_sim hosts the loop (dds.composed: one
// shared participant, best-effort volatile readers). Delivery is then a call inside write(),
// so the lap is timed around P0's write, and the next lap starts when it returns (answering
// from the callback would nest one call deeper per lap).
RingResult run_in_process_ring(int domain, int warmup, int laps) {
  DdsSettings settings = ring_settings(domain);
  settings.composed = true;
  DdsParticipant p0(settings, "ring_p0"), p1(settings, "ring_p1"), p2(settings, "ring_p2");
  ControllerHop controller(p1);
  AllocatorHop allocator(p2);
  TopicWriter<msg::VehicleStatePubSubType> writer(p0, topics::kState, TopicQos::kLoop);
  msg::VehicleState state;
  state.thrust().assign(8, 0.0);
  std::uint64_t waiting_seq = 0;
  bool answered = false;
  TopicReader<msg::ThrusterCommandPubSubType> reader(
      p0, topics::kThrustCommand, TopicQos::kLoop,
      [&](const msg::ThrusterCommand& s) { answered = answered || s.state_seq() == waiting_seq; });
  RingResult result;
  result.laps_us.reserve(laps);
  Clock::time_point timed_start;
  for (int lap = 0; lap < warmup + laps && !g_stop;) {
    state.sim_time(lap);
    waiting_seq = writer.written();
    answered = false;
    const auto start = Clock::now();
    writer.write(state);
    const auto end = Clock::now();
    if (!answered) {  // not matched yet
      std::this_thread::sleep_for(std::chrono::milliseconds(1));
      continue;
    }
    if (lap >= warmup) {
      result.laps_us.push_back(std::chrono::duration<double, std::micro>(end - start).count());
    }
    if (++lap == warmup) timed_start = end;
    if (lap == warmup + laps)
      result.wall_s = std::chrono::duration<double>(end - timed_start).count();
  }
  return result;
}

// P1 and P2 in child processes, forked before any DDS object exists so that each builds its own
// participant; P0 here.
RingResult run_ring_of_processes(int domain, int warmup, int laps) {
  std::vector<pid_t> children;
  for (auto hop : {&run_hop<ControllerHop>, &run_hop<AllocatorHop>}) {
    const pid_t pid = fork();
    if (pid == 0) {
      hop(domain, children.empty() ? "ring_p1" : "ring_p2");
      std::exit(0);
    }
    children.push_back(pid);
  }
  const RingResult r = run_plant_hop(domain, warmup, laps);
  for (pid_t pid : children) kill(pid, SIGTERM);
  for (pid_t pid : children) waitpid(pid, nullptr, 0);
  return r;
}

double percentile(std::vector<double> v, double p) {
  if (v.empty()) return 0.0;
  std::sort(v.begin(), v.end());
  return v[std::min(v.size() - 1, static_cast<size_t>(p * static_cast<double>(v.size())))];
}

}  // namespace
}  // namespace rovsim

int main(int argc, char** argv) {
  using namespace rovsim;
  int laps = 5000, warmup = 500, domain = 180;
  const char* usage =
      "usage: dds_ring_benchmark [--laps N] [--warmup N] [--domain D] [--data-sharing | "
      "--in-process]\n";
  bool in_process = false;
  for (int i = 1; i < argc; ++i) {
    const std::string key = argv[i];
    if (key == "--data-sharing") {
      g_data_sharing = true;
    } else if (key == "--in-process") {
      in_process = true;
    } else if (i + 1 < argc && key == "--laps") {
      laps = std::atoi(argv[++i]);
    } else if (i + 1 < argc && key == "--warmup") {
      warmup = std::atoi(argv[++i]);
    } else if (i + 1 < argc && key == "--domain") {
      domain = std::atoi(argv[++i]);
    } else {
      std::fputs(usage, stderr);
      return 2;
    }
  }
  if (laps <= 0 || warmup < 0 || (in_process && g_data_sharing)) {
    std::fputs(usage, stderr);
    return 2;
  }
  signal(SIGTERM, on_signal);
  signal(SIGINT, on_signal);
  const RingResult r = in_process ? run_in_process_ring(domain, warmup, laps)
                                  : run_ring_of_processes(domain, warmup, laps);
  if (r.laps_us.size() != static_cast<size_t>(laps)) {
    std::fprintf(stderr, "stopped after %zu of %d laps\n", r.laps_us.size(), laps);
    return 1;
  }
  if (in_process) {
    std::printf(
        "ring in 1 process (3 components, one participant), %d laps: p50 %.1f us, p99 %.1f us, "
        "max %.0f us per lap; %.0f laps/s\n",
        laps, percentile(r.laps_us, 0.5), percentile(r.laps_us, 0.99), percentile(r.laps_us, 1.0),
        laps / r.wall_s);
  } else {
    std::printf(
        "ring of 3 processes, %d laps: p50 %.0f us, p99 %.0f us, max %.0f us per lap; "
        "%.0f laps/s; %d resends\n",
        laps, percentile(r.laps_us, 0.5), percentile(r.laps_us, 0.99), percentile(r.laps_us, 1.0),
        laps / r.wall_s, r.resends);
  }
  return 0;
}
