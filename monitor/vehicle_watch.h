// rov_monitor vehicles: watches every vehicle on the domain at once
// (docs/fleets-hosts-vendors.md "Several vehicles"): it finds them by discovery (their state
// topics' names) and prints one line per vehicle each second, for --for seconds or until Ctrl-C.
#pragma once

#include "common/node_main.h"

namespace rovsim {

struct VehiclesOptions {
  double for_s = 0.0;  // [s] 0: until Ctrl-C
};

void add_vehicles_options(CLI::App& app, VehiclesOptions& options);
int run_vehicles(NodeContext& node, const VehiclesOptions& options);

}  // namespace rovsim
