// RecorderGate: the plant waits for its recorders at t = 0 and never leads the slowest by more
// than lead_s; finished recorders and recorders: 0 never hold it.
#include "plant/recorder_gate.h"

#include <gtest/gtest.h>

namespace rovsim {
namespace {

TEST(RecorderGateTest, WithoutRequiredRecordersNothingWaits) {
  RecorderGate gate(0, 1.0);
  EXPECT_TRUE(gate.allows(0.0));
  EXPECT_TRUE(gate.allows(100.0));
  EXPECT_EQ(gate.waiting_for(100.0), "");
}

TEST(RecorderGateTest, HoldsUntilEnoughRecordersAreReady) {
  RecorderGate gate(1, 1.0);
  EXPECT_FALSE(gate.allows(0.0));
  EXPECT_EQ(gate.waiting_for(0.0), "0 of 1 recorder ready");
  gate.update(7, 0.0, false, false);  // heard from, not yet matched on every topic
  EXPECT_FALSE(gate.allows(0.0));
  gate.update(7, 0.0, true, false);
  EXPECT_TRUE(gate.allows(0.0));
}

TEST(RecorderGateTest, NeverLeadsTheSlowestRecorderByMoreThanTheLead) {
  RecorderGate gate(2, 1.0);
  gate.update(1, 0.0, true, false);
  gate.update(2, 0.0, true, false);
  EXPECT_TRUE(gate.allows(1.0));
  EXPECT_FALSE(gate.allows(1.005));
  gate.update(1, 5.0, true, false);
  EXPECT_FALSE(gate.allows(1.005)) << "recorder 2 is still at 0";
  EXPECT_EQ(gate.waiting_for(1.005), "the slowest recorder at t = 0.000 s");
  gate.update(2, 0.5, true, false);
  EXPECT_TRUE(gate.allows(1.5));
  EXPECT_FALSE(gate.allows(1.6));
}

TEST(RecorderGateTest, AnOlderReportDoesNotMoveProgressBack) {
  RecorderGate gate(1, 1.0);
  gate.update(1, 3.0, true, false);
  gate.update(1, 2.0, true, false);
  EXPECT_TRUE(gate.allows(4.0));
}

TEST(RecorderGateTest, AFinishedRecorderIsNotWaitedFor) {
  RecorderGate gate(1, 1.0);
  gate.update(1, 2.0, true, false);
  EXPECT_FALSE(gate.allows(10.0));
  gate.update(1, 2.0, true, true);
  EXPECT_TRUE(gate.allows(10.0));
  // Finished before it ever reported ready still counts towards the start.
  RecorderGate late(1, 1.0);
  late.update(9, 0.0, false, true);
  EXPECT_TRUE(late.allows(0.0));
}

}  // namespace
}  // namespace rovsim
