// rov_plant alone: its component (plant/plant_node.h, which lists its topics, keys and rates)
// in a process of its own.
#include "plant/plant_node.h"

int main(int argc, char** argv) {
  rovsim::exit_process(rovsim::node_main(argc, argv, rovsim::plant_node()));
}
