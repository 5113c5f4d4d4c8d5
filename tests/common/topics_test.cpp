// Tests of common/topics.h beyond_bounds(): the vehicle's bounds on the loop's input topics.
#include "common/topics.h"

#include <gtest/gtest.h>

#include "common/thruster_layout.h"

namespace rovsim {
namespace {

// Proves the allocator's wrench bound: 20000 × max_wrench() passes, a 1e9 N surge (issue 8) and a
// component just beyond the bound on any axis are refused; invalid_reason() alone lets both by.
TEST(TopicsTest, WrenchBeyondWhatTheLayoutCanProduceIsRefused) {
  const Vector6d limit = 20000.0 * ThrusterLayout::paper_default().max_wrench();
  msg::WrenchCommand s;
  for (int i = 0; i < kDof; ++i) s.tau()[i] = -limit[i];
  EXPECT_EQ(beyond_bounds(s, limit), nullptr);
  s.tau()[0] = 1e9;
  EXPECT_EQ(invalid_reason(s), nullptr) << "finite: only the bound can catch it";
  EXPECT_NE(beyond_bounds(s, limit), nullptr);
  for (int i = 0; i < kDof; ++i) {
    msg::WrenchCommand one;
    one.tau()[i] = limit[i] * (1.0 + 1e-9);
    EXPECT_NE(beyond_bounds(one, limit), nullptr) << "axis " << i;
  }
}

// Proves the plant's thrust bound is per thruster: 2 × 5000 N passes, a 50 kN command is refused,
// and a 6 kN command passes the reader (the plant clamps it to 5000 N).
TEST(TopicsTest, ThrustIsBoundedPerThruster) {
  ThrustVector limit = ThrustVector::Constant(10000.0);
  limit[3] = 2000.0;
  msg::ThrusterCommand s;
  s.thrust()[0] = 6000.0;
  s.thrust()[1] = -10000.0;
  s.thrust()[3] = 2000.0;
  EXPECT_EQ(beyond_bounds(s, limit), nullptr);
  s.thrust()[3] = 2001.0;
  EXPECT_NE(beyond_bounds(s, limit), nullptr);
  s.thrust()[3] = 0.0;
  s.thrust()[7] = 50000.0;
  EXPECT_EQ(invalid_reason(s), nullptr);
  EXPECT_NE(beyond_bounds(s, limit), nullptr);
}

// Proves the disturbance bounds act on the vectors' norms: a current of (3, 4, 0) m/s is 5 m/s.
TEST(TopicsTest, DisturbanceIsBoundedByNorm) {
  const DisturbanceBounds bounds{5.0, 1000.0, 200.0};
  msg::Disturbance s;
  s.current_ned() = {3.0, 4.0, 0.0};
  s.wrench_body() = {600.0, 0.0, 800.0, 0.0, 120.0, 160.0};
  EXPECT_EQ(beyond_bounds(s, bounds), nullptr);
  s.current_ned()[2] = 0.1;
  EXPECT_STREQ(beyond_bounds(s, bounds), "current beyond input_bounds.current_m_s");
  s.current_ned()[2] = 0.0;
  s.wrench_body()[1] = 10.0;
  EXPECT_STREQ(beyond_bounds(s, bounds), "force beyond input_bounds.force_n");
  s.wrench_body()[1] = 0.0;
  s.wrench_body()[3] = 10.0;
  EXPECT_STREQ(beyond_bounds(s, bounds), "moment beyond input_bounds.moment_n_m");
}

}  // namespace
}  // namespace rovsim
