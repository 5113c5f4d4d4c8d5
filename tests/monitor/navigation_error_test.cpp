// Tests of monitor/navigation_error.h: the estimate matched to the truth of the same sim time.
#include "monitor/navigation_error.h"

#include <cmath>

#include <gtest/gtest.h>

namespace rovsim {
namespace {

// Proves the matching and the statistics: estimates 0.3 m off in x at t = 0.005, 0.010 s and
// one at 0.012 s that no state has (not counted): RMS_x = 0.3 m; σ_x = 0.2 m puts the error
// within 3σ; NEES = 0.3² / 0.2² = 2.25 (the other components are exact), below 4.404.
TEST(NavigationErrorTest, MatchesEstimatesToTheTruthAtTheirSimTime) {
  NavigationError n;
  const Vector6d eta = Vector6d::Zero();
  const Vector6d nu = Vector6d::Zero();
  n.add_truth(0.005, eta, nu);
  n.add_truth(0.010, eta, nu);
  Vector6d off = Vector6d::Zero();
  off[0] = 0.3;
  Eigen::Matrix<double, 12, 12> p = Eigen::Matrix<double, 12, 12>::Identity() * 1e-4;
  p(0, 0) = 0.04;
  EXPECT_TRUE(n.add_estimate(0.005, off, nu, p));
  EXPECT_TRUE(n.add_estimate(0.010, off, nu, p));
  EXPECT_FALSE(n.add_estimate(0.012, off, nu, p));
  const NavigationErrorSummary s = n.summary();
  EXPECT_EQ(s.samples, 2u);
  EXPECT_NEAR(s.rms[0], 0.3, 1e-12);
  EXPECT_NEAR(s.position_rms_m, 0.3, 1e-12);
  EXPECT_EQ(s.within_3sigma[0], 1.0);
  EXPECT_NEAR(s.mean_nees, 2.25, 1e-9);
  EXPECT_EQ(s.nees_inside_95, 0.0);
  EXPECT_EQ(s.nees_above_95, 0.0);
  EXPECT_NEAR(n.latest_three_sigma()[0], 0.6, 1e-12);
  // An estimate that arrives before its state (rov_sim) is matched when the state comes.
  EXPECT_FALSE(n.add_estimate(0.015, off, nu, p));
  n.add_truth(0.015, eta, nu);
  EXPECT_EQ(n.summary().samples, 3u);
}

// Proves angle errors are wrapped: ψ̂ = π − 0.01 against ψ = −π + 0.01 is an error of −0.02 rad.
TEST(NavigationErrorTest, HeadingErrorIsWrapped) {
  NavigationError n;
  Vector6d truth = Vector6d::Zero();
  truth[5] = -M_PI + 0.01;
  Vector6d estimate = Vector6d::Zero();
  estimate[5] = M_PI - 0.01;
  n.add_truth(1.0, truth, Vector6d::Zero());
  ASSERT_TRUE(
      n.add_estimate(1.0, estimate, Vector6d::Zero(), Eigen::Matrix<double, 12, 12>::Identity()));
  EXPECT_NEAR(n.latest_error()[5], -0.02, 1e-12);
}

}  // namespace
}  // namespace rovsim
