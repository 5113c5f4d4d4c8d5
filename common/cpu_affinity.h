// Which CPUs a process runs on (the `cpus` key of every process's file, --cpus on its command
// line), in the list syntax of `taskset -c`: "0", "0,2", "0-3,6".
//
// Set before the node starts its DDS participant, so that every thread Fast DDS starts inherits
// it. Why a user would (docs/performance.md): on a small virtual machine
// waking a thread on an idle CPU costs tens of microseconds, and a lockstep loop wakes one at
// every hop; with the four loop processes on one CPU and the monitor on another every hop wakes
// a thread on a CPU that is already running.
#pragma once

#include <string>
#include <vector>

namespace rovsim {

// "0-2,5" → {0, 1, 2, 5}, sorted, no duplicates. Throws std::invalid_argument saying what is
// wrong ("" is wrong too: no CPU).
std::vector<int> parse_cpu_list(const std::string& text);
// {0, 1, 2, 5} → "0-2,5".
std::string cpu_list_text(const std::vector<int>& cpus);

// The CPUs this process may run on now (sched_getaffinity).
std::vector<int> allowed_cpus();

// Restricts every thread of this process, and every thread started from now on, to `cpus`.
// Throws std::invalid_argument if one of them is not in allowed_cpus(). Call it before any
// thread but the caller starts threads (a thread started while it runs may keep the old set).
void run_on_cpus(const std::vector<int>& cpus);

}  // namespace rovsim
