#include "monitor/sample_queue.h"

#include <string>
#include <thread>
#include <vector>

#include <gtest/gtest.h>

namespace rovsim {
namespace {

struct Position {
  int value;
};
struct Label {
  std::string text;
};
using Queue = SampleQueue<Position, Label>;

std::string describe(const Queue::Item& item) {
  if (const auto* p = std::get_if<Position>(&item)) return "p" + std::to_string(p->value);
  return std::get<Label>(item).text;
}

// Samples of both kinds come out in the order they went in, on the worker's thread.
TEST(SampleQueueTest, KeepsTheArrivalOrderAcrossKinds) {
  std::vector<std::string> seen;
  std::thread::id worker;
  Queue queue(
      [&](const Queue::Item& item) {
        seen.push_back(describe(item));
        worker = std::this_thread::get_id();
      },
      0.001);
  std::vector<std::string> expected;
  for (int i = 0; i < 500; ++i) {
    queue.push(Position{i});
    expected.push_back("p" + std::to_string(i));
    if (i % 7 == 0) {
      queue.push(Label{"l" + std::to_string(i)});
      expected.push_back("l" + std::to_string(i));
    }
  }
  queue.flush();
  EXPECT_EQ(seen, expected);
  EXPECT_NE(worker, std::this_thread::get_id());
}

// stop() handles everything already queued, however long the wake period; later pushes are
// dropped.
TEST(SampleQueueTest, StopHandlesWhatIsQueuedAndDropsLaterSamples) {
  int handled = 0;
  Queue queue([&](const Queue::Item&) { ++handled; }, 60.0);
  for (int i = 0; i < 10; ++i) queue.push(Position{i});  // fewer than kWakeAt: no wake-up
  queue.stop();
  EXPECT_EQ(handled, 10);
  queue.push(Position{99});
  queue.stop();
  EXPECT_EQ(handled, 10);
}

// flush() returns once the worker has handled every earlier sample, without waiting for the
// wake period.
TEST(SampleQueueTest, FlushDoesNotWaitForTheWakePeriod) {
  int handled = 0;
  Queue queue([&](const Queue::Item&) { ++handled; }, 60.0);
  queue.push(Position{1});
  const auto start = std::chrono::steady_clock::now();
  queue.flush();
  EXPECT_EQ(handled, 1);
  EXPECT_LT(std::chrono::steady_clock::now() - start, std::chrono::seconds(30));
}

// Several producers: every sample is handled once, each producer's in its own order.
TEST(SampleQueueTest, SeveralProducersLoseNothing) {
  constexpr int kProducers = 4;
  constexpr int kEach = 20000;
  std::vector<std::vector<int>> by_producer(kProducers);
  Queue queue(
      [&](const Queue::Item& item) {
        const int v = std::get<Position>(item).value;
        by_producer[v / kEach].push_back(v % kEach);
      },
      0.001);
  std::vector<std::thread> producers;
  for (int p = 0; p < kProducers; ++p) {
    producers.emplace_back([&queue, p] {
      for (int i = 0; i < kEach; ++i) queue.push(Position{p * kEach + i});
    });
  }
  for (auto& t : producers) t.join();
  queue.stop();
  for (int p = 0; p < kProducers; ++p) {
    ASSERT_EQ(static_cast<int>(by_producer[p].size()), kEach);
    for (int i = 0; i < kEach; ++i) ASSERT_EQ(by_producer[p][i], i);
  }
}

// wake_every_s = 0: each sample is handled inside push(), on the caller's thread.
TEST(SampleQueueTest, InlineQueueHandlesOnTheCallersThread) {
  std::vector<std::string> seen;
  std::thread::id handler_thread;
  Queue queue(
      [&](const Queue::Item& item) {
        seen.push_back(describe(item));
        handler_thread = std::this_thread::get_id();
      },
      0.0);
  queue.push(Position{3});
  EXPECT_EQ(seen, std::vector<std::string>{"p3"});
  EXPECT_EQ(handler_thread, std::this_thread::get_id());
  queue.push(Label{"x"});
  EXPECT_EQ(seen, (std::vector<std::string>{"p3", "x"}));
  queue.stop();
  queue.push(Position{4});
  EXPECT_EQ(seen.size(), 2u);
}

}  // namespace
}  // namespace rovsim
