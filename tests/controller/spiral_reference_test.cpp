#include "controller/spiral_reference.h"

#include <cmath>

#include <gtest/gtest.h>

namespace rovsim {
namespace {

// The position follows eq. 21–22 as printed (with the dive sign of docs/paper-errata.md).
TEST(SpiralReferenceTest, MatchesEquation21) {
  const SpiralReference spiral{SpiralParams{}};
  constexpr double kTol = 1e-12;
  for (double t : {0.0, 3.3, 10.0, 29.0}) {
    const double th = 0.05 * M_PI * t;
    const double r = std::sqrt(25.0 + 10.0 * (std::sin(th) - std::cos(th)));
    const ReferencePoint p = spiral.at(t);
    EXPECT_NEAR(p.eta[0], std::cos(th) * r, kTol);
    EXPECT_NEAR(p.eta[1], std::sin(th) * r, kTol);
    EXPECT_NEAR(p.eta[2], 0.25 * t, kTol);
    EXPECT_NEAR(p.eta[5], th, kTol);
    EXPECT_EQ(p.eta[3], 0.0);
    EXPECT_EQ(p.eta[4], 0.0);
  }
}

// The analytic derivatives agree with central finite differences of the pose and of η̇_d.
TEST(SpiralReferenceTest, AnalyticDerivativesMatchFiniteDifferences) {
  const SpiralReference spiral{SpiralParams{}};
  constexpr double kH = 1e-5;
  constexpr double kTol = 1e-7;  // O(h²) truncation plus rounding
  for (double t = 0.0; t < 40.0; t += 1.7) {
    const ReferencePoint p = spiral.at(t), plus = spiral.at(t + kH), minus = spiral.at(t - kH);
    for (int i = 0; i < 6; ++i) {
      EXPECT_NEAR(p.eta_dot[i], (plus.eta[i] - minus.eta[i]) / (2 * kH), kTol) << "i=" << i;
      EXPECT_NEAR(p.eta_ddot[i], (plus.eta_dot[i] - minus.eta_dot[i]) / (2 * kH), kTol)
          << "i=" << i;
    }
  }
}

// A hold reference is the pose with zero derivatives.
TEST(SpiralReferenceTest, HoldReferenceIsStill) {
  Vector6d pose;
  pose << 1, 2, 3, 0, 0, 0.5;
  const ReferencePoint p = HoldReference(pose).at(12.0);
  EXPECT_EQ(p.eta, pose);
  EXPECT_EQ(p.eta_dot, Vector6d::Zero());
  EXPECT_EQ(p.eta_ddot, Vector6d::Zero());
}

}  // namespace
}  // namespace rovsim
