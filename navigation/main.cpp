// rov_navigator alone: its component (navigation/navigator_node.h, which lists its topics, keys
// and rates) in a process of its own.
#include "navigation/navigator_node.h"

int main(int argc, char** argv) {
  rovsim::exit_process(rovsim::node_main(argc, argv, rovsim::navigator_node()));
}
