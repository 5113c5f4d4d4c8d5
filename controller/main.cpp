// rov_controller alone: its component (controller/controller_node.h, which lists its topics, keys
// and rates) in a process of its own.
#include "controller/controller_node.h"

int main(int argc, char** argv) {
  rovsim::exit_process(rovsim::node_main(argc, argv, rovsim::controller_node()));
}
