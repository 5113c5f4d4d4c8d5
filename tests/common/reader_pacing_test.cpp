#include "common/reader_pacing.h"

#include <gtest/gtest.h>

namespace rovsim {
namespace {

TEST(ReaderPacingTest, NoBatchNeverPauses) {
  ReaderPacing pacing;
  EXPECT_EQ(pacing.pause_at(100.0), 0.0);
  pacing.returned(100.0);
  EXPECT_EQ(pacing.pause_at(101.0), 0.0);
}

// The first callback after the thread waited pauses up to the next multiple of the batch on
// the clock, so that the readers of a process wake together; it never pauses longer.
TEST(ReaderPacingTest, AWokenReaderPausesToTheNextGridPoint) {
  ReaderPacing pacing;
  pacing.set_batch(0.02);
  EXPECT_NEAR(pacing.pause_at(100.005), 0.015, 1e-9);  // the very first callback too
  pacing.returned(100.0201);
  EXPECT_NEAR(pacing.pause_at(100.0301), 0.0099, 1e-9);
  for (double now = 200.0; now < 200.1; now += 0.0013) {
    pacing.returned(now - 0.001);
    const double pause = pacing.pause_at(now);
    EXPECT_GT(pause, 0.0);
    EXPECT_LE(pause, 0.02);
  }
}

// Callbacks that follow each other without a wait in between take the backlog without pausing.
TEST(ReaderPacingTest, ABatchIsTakenWithoutPausing) {
  ReaderPacing pacing;
  pacing.set_batch(0.005);
  pacing.returned(50.0);
  EXPECT_EQ(pacing.pause_at(50.0 + 0.5 * ReaderPacing::kIdleGapS), 0.0);
  pacing.returned(50.00006);
  EXPECT_EQ(pacing.pause_at(50.00007), 0.0);
  EXPECT_GT(pacing.pause_at(50.00006 + 2 * ReaderPacing::kIdleGapS), 0.0);
}

}  // namespace
}  // namespace rovsim
