// Tests of common/input_watchdog.h: trips once after the timeout, clears once when fed again,
// never trips before the first sample.
#include "common/input_watchdog.h"

#include <cmath>

#include <gtest/gtest.h>

namespace rovsim {
namespace {

using Change = InputWatchdog::Change;

// Fed every 5 ms (200 Hz) it never trips; 0.25 s without a sample against a 0.2 s timeout trips
// it once; the next sample clears it once.
TEST(InputWatchdogTest, TripsOnceAndClearsOnce) {
  InputWatchdog w(0.2);
  double t = 0.0;
  for (; t < 1.0; t += 0.005) {
    w.feed(t);
    EXPECT_EQ(w.check(t + 0.001), Change::kNone) << t;
  }
  const double last = t - 0.005;
  EXPECT_EQ(w.check(last + 0.2), Change::kNone);  // exactly the timeout: still fresh
  EXPECT_EQ(w.check(last + 0.2001), Change::kTripped);
  EXPECT_EQ(w.check(last + 0.5), Change::kNone);  // reported once
  EXPECT_TRUE(w.tripped());
  EXPECT_NEAR(w.age(last + 0.5), 0.5, 1e-12);
  w.feed(last + 0.6);
  EXPECT_EQ(w.check(last + 0.6), Change::kCleared);
  EXPECT_EQ(w.check(last + 0.61), Change::kNone);
  EXPECT_FALSE(w.tripped());
  EXPECT_EQ(w.trips(), 1);
}

// A node that starts before its peers waits; it does not raise a failsafe for an input that
// never came.
TEST(InputWatchdogTest, DoesNotTripBeforeTheFirstSample) {
  InputWatchdog w(0.1);
  EXPECT_EQ(w.check(100.0), Change::kNone);
  EXPECT_FALSE(w.tripped());
  EXPECT_FALSE(w.ever_fed());
}

TEST(InputWatchdogTest, RefusesANonPositiveTimeout) {
  EXPECT_THROW(InputWatchdog(0.0), std::invalid_argument);
  EXPECT_THROW(InputWatchdog(-1.0), std::invalid_argument);
  EXPECT_THROW(InputWatchdog{std::nan("")}, std::invalid_argument);
}

}  // namespace
}  // namespace rovsim
