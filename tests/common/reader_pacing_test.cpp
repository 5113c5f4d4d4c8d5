#include "common/reader_pacing.h"

#include <cmath>

#include <gtest/gtest.h>

namespace rovsim {
namespace {

// [s] a few ulps of a system-clock time (~1.8e9 s) as a double.
constexpr double kClockTol = 1e-6;
constexpr double kNow = 1.8e9;  // [s] a system-clock time

// Proves batch 0 (the default, and the value that turns batching off) never pauses.
TEST(ReaderPacingTest, NoBatchNeverPauses) {
  ReaderPacing pacing;
  EXPECT_FALSE(pacing.batching());
  EXPECT_EQ(pacing.pause_for(kNow, kNow), 0.0);
  pacing.set_batch(0.0);
  EXPECT_EQ(pacing.pause_for(kNow + 1.0, kNow + 1.0), 0.0);
}

// Proves a fresh sample pauses its reader up to the next multiple of the batch on the clock
// (the readers of one process then wake together), never longer than one batch.
TEST(ReaderPacingTest, AFreshSamplePausesToTheNextGridPoint) {
  constexpr double kBatch = 0.02;
  ReaderPacing pacing;
  pacing.set_batch(kBatch);
  EXPECT_TRUE(pacing.batching());
  for (double now = kNow; now < kNow + 0.1; now += 0.0013) {
    const double pause = pacing.pause_for(now, now - 0.5 * ReaderPacing::kFreshS);
    EXPECT_GT(pause, 0.0);
    EXPECT_LE(pause, kBatch);
    // It ends on the grid: (now + pause) is a whole number of batches.
    const double phase = std::fmod(now + pause, kBatch);
    EXPECT_TRUE(phase < kClockTol || kBatch - phase < kClockTol) << "ends " << phase << " s off";
  }
}

// Proves a sample that waited (written during a pause, or one the reader fell behind on) is
// taken at once: the batch that gathered is taken back to back.
TEST(ReaderPacingTest, AGatheredBatchIsTakenWithoutPausing) {
  ReaderPacing pacing;
  pacing.set_batch(0.005);
  EXPECT_EQ(pacing.pause_for(kNow, kNow - 1.01 * ReaderPacing::kFreshS), 0.0);
  EXPECT_EQ(pacing.pause_for(kNow, kNow - 0.004), 0.0);
  EXPECT_EQ(pacing.pause_for(kNow, kNow - 3.0), 0.0);
  EXPECT_GT(pacing.pause_for(kNow, kNow - 0.9 * ReaderPacing::kFreshS), 0.0);
}

}  // namespace
}  // namespace rovsim
