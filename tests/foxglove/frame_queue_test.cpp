#include "foxglove/frame_queue.h"

#include <gtest/gtest.h>

#include "foxglove/rate_cap.h"

namespace rovsim::foxglove {
namespace {

// A full queue drops its oldest frame for the new one and counts it: a stalled client keeps
// the newest `capacity` frames.
TEST(FrameQueueTest, FullQueueDropsOldest) {
  FrameQueue q(3);
  for (int i = 0; i < 5; ++i) q.push() = std::to_string(i);
  EXPECT_EQ(q.size(), 3u);
  EXPECT_EQ(q.dropped(), 2u);
  EXPECT_EQ(q.pushed(), 5u);
  std::string sent;
  while (!q.empty()) {
    sent += q.front();
    q.release_front();
  }
  EXPECT_EQ(sent, "234");
}

// A frame's storage comes back on a later push (no allocation per frame once warm): the
// recycled string keeps its capacity.
TEST(FrameQueueTest, RecyclesStorage) {
  FrameQueue q(2);
  q.push().assign(1000, 'x');
  q.release_front();
  std::string& reused = q.push();
  EXPECT_GE(reused.capacity(), 1000u);
}

// A 250 Hz cap with 0.1 s bursts: a 200 Hz source passes whole, even with 3 ms of jitter; a
// 1000 Hz source for 1 s is thinned to 250 + the burst of 25 = 275; 0 admits everything.
TEST(RateCapTest, ThinsOnlyAboveTheCap) {
  constexpr double kCapHz = 250.0;
  constexpr double kBurstS = 0.1;
  RateCap cap(kCapHz, kBurstS);
  int admitted = 0;
  for (int i = 0; i < 200; ++i)
    admitted += cap.admit(i * 0.005 + (i % 2 == 0 ? 0.003 : 0.0)) ? 1 : 0;
  EXPECT_EQ(admitted, 200);
  RateCap fast(kCapHz, kBurstS);
  admitted = 0;
  for (int i = 0; i < 1000; ++i) admitted += fast.admit(10.0 + i * 0.001) ? 1 : 0;
  EXPECT_NEAR(admitted, 275, 1);
  RateCap none(0.0, kBurstS);
  admitted = 0;
  for (int i = 0; i < 10; ++i) admitted += none.admit(1.0) ? 1 : 0;
  EXPECT_EQ(admitted, 10);
}

}  // namespace
}  // namespace rovsim::foxglove
