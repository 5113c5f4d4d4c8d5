#include "sim/component_container.h"

#include <pthread.h>
#include <sys/resource.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cstdio>
#include <exception>
#include <thread>
#include <utility>

#include "common/cpu_affinity.h"
#include "common/log.h"
#include "common/periodic_loop.h"

namespace rovsim {

namespace {

// "v12/rov_plant" -> "v12/plant": the thread's name in top, perf and /proc (15 characters at
// most), so that a fleet's profile says which component's thread did what.
void name_thread(const std::string& component) {
  std::string name = component;
  const std::size_t rov = name.find("rov_");
  if (rov != std::string::npos) name.erase(rov, 4);
  pthread_setname_np(pthread_self(), name.substr(0, 15).c_str());
}

}  // namespace

struct ComponentContainer::Component {
  Component(std::string n, ConfigNode c, const DdsSettings& d, ClockMode k, Run r, bool f)
      : name(std::move(n)),
        config(std::move(c)),
        dds(d),
        clock(k),
        run(std::move(r)),
        finishes(f) {}
  std::string name;
  ConfigNode config;
  DdsSettings dds;
  ClockMode clock;
  Run run;
  bool finishes = false;
  std::unique_ptr<ShutdownSignal> stop;  // this component's own, new for each run
  std::thread thread;
  std::atomic<bool> done{false};
  int code = 0;
};

ComponentContainer::ComponentContainer(ShutdownSignal& process_signal)
    : process_signal_(process_signal) {
  const std::size_t cpus = std::max<std::size_t>(1, allowed_cpus().size());
  for (std::size_t i = 0; i < cpus; ++i) timers_.push_back(std::make_unique<SharedTimer>());
}

ComponentContainer::~ComponentContainer() {
  for (auto& c : components_) {
    if (c->stop != nullptr) c->stop->request();
    if (c->thread.joinable()) c->thread.join();
  }
}

void ComponentContainer::add(const std::string& name, ConfigNode config, const DdsSettings& dds,
                             ClockMode clock, Run run, bool finishes) {
  components_.push_back(
      std::make_unique<Component>(name, std::move(config), dds, clock, std::move(run), finishes));
  components_.back()->dds.request_rejoin = [this] { rejoin_ = true; };
}

int ComponentContainer::run(double timeout_s) {
  int code = run_once(timeout_s);
  for (int rejoins = 1; rejoin_ && !process_signal_.requested(); ++rejoins) {
    // A participant's start watch (common/secure_start_watch.h): every component runs again,
    // on new participants; the next rejoin waits twice as long.
    rejoin_ = false;
    double after_s = 0.0;
    for (auto& c : components_) {
      c->dds.security.rejoin_after_s *= 2.0;
      after_s = c->dds.security.rejoin_after_s;
    }
    log_line("running every component again on a new participant (rejoin %d; the next after %g s)",
             rejoins, after_s);
    code = run_once(timeout_s);
  }
  return code;
}

int ComponentContainer::run_once(double timeout_s) {
  constexpr auto kPoll = std::chrono::milliseconds(20);
  const auto started = std::chrono::steady_clock::now();
  const auto deadline = std::chrono::steady_clock::now() +
                        std::chrono::duration_cast<std::chrono::steady_clock::duration>(
                            std::chrono::duration<double>(timeout_s));
  for (auto& owned : components_) {
    Component* c = owned.get();
    c->stop = std::make_unique<ShutdownSignal>();
    c->done = false;
    c->code = 0;
    c->thread = std::thread([this, c] {
      name_thread(c->name);
      const LogNameScope as_component(c->name);
      SharedTimer* timer = timers_[c->dds.vehicle_id % timers_.size()].get();
      NodeContext context{c->name, c->config, c->dds, c->clock, *c->stop, timer};
      for (const auto& other : components_) {
        if (other->finishes && other->dds.domain_id == c->dds.domain_id &&
            other->dds.vehicle_id == c->dds.vehicle_id) {
          ++context.container_recorders;
        }
      }
      try {
        c->code = c->run(context);
      } catch (const ConfigError& e) {
        std::fprintf(stderr, "%s: %s\n", c->name.c_str(), e.what());
        c->code = kConfigErrorExitCode;
      } catch (const std::exception& e) {
        std::fprintf(stderr, "%s: %s\n", c->name.c_str(), e.what());
        c->code = 1;
      }
      c->done = true;
    });
  }
  bool any_finishing = false;
  for (const auto& c : components_) any_finishing = any_finishing || c->finishes;
  bool timed_out = false;
  while (!process_signal_.wait_for(kPoll) && !rejoin_) {
    if (!any_finishing && timeout_s > 0.0 && std::chrono::steady_clock::now() >= deadline) {
      log_line("timed out after %g s of wall time (no monitor here to end the run): stopping",
               timeout_s);
      timed_out = true;
      break;
    }
    bool finished = any_finishing;
    bool failed = false;
    for (const auto& c : components_) {
      if (c->finishes && !c->done) finished = false;
      if (c->done && c->code != 0) failed = true;
      if (c->done && !c->finishes && c->code == 0) failed = true;  // ended on its own: broken
    }
    if (finished || failed) break;
  }
  for (auto& c : components_) c->stop->request();
  int code = 0;
  for (auto& c : components_) {
    c->thread.join();
    if (rejoin_) continue;  // stopped to run again
    if (code == 0 && c->code != 0) {
      code = c->code;
      log_line("%s exited with %d: the container stops", c->name.c_str(), c->code);
    }
  }
  // The process's whole cost, every thread's (DDS's too): CPU time, and how often its threads
  // slept and were woken (voluntary context switches), a count that does not depend on the load.
  rusage usage{};
  getrusage(RUSAGE_SELF, &usage);
  const double cpu = process_cpu_seconds();
  const double wall =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count();
  // The shared timers' own wake-ups (each serves every task then due) and task calls.
  unsigned long long wakeups = 0, calls = 0;
  for (const auto& t : timers_) {
    wakeups += t->wakeups();
    calls += t->calls();
  }
  log_line(
      "%d components stopped after %.1f s of wall time: cpu %.2f s (%.1f %% of a core), %ld "
      "voluntary and %ld involuntary context switches; %zu timers: %llu wake-ups, %llu task "
      "calls",
      size(), wall, cpu, wall > 0.0 ? 100.0 * cpu / wall : 0.0, usage.ru_nvcsw, usage.ru_nivcsw,
      timers_.size(), wakeups, calls);
  return code == 0 && timed_out ? 1 : code;
}

}  // namespace rovsim
