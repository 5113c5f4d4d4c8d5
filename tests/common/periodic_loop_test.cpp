// PeriodicLoop alone and on a SharedTimer (common/shared_timer.h, issue 32): loops of one rate on
// one timer share its wake-ups, a tick that waits for its input holds no thread, and a loop ends
// on a stop request or when its tick says so.
#include "common/periodic_loop.h"

#include <gtest/gtest.h>

#include <atomic>
#include <chrono>
#include <future>
#include <stdexcept>
#include <thread>

namespace rovsim {
namespace {

using Clock = std::chrono::steady_clock;
// [s] far longer than any wait a test below expects: a run() that has not returned by then hangs.
constexpr auto kHang = std::chrono::seconds(20);

// Runs `loop` on a thread of its own (a component's), returning when run() returns.
std::future<void> start(PeriodicLoop& loop, PeriodicLoop::Tick tick) {
  return std::async(std::launch::async, [&loop, tick] { loop.run(tick); });
}

// Two loops of one rate on one timer: after their first ticks, their deadlines lie on the same
// grid, so most wake-ups of the timer serve both (alone, each tick would be a wake-up of its own).
TEST(SharedTimerTest, LoopsOfOneRateShareTheWakeUps) {
  SharedTimer timer;
  ShutdownSignal stop_a, stop_b;
  PeriodicLoop a(200.0, stop_a, &timer), b(200.0, stop_b, &timer);
  std::atomic<int> ticks_a{0}, ticks_b{0};
  auto run_a = start(a, [&] { return ++ticks_a < 40; });
  std::this_thread::sleep_for(std::chrono::milliseconds(2));  // off the other's phase
  auto run_b = start(b, [&] { return ++ticks_b < 40; });
  ASSERT_EQ(run_a.wait_for(kHang), std::future_status::ready);
  ASSERT_EQ(run_b.wait_for(kHang), std::future_status::ready);
  EXPECT_EQ(a.stats().ticks + b.stats().ticks, 78u);  // the last tick of each said stop
  EXPECT_EQ(timer.calls(), 80u);
  // 80 calls: shared wake-ups leave about 40 (plus the first ticks, and a wake-up here and
  // there that one loop's overrun took off the grid); separate ones would be 80.
  EXPECT_LT(timer.wakeups(), 60u) << timer.calls() << " calls";
}

// A tick that waits for its input (ready() false) parks its loop until input_arrived() or the end
// of its wait; the timer meanwhile serves the other loops.
TEST(SharedTimerTest, AWaitingTickHoldsNoThread) {
  SharedTimer timer;
  ShutdownSignal stop_waiting, stop_other;
  PeriodicLoop waiting(100.0, stop_waiting, &timer), other(200.0, stop_other, &timer);
  std::atomic<bool> input{false};
  std::atomic<int> waiting_ticks{0}, other_ticks{0};
  auto run_waiting = std::async(std::launch::async, [&] {
    waiting.run([&] { return ++waiting_ticks < 1; }, [&] { return input.load(); },
                [] { return Clock::now() + std::chrono::seconds(600); });  // only a wake ends it
  });
  auto run_other = start(other, [&] { return ++other_ticks < 20; });
  ASSERT_EQ(run_other.wait_for(kHang), std::future_status::ready);
  EXPECT_EQ(other_ticks, 20);
  EXPECT_EQ(waiting_ticks, 0);  // still waiting for its input
  input = true;
  waiting.input_arrived();
  ASSERT_EQ(run_waiting.wait_for(kHang), std::future_status::ready);
  EXPECT_EQ(waiting_ticks, 1);
}

// Alone, the same wait holds the loop's own thread until the input comes.
TEST(PeriodicLoopTest, AloneATickWaitsForItsInput) {
  ShutdownSignal stop;
  PeriodicLoop loop(100.0, stop);
  std::atomic<bool> input{false};
  std::atomic<int> ticks{0};
  auto run = std::async(std::launch::async, [&] {
    loop.run([&] { return ++ticks < 1; }, [&] { return input.load(); },
             [] { return Clock::now() + std::chrono::seconds(600); });
  });
  EXPECT_EQ(run.wait_for(std::chrono::milliseconds(50)), std::future_status::timeout);
  EXPECT_EQ(ticks, 0);
  input = true;
  loop.input_arrived();
  ASSERT_EQ(run.wait_for(kHang), std::future_status::ready);
  EXPECT_EQ(ticks, 1);
}

// A wait whose end has passed no longer holds the tick (the plant steps anyway).
TEST(SharedTimerTest, AWaitEndsAtItsEnd) {
  SharedTimer timer;
  ShutdownSignal stop;
  PeriodicLoop loop(200.0, stop, &timer);
  std::atomic<int> ticks{0};
  auto run = std::async(std::launch::async, [&] {
    loop.run([&] { return ++ticks < 3; }, [] { return false; },
             [] { return Clock::now() + std::chrono::milliseconds(1); });
  });
  ASSERT_EQ(run.wait_for(kHang), std::future_status::ready);
  EXPECT_EQ(ticks, 3);
}

// A stop request ends run() at once, even with the loop's next deadline far off; the timer then
// calls it no more.
TEST(SharedTimerTest, AStopEndsTheLoopAtOnce) {
  SharedTimer timer;
  ShutdownSignal stop;
  PeriodicLoop slow(0.01, stop, &timer);  // a tick every 100 s
  std::atomic<int> ticks{0};
  auto run = start(slow, [&] { return ++ticks > 0; });
  while (ticks == 0) std::this_thread::sleep_for(std::chrono::milliseconds(1));
  stop.request();
  ASSERT_EQ(run.wait_for(kHang), std::future_status::ready);
  EXPECT_EQ(ticks, 1);
  EXPECT_EQ(timer.calls(), 1u);
}

// A tick that runs three periods long is an overrun, and the ticks it missed are skipped, not
// run back to back: as alone.
TEST(SharedTimerTest, ALateTickIsAnOverrunAndTheMissedTicksAreSkipped) {
  for (const bool shared : {false, true}) {
    SharedTimer timer;
    ShutdownSignal stop;
    PeriodicLoop loop(100.0, stop, shared ? &timer : nullptr);
    std::atomic<int> ticks{0};
    const auto begin = Clock::now();
    loop.run([&] {
      if (++ticks == 2) std::this_thread::sleep_for(std::chrono::milliseconds(35));
      return Clock::now() - begin < std::chrono::milliseconds(100);
    });
    EXPECT_GE(loop.stats().overruns, 1u) << (shared ? "shared" : "alone");
    // 100 ms at 100 Hz is 10 ticks; the 35 ms tick costs at least two of them.
    EXPECT_LE(ticks, 9) << (shared ? "shared" : "alone");
  }
}

// A stop that comes while a late tick runs (its next deadline then lies in the past) ends the
// loop, and the timer goes on serving the others: a removed task is never due again (a container
// of 100 vehicles once hung at its stop, its timer spinning on such a task).
TEST(SharedTimerTest, AStopDuringALateTickEndsTheLoop) {
  SharedTimer timer;
  ShutdownSignal stop, stop_other;
  PeriodicLoop late(200.0, stop, &timer), other(200.0, stop_other, &timer);
  std::atomic<bool> in_tick{false};
  auto run_late = start(late, [&] {
    in_tick = true;
    std::this_thread::sleep_for(std::chrono::milliseconds(30));  // six periods: an overrun
    return true;
  });
  while (!in_tick) std::this_thread::sleep_for(std::chrono::milliseconds(1));
  stop.request();
  ASSERT_EQ(run_late.wait_for(kHang), std::future_status::ready);
  std::atomic<int> other_ticks{0};
  auto run_other = start(other, [&] { return ++other_ticks < 5; });
  ASSERT_EQ(run_other.wait_for(kHang), std::future_status::ready);
  EXPECT_EQ(other_ticks, 5);
}

// A tick that throws on the shared timer ends its loop and throws from run(), on the
// component's thread, as alone (the container then stops cleanly); the timer serves the others.
TEST(SharedTimerTest, ATickThatThrowsEndsItsLoopNotTheTimer) {
  for (const bool shared : {false, true}) {
    SharedTimer timer;
    ShutdownSignal stop_thrower, stop_other;
    PeriodicLoop thrower(200.0, stop_thrower, shared ? &timer : nullptr);
    PeriodicLoop other(200.0, stop_other, &timer);
    std::atomic<int> other_ticks{0};
    auto run_other = start(other, [&] { return ++other_ticks < 20; });
    int ticks = 0;
    EXPECT_THROW(thrower.run([&]() -> bool {
      if (++ticks == 3) throw std::runtime_error("checkpoint: disk full");
      return true;
    }),
                 std::runtime_error)
        << (shared ? "shared" : "alone");
    EXPECT_EQ(ticks, 3);
    ASSERT_EQ(run_other.wait_for(kHang), std::future_status::ready);
    EXPECT_EQ(other_ticks, 20);
  }
}

}  // namespace
}  // namespace rovsim
