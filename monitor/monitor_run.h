// rov_monitor without a subcommand: watches every topic, shows the loop live, records it and
// scores the run (see main.cpp for topics and keys).
#pragma once

#include <string>

#include "common/node_main.h"

namespace rovsim {

struct MonitorOptions {
  double duration_s = -1.0;  // < 0: monitor.yaml's duration_s; 0: until Ctrl-C
  double timeout_s = 0.0;    // wall-clock limit; 0: none
  std::string csv_dir;
  std::string summary_path;
  std::string mcap_path;  // --mcap FILE: the record as MCAP (monitor/topic_mcap.h)
};

// --duration, --timeout, --csv, --summary, --mcap.
void add_monitor_options(CLI::App& app, MonitorOptions& options);
// 0 when the duration was reached or on Ctrl-C, 1 on --timeout.
int run_monitor(NodeContext& node, MonitorOptions options);

}  // namespace rovsim
