// What every node's main() shares: the command line (--config, --domain, --vehicle, --secure,
// --clock, --cpus, --help), the CPUs it runs on (common/cpu_affinity.h), signal handling,
// loading the YAML file, and turning errors into exit codes:
//   0 clean stop, 1 runtime failure, 2 bad command line or bad configuration.
#pragma once

#include <functional>
#include <optional>
#include <string>
#include <vector>

#include <CLI/CLI.hpp>

#include "common/config.h"
#include "common/dds_participant.h"
#include "common/shutdown.h"

namespace rovsim {

class SharedTimer;

// clock: realtime — every node runs its own periodic loop on the wall clock, on the latest
// samples. clock: lockstep — the plant advances only when the commands for the current sim
// time have arrived, and the other nodes answer each state on the sim time it carries
// (deterministic, as fast as the loop goes).
enum class ClockMode { kRealtime, kLockstep };

struct NodeContext {
  std::string name;   // "rov_plant"
  ConfigNode config;  // the root of --config FILE
  DdsSettings dds;    // its `dds:` section with --domain / --vehicle applied
  ClockMode clock;    // its `clock:` key (realtime | lockstep); --clock overrides
  ShutdownSignal& shutdown;
  // In a container (rov_sim): the timer that runs every component's periodic loop
  // (common/shared_timer.h); nullptr in a process of its own, whose loops run on its threads.
  SharedTimer* timer = nullptr;
  // In a container: the recorders (monitors) it hosts for this component's vehicle. A real-time
  // plant holds t = 0 until they are ready (within start_wait_s), as a lockstep one waits for
  // lockstep.recorders: the container's bus gives a reader that subscribes late no history, so
  // a monitor that was not ready when sim time started would miss the run's first samples.
  int container_recorders = 0;
};

const char* to_string(ClockMode mode);

struct NodeSpec {
  std::string name;
  std::string description;                     // first line of --help
  std::function<void(CLI::App&)> add_options;  // extra options (may be empty)
  // Reads the config (throwing ConfigError on bad input) and runs until shutdown.
  std::function<int(NodeContext&)> run;
  // The loop topics it writes (topics::kState, …): a container that hosts it hands them to its
  // other components directly (common/local_bus.h).
  std::vector<const char*> loop_topics_written = {};
};

int node_main(int argc, char** argv, const NodeSpec& spec);

// A subcommand of a node (`rov_monitor echo TOPIC`). --config, --domain and --vehicle are
// accepted after it too; there --config is optional: without a file every key has its default
// (domain 0 unless --domain). The clock is realtime.
struct NodeCommand {
  std::string name;
  std::string description;
  std::function<void(CLI::App&)> add_options;  // its own options (may be empty)
  std::function<int(NodeContext&)> run;
};

// node_main with subcommands: with none on the command line, spec.run as above (--config
// required); an unknown one exits 2 naming the commands there are.
int node_main(int argc, char** argv, const NodeSpec& spec,
              const std::vector<NodeCommand>& commands);

}  // namespace rovsim
