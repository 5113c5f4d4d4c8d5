// rov_allocator alone: its component (allocator/allocator_node.h, which lists its topics, keys and
// rates) in a process of its own.
#include "allocator/allocator_node.h"

int main(int argc, char** argv) {
  rovsim::exit_process(rovsim::node_main(argc, argv, rovsim::allocator_node()));
}
