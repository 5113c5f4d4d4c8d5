// rov_sensors alone: its component (sensors/sensors_node.h, which lists its topics, keys and
// rates) in a process of its own.
#include "sensors/sensors_node.h"

int main(int argc, char** argv) {
  rovsim::exit_process(rovsim::node_main(argc, argv, rovsim::sensors_node()));
}
