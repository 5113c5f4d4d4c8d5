#include "common/cpu_affinity.h"

#include <sched.h>
#include <sys/syscall.h>
#include <unistd.h>

#include <atomic>
#include <stdexcept>
#include <thread>

#include <gtest/gtest.h>

namespace rovsim {
namespace {

std::vector<int> affinity_of(pid_t tid) {
  cpu_set_t set;
  CPU_ZERO(&set);
  EXPECT_EQ(sched_getaffinity(tid, sizeof(set), &set), 0);
  std::vector<int> cpus;
  for (int cpu = 0; cpu < CPU_SETSIZE; ++cpu) {
    if (CPU_ISSET(cpu, &set)) cpus.push_back(cpu);
  }
  return cpus;
}

// Proves the taskset -c syntax is read (lists, ranges, any order, duplicates) and written back.
TEST(CpuAffinityTest, ListsAreReadAsTasksetReadsThem) {
  EXPECT_EQ(parse_cpu_list("0"), (std::vector<int>{0}));
  EXPECT_EQ(parse_cpu_list("3,1"), (std::vector<int>{1, 3}));
  EXPECT_EQ(parse_cpu_list("0-2,5,1"), (std::vector<int>{0, 1, 2, 5}));
  EXPECT_EQ(cpu_list_text({0, 1, 2, 5, 7, 8}), "0-2,5,7-8");
  EXPECT_EQ(cpu_list_text(parse_cpu_list("4")), "4");
}

// Proves a malformed list is refused with what is wrong in it, and a CPU beyond what a cpu_set_t
// holds is named.
TEST(CpuAffinityTest, MalformedListsSayWhatIsWrong) {
  for (const char* bad : {"", "x", "0,", "-1", "1-", "0;1", "1.5"}) {
    try {
      parse_cpu_list(bad);
      ADD_FAILURE() << "'" << bad << "' was read";
    } catch (const std::invalid_argument& e) {
      EXPECT_NE(std::string(e.what()).find("is not a CPU list like 0 or 0,2 or 0-3"),
                std::string::npos)
          << "'" << bad << "': " << e.what();
    }
  }
  auto message = [](const std::string& text) {
    try {
      parse_cpu_list(text);
    } catch (const std::invalid_argument& e) {
      return std::string(e.what());
    }
    return std::string("(read)");
  };
  EXPECT_EQ(message("3-1"), "'3-1' in '3-1' runs backwards");
  EXPECT_EQ(message("0,1024"), "CPU 1024 is beyond 1023");
  EXPECT_NE(message("99999").find("is not a CPU list"), std::string::npos);
}

// Proves the threads that were already running are moved too, and a thread started afterwards
// inherits the set.
TEST(CpuAffinityTest, EveryThreadRunsOnTheCpusGiven) {
  const std::vector<int> before = allowed_cpus();
  if (before.size() < 2) GTEST_SKIP() << "one CPU allowed: pinning to it would prove nothing";
  std::atomic<pid_t> earlier_tid{0};
  std::atomic<bool> stop{false};
  std::thread earlier([&] {
    earlier_tid = static_cast<pid_t>(syscall(SYS_gettid));
    while (!stop) std::this_thread::sleep_for(std::chrono::milliseconds(1));
  });
  struct Join {  // joins `earlier` however the test leaves
    std::atomic<bool>& stop;
    std::thread& thread;
    ~Join() {
      stop = true;
      thread.join();
    }
  } join{stop, earlier};
  while (earlier_tid == 0) std::this_thread::yield();

  const std::vector<int> one{before.back()};
  ASSERT_NO_THROW(run_on_cpus(one));
  EXPECT_EQ(affinity_of(0), one);
  EXPECT_EQ(affinity_of(earlier_tid), one) << "a thread started before was not moved";
  std::vector<int> later_affinity;
  std::thread later([&] { later_affinity = affinity_of(0); });
  later.join();
  EXPECT_EQ(later_affinity, one) << "a thread started after did not inherit the set";

  // Widening again is not run_on_cpus's job (it keeps to the CPUs the process was started on).
  cpu_set_t all;
  CPU_ZERO(&all);
  for (int cpu : before) CPU_SET(cpu, &all);
  ASSERT_EQ(sched_setaffinity(0, sizeof(all), &all), 0);
}

// Proves a CPU outside the process's set is refused, named with the set, and changes nothing.
TEST(CpuAffinityTest, ACpuThisProcessMayNotUseIsRefused) {
  const std::vector<int> before = allowed_cpus();
  try {
    run_on_cpus({CPU_SETSIZE - 1});
    FAIL() << "CPU " << CPU_SETSIZE - 1 << " was accepted";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("is not one this process may run on (" +
                                         cpu_list_text(before) + ")"),
              std::string::npos)
        << e.what();
  }
  EXPECT_EQ(allowed_cpus(), before) << "a refused set changed the affinity";
}

}  // namespace
}  // namespace rovsim
