// rov_foxglove alone: its component (foxglove/foxglove_node.h lists its topics, keys and rates)
// in a process of its own.
#include "foxglove/foxglove_node.h"

int main(int argc, char** argv) {
  rovsim::exit_process(rovsim::node_main(argc, argv, rovsim::foxglove_node()));
}
