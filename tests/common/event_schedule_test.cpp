#include "common/event_schedule.h"

#include <gtest/gtest.h>

#include <string>
#include <vector>

namespace rovsim {
namespace {

using Schedule = EventSchedule<int>;

// Every event handed out at `t`, by command.
std::vector<int> due(Schedule& schedule, double t) {
  std::vector<int> out;
  while (const Schedule::Event* e = schedule.take_due(t)) out.push_back(e->command);
  return out;
}

// Events come out in order of at_s, whatever the order given.
TEST(EventScheduleTest, SortsByTime) {
  Schedule s({{20.0, 3, "c"}, {5.0, 1, "a"}, {12.0, 2, "b"}});
  EXPECT_EQ(s.events()[0].text, "a");
  EXPECT_EQ(due(s, 100.0), (std::vector<int>{1, 2, 3}));
}

// An event is due at the first sample with t >= at_s, not before, and only once.
TEST(EventScheduleTest, ExactlyOnceAtTheFirstSampleReachingIt) {
  Schedule s({{5.0, 7, "x"}});
  EXPECT_TRUE(due(s, 4.98).empty());
  EXPECT_EQ(due(s, 5.0), (std::vector<int>{7}));
  EXPECT_TRUE(due(s, 5.0).empty());  // the same sample again (a lockstep resend)
  EXPECT_TRUE(due(s, 5.02).empty());
  EXPECT_EQ(s.applied(), 1u);
}

// t = 1000 steps of 5 ms summed is 4.999999999999... s: the event at 5 s still lands on it.
TEST(EventScheduleTest, RoundingOfSimTimeDoesNotDelayAnEvent) {
  double t = 0.0;
  for (int i = 0; i < 1000; ++i) t += 0.005;
  ASSERT_NE(t, 5.0);  // the premise: the sum is not exactly 5
  Schedule s({{5.0, 1, "x"}});
  EXPECT_EQ(due(s, t), (std::vector<int>{1}));
}

// Equal times keep the order given (a stable sort), all at the same sample.
TEST(EventScheduleTest, TiesKeepFileOrder) {
  Schedule s({{3.0, 1, "a"}, {1.0, 0, "z"}, {3.0, 2, "b"}, {3.0, 3, "c"}});
  EXPECT_EQ(due(s, 3.0), (std::vector<int>{0, 1, 2, 3}));
}

// A first sample later than some at_s (an event at 0, a node that starts late) gets every
// event already due, in order; later events wait for their time.
TEST(EventScheduleTest, EventsBeforeTheFirstSampleComeAtIt) {
  Schedule s({{0.0, 1, "a"}, {0.01, 2, "b"}, {2.0, 3, "c"}});
  EXPECT_EQ(due(s, 0.02), (std::vector<int>{1, 2}));
  EXPECT_EQ(due(s, 2.0), (std::vector<int>{3}));
}

// Two copies fed the same sample times hand out the same events at the same times.
TEST(EventScheduleTest, Deterministic) {
  const std::vector<Schedule::Event> events{{0.5, 1, ""}, {0.5, 2, ""}, {1.27, 3, ""}};
  std::vector<std::pair<double, int>> runs[2];
  for (auto& run : runs) {
    Schedule s(events);
    for (int k = 0; k <= 100; ++k) {
      const double t = k * 0.02;
      for (const int c : due(s, t)) run.emplace_back(t, c);
    }
  }
  EXPECT_EQ(runs[0], runs[1]);
  ASSERT_EQ(runs[0].size(), 3u);
  EXPECT_DOUBLE_EQ(runs[0][2].first, 1.28);  // the first 20 ms sample >= 1.27 s
}

// A negative or non-finite time is refused, naming the event.
TEST(EventScheduleTest, RefusesBadTimes) {
  EXPECT_THROW(Schedule({{-1.0, 1, ""}}), std::invalid_argument);
  EXPECT_THROW(Schedule({{0.0, 1, ""}, {std::nan(""), 2, ""}}), std::invalid_argument);
  EXPECT_THROW(Schedule({{HUGE_VAL, 1, ""}}), std::invalid_argument);
  EXPECT_TRUE(Schedule().empty());
}

}  // namespace
}  // namespace rovsim
