#include "monitor/topic_activity.h"

#include <stdexcept>

#include <gtest/gtest.h>

namespace rovsim {
namespace {

using Clock = TopicActivityTracker::Clock;
using std::chrono::milliseconds;

constexpr double kRateToleranceHz = 1e-9;

// A 200 Hz topic polled at 5 Hz shows 200 Hz: the rate spans the last whole second of polls.
TEST(TopicActivityTest, RateOverTheWindow) {
  TopicActivity state;
  state.name = "rovsim/state";
  TopicActivityTracker tracker({state}, 1.0);
  const Clock::time_point t0{};
  std::vector<TopicActivity> out;
  int sample = 0;
  for (int poll = 1; poll <= 10; ++poll) {  // polls at 0.2, 0.4, …, 2.0 s
    const Clock::time_point now = t0 + milliseconds(200 * poll);
    for (; t0 + milliseconds(5 * sample) <= now; ++sample) {
      tracker.arrived(0, t0 + milliseconds(5 * sample));
    }
    out = tracker.activity(now);
  }
  // At 2.0 s the window starts at the 1.0 s poll: samples 201..401, i.e. 200 in 1.0 s.
  EXPECT_NEAR(out[0].rate_hz, 200.0, kRateToleranceHz);
  EXPECT_EQ(out[0].samples, 401u);
  EXPECT_DOUBLE_EQ(out[0].age_s, 0.0);
}

// Age counts from the last sample; a periodic topic goes stale after stale_after_s, or when
// never heard; an event topic (stale_after_s 0) never does.
TEST(TopicActivityTest, AgeAndStaleness) {
  TopicActivity loop, command;
  loop.name = "rovsim/thrust_cmd";
  command.name = "rovsim/disturbance_cmd";
  command.stale_after_s = 0.0;
  TopicActivityTracker tracker({loop, command});
  const Clock::time_point t0{};
  std::vector<TopicActivity> out = tracker.activity(t0);
  EXPECT_LT(out[0].age_s, 0.0);
  EXPECT_TRUE(out[0].stale());
  EXPECT_FALSE(out[1].stale());

  tracker.arrived(0, t0 + milliseconds(100));
  out = tracker.activity(t0 + milliseconds(400));
  EXPECT_NEAR(out[0].age_s, 0.3, 1e-9);
  EXPECT_FALSE(out[0].stale());
  out = tracker.activity(t0 + milliseconds(1600));
  EXPECT_TRUE(out[0].stale()) << "1.5 s since the last sample";
  EXPECT_FALSE(out[1].stale());
}

// A window that is not > 0 is refused with its value.
TEST(TopicActivityTest, RejectsEmptyWindow) {
  EXPECT_THROW(TopicActivityTracker({}, 0.0), std::invalid_argument);
}

}  // namespace
}  // namespace rovsim
