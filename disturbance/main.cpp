// rov_disturbance alone: its component (disturbance/disturbance_node.h, which lists its topics,
// keys and rates) in a process of its own.
#include "disturbance/disturbance_node.h"

int main(int argc, char** argv) {
  rovsim::exit_process(rovsim::node_main(argc, argv, rovsim::disturbance_node()));
}
