// Tests of common/writer_lock.h: the first writer steers, a second one is dropped and reported
// once, a silent source is taken over by the next writer, accept_any lets everyone in.
#include "common/writer_lock.h"

#include <gtest/gtest.h>

namespace rovsim {
namespace {

using Verdict = WriterLock::Verdict;

WriterLock::WriterId writer(std::uint8_t n) {
  WriterLock::WriterId id{};
  id[15] = n;
  return id;
}

// A rogue writer flooding at 5 kHz beside the controller's 200 Hz: every rogue sample is
// dropped, it is reported once, the controller's samples all pass.
TEST(WriterLockTest, ASecondWriterIsDroppedAndReportedOnce) {
  WriterLock lock(0.2, false);
  EXPECT_EQ(lock.offer(writer(1), 0.0), Verdict::kFirst);
  int accepted = 0, foreign = 0, dropped = 0;
  for (int k = 1; k <= 5000; ++k) {  // 1 s
    const double t = k * 0.0002;
    const Verdict v = lock.offer(writer(2), t);
    foreign += v == Verdict::kForeign;
    dropped += v == Verdict::kDropped;
    if (k % 25 == 0) accepted += lock.offer(writer(1), t) == Verdict::kAccepted;
  }
  EXPECT_EQ(accepted, 200);
  EXPECT_EQ(foreign, 1);
  EXPECT_EQ(dropped, 4999);
  EXPECT_EQ(lock.dropped(), 5000u);
  EXPECT_EQ(lock.source(), writer(1));
}

// The source dies (silent beyond release_after_s): the restarted process's new writer takes
// over, and the old source's late samples are then the foreign ones.
TEST(WriterLockTest, ASilentSourceIsTakenOverByTheNextWriter) {
  WriterLock lock(0.2, false);
  lock.offer(writer(1), 0.0);
  EXPECT_EQ(lock.offer(writer(3), 0.1), Verdict::kForeign);  // not yet: source heard 0.1 s ago
  EXPECT_EQ(lock.offer(writer(3), 0.25), Verdict::kTakeover);
  EXPECT_EQ(lock.source(), writer(3));
  EXPECT_EQ(lock.previous_source(), writer(1));
  EXPECT_EQ(lock.offer(writer(3), 0.26), Verdict::kAccepted);
  EXPECT_EQ(lock.offer(writer(1), 0.27), Verdict::kForeign);
}

// accept_any: the explicit way to let several writers steer.
TEST(WriterLockTest, AcceptAnyLetsEveryWriterIn) {
  WriterLock lock(0.2, true);
  EXPECT_EQ(lock.offer(writer(1), 0.0), Verdict::kAccepted);
  EXPECT_EQ(lock.offer(writer(2), 0.0), Verdict::kAccepted);
  EXPECT_EQ(lock.dropped(), 0u);
}

}  // namespace
}  // namespace rovsim
