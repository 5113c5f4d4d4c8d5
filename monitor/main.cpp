// rov_monitor — watches every topic, shows the loop live, records it and scores the run; and
// `echo` / `list` to look at a running system.
//
//   rov_monitor --config FILE [--duration S] [--timeout S] [--csv DIR] [--summary FILE]
//     in:   rovsim/state, rovsim/wrench_cmd, rovsim/thrust_cmd, rovsim/disturbance,
//           rovsim/controller_status (every sample: KEEP_ALL readers)
//     out:  rovsim/recorder_progress, for a lockstep plant (monitor_run.cpp); a dashboard on a
//           terminal, a line a second otherwise; --csv DIR writes one CSV per topic,
//           --summary FILE the metrics JSON
//     keys: cpus, duration_s, display_hz, settle_after_s, progress_every_s,
//           data_sharing_batch.{realtime_s,lockstep_s}, vehicle_file, continuity.*, dds.*
//     The run is every sample with 0 < t <= duration: the CSVs record it and the metrics score
//     it (at t = 0 the plant holds while the loop starts). --duration S stops after S seconds
//     of sim time, once every sample of the run has arrived (each topic has delivered one
//     past S, or fallen silent).
//   rov_monitor echo TOPIC [--count N]    each sample of one topic as text (topic_echo.h)
//   rov_monitor list [--for S]            participants, topics and types DDS discovery finds
//   rov_monitor vehicles [--for S]        every vehicle on the domain, a line each per second
//   echo and list take --domain, --vehicle and an optional --config (its dds: section).
#include "common/node_main.h"
#include "monitor/discovery_list.h"
#include "monitor/monitor_run.h"
#include "monitor/topic_echo.h"
#include "monitor/vehicle_watch.h"

using namespace rovsim;

int main(int argc, char** argv) {
  static MonitorOptions monitor;
  static EchoOptions echo;
  static ListOptions list;
  static VehiclesOptions vehicles;
  const NodeSpec spec{"rov_monitor", "watches, records and scores every rovsim topic",
                      [](CLI::App& app) { add_monitor_options(app, monitor); },
                      [](NodeContext& node) { return run_monitor(node, monitor); }};
  const std::vector<NodeCommand> commands = {
      {"echo", "print each sample of one topic, like ros2 topic echo",
       [](CLI::App& app) { add_echo_options(app, echo); },
       [](NodeContext& node) { return run_echo(node, echo); }},
      {"list", "print the participants, topics and types found by DDS discovery",
       [](CLI::App& app) { add_list_options(app, list); },
       [](NodeContext& node) { return run_list(node, list); }},
      {"vehicles", "print every vehicle on the domain, a line each per second",
       [](CLI::App& app) { add_vehicles_options(app, vehicles); },
       [](NodeContext& node) { return run_vehicles(node, vehicles); }},
  };
  exit_process(node_main(argc, argv, spec, commands));
}
