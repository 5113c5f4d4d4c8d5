// Tests of vehicle/thrust_curve.h: interpolation between the points, the identity, and the rules
// a table must keep.
#include "vehicle/thrust_curve.h"

#include <stdexcept>

#include <gtest/gtest.h>

namespace rovsim {
namespace {

constexpr double kRoundOffTol = 1e-12;  // [N] interpolation on unit-size numbers

// Three points of the T200's forward curve under a linear driver (docs/thruster-dynamics.md):
// commanded 5.14, 25.7 and 51.4 N give 0.756, 17.882 and 51.4 N.
ThrustCurve t200_like() {
  return ThrustCurve({{5.14, 0.756}, {25.7, 17.882}, {51.4, 51.4}}, 51.4);
}

// Proves the curve interpolates linearly between its points, from the implied (0, 0), and is
// flat beyond the last point.
TEST(ThrustCurveTest, InterpolatesBetweenPoints) {
  const ThrustCurve curve = t200_like();
  EXPECT_EQ(curve.thrust(0.0), 0.0);
  // Half way to the first point: 0.756 / 2 = 0.378 N.
  EXPECT_NEAR(curve.thrust(2.57), 0.378, kRoundOffTol);
  EXPECT_NEAR(curve.thrust(5.14), 0.756, kRoundOffTol);
  // Half way between 25.7 and 51.4 N: (17.882 + 51.4) / 2 = 34.641 N.
  EXPECT_NEAR(curve.thrust(38.55), 34.641, kRoundOffTol);
  EXPECT_NEAR(curve.thrust(51.4), 51.4, kRoundOffTol);
  EXPECT_NEAR(curve.thrust(80.0), 51.4, kRoundOffTol);
}

// Proves an empty curve is the identity, bit for bit.
TEST(ThrustCurveTest, EmptyCurveIsIdentity) {
  const ThrustCurve curve;
  EXPECT_TRUE(curve.identity());
  for (const double c : {0.0, 1e-9, 3.3, 5000.0}) EXPECT_EQ(curve.thrust(c), c);
}

// Proves command() reads the table backwards: thrust(command(f)) = f over the curve's range, the
// smallest command on a flat stretch (a table starting with zero thrust: the dead zone's end),
// the last command beyond the last thrust, and the identity without a table.
TEST(ThrustCurveTest, CommandInvertsTheCurve) {
  const ThrustCurve curve = t200_like();
  EXPECT_EQ(curve.command(0.0), 0.0);
  // 0.378 N is half the first point's thrust: half its command, 2.57 N.
  EXPECT_NEAR(curve.command(0.378), 2.57, kRoundOffTol);
  EXPECT_NEAR(curve.command(34.641), 38.55, kRoundOffTol);
  for (const double f : {0.01, 0.756, 5.0, 17.882, 30.0, 51.4}) {
    EXPECT_NEAR(curve.thrust(curve.command(f)), f, kRoundOffTol) << f;
  }
  EXPECT_EQ(curve.command(60.0), 51.4);
  // The T200's own first points: no thrust up to 3.598 N, then 0.4 N at 4.112 N.
  const ThrustCurve dead({{3.598, 0.0}, {4.112, 0.4}, {51.4, 51.4}}, 51.4);
  EXPECT_NEAR(dead.command(0.2), 3.598 + 0.5 * (4.112 - 3.598), kRoundOffTol);
  EXPECT_NEAR(dead.command(1e-9), 3.598, 1e-8);
  const ThrustCurve identity;
  for (const double f : {0.0, 1e-9, 3.3, 5000.0}) EXPECT_EQ(identity.command(f), f);
}

// Proves a table that is not strictly increasing in command, decreases in thrust, or exceeds the
// thruster's limit is refused, naming the point.
TEST(ThrustCurveTest, RefusesBadTables) {
  const auto refused = [](std::vector<ThrustCurve::Point> points, const std::string& what) {
    try {
      ThrustCurve(std::move(points), 50.0);
      ADD_FAILURE() << "accepted, expected: " << what;
    } catch (const std::invalid_argument& e) {
      EXPECT_NE(std::string(e.what()).find(what), std::string::npos) << e.what();
    }
  };
  refused({{10.0, 5.0}, {10.0, 6.0}}, "point 2: command_n must be larger");
  refused({{0.0, 0.0}}, "point 1: command_n must be larger");
  refused({{10.0, 5.0}, {20.0, 4.0}}, "point 2: thrust_n must be at least");
  refused({{10.0, 5.0}, {20.0, 60.0}}, "at most the thruster's limit 50 N");
  refused({{10.0, -1.0}}, "point 1: thrust_n");
}

}  // namespace
}  // namespace rovsim
