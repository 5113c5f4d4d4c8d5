// monitor/settle_tracker.h on its own, for what RunMetrics' reorder window hides: a sample that
// arrives after later ones.
#include "monitor/settle_tracker.h"

#include <optional>

#include <gtest/gtest.h>

namespace rovsim {
namespace {

// Proves a late sample outside the band is kept although an earlier exit is larger: in time
// order x is 50 % off at 0 s, inside at 1 s and 2 s, and 3 % off at 1.5 s (arriving last), so
// the error is inside for good only from 2 s (the 2 % band, A = 1 m). The earlier, larger exit
// makes the late one redundant only if it came at or after it (scripts/mutate's settle case).
TEST(SettleTrackerTest, ALateSmallExitIsNotHiddenByAnEarlierLargerOne) {
  SettleTracker tracker(2.0);
  const Vector3d amplitude(1.0, 1.0, 1.0);
  tracker.add(0.0, Vector3d(0.5, 0.0, 0.0), amplitude);
  tracker.add(1.0, Vector3d::Zero(), amplitude);
  tracker.add(2.0, Vector3d::Zero(), amplitude);
  EXPECT_EQ(tracker.settle_time(amplitude), std::optional<double>(1.0));
  tracker.add(1.5, Vector3d(0.03, 0.0, 0.0), amplitude);
  EXPECT_EQ(tracker.settle_time(amplitude), std::optional<double>(2.0));
}

}  // namespace
}  // namespace rovsim
