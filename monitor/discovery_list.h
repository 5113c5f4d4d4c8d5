// rov_monitor list: what DDS built-in discovery finds on the domain within --for seconds.
#pragma once

#include "common/node_main.h"

namespace rovsim {

struct ListOptions {
  double for_s = 3.0;  // [s] how long to listen before printing
};

void add_list_options(CLI::App& app, ListOptions& options);
// Listens, prints the participants and topics (render_discovery), returns 0.
int run_list(NodeContext& node, const ListOptions& options);

}  // namespace rovsim
