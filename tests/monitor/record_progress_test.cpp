// RecordProgress: the record is complete up to the oldest topic's newest sample, and reports
// go out on readiness and every report_every_s of sim time, not per sample.
#include "monitor/record_progress.h"

#include <gtest/gtest.h>

namespace rovsim {
namespace {

TEST(RecordProgressTest, CompleteUpToTheSlowestTopicThatHasPublished) {
  RecordProgress progress(3, 0.1);
  EXPECT_EQ(progress.complete_up_to(), 0.0);
  progress.arrived(0, 0.50);
  EXPECT_EQ(progress.complete_up_to(), 0.50) << "topics 1 and 2 have not published";
  progress.arrived(1, 0.48);
  EXPECT_EQ(progress.complete_up_to(), 0.48);
  progress.arrived(0, 0.40);  // a repaired older sample does not move it back
  progress.arrived(1, 0.55);
  EXPECT_EQ(progress.complete_up_to(), 0.50);
}

TEST(RecordProgressTest, ReportsWhenReadyAndEveryPeriodOfSimTime) {
  RecordProgress progress(1, 0.1);
  EXPECT_TRUE(progress.report_due(false)) << "the first report says who we are";
  EXPECT_FALSE(progress.report_due(false));
  EXPECT_TRUE(progress.report_due(true)) << "becoming ready is news";
  EXPECT_FALSE(progress.report_due(true));
  progress.arrived(0, 0.05);
  EXPECT_FALSE(progress.report_due(true));
  progress.arrived(0, 0.10);
  EXPECT_TRUE(progress.report_due(true));
  progress.arrived(0, 0.15);
  EXPECT_FALSE(progress.report_due(true));
  progress.arrived(0, 0.25);
  EXPECT_TRUE(progress.report_due(true));
}

}  // namespace
}  // namespace rovsim
