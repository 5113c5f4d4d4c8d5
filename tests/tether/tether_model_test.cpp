// The lumped-mass tether against closed forms (issue 30): Irvine's elastic catenary, energy
// conservation, the axial wave speed √(EA/m), and the drag of a taut cable in a current.
#include "tether/tether_model.h"

#include <cmath>
#include <cstdio>
#include <vector>

#include <gtest/gtest.h>

namespace rovsim {
namespace {

constexpr double kRho = 1025.0;
constexpr double kG = 9.80665;

TetherParams still_cable(double length, int segments) {
  TetherParams p;
  p.length_m = length;
  p.segments = segments;
  p.normal_drag_coefficient = 0.0;
  p.tangential_drag_coefficient = 0.0;
  p.normal_added_mass_coefficient = 0.0;
  p.internal_damping_n_s = 0.0;
  return p;
}

TetherEnds fixed(const Vector3d& top, const Vector3d& bottom) {
  TetherEnds e;
  e.top = top;
  e.bottom = bottom;
  return e;
}

// Irvine (1981), the elastic catenary between level supports a span l apart: unstretched length
// L, weight W = w L, horizontal tension H from l = H L / EA + (2 H L / W) asinh(W / 2H); each
// support carries √(H² + (W/2)²), and the sag at mid-span is W L / (8 EA) + (H L / W)(√(1 +
// (W/2H)²) − 1).
struct Catenary {
  double support_tension, sag;
};
Catenary irvine(double span, double length, double w, double ea) {
  const double weight = w * length;
  auto span_of = [&](double h) {
    return h * length / ea + 2.0 * h * length / weight * std::asinh(weight / (2.0 * h));
  };
  double lo = 1e-6, hi = 1e7;  // span_of grows with H
  for (int i = 0; i < 200; ++i) {
    const double mid = std::sqrt(lo * hi);
    (span_of(mid) > span ? hi : lo) = mid;
  }
  const double h = std::sqrt(lo * hi);
  const double v = weight / 2.0;
  return {std::hypot(h, v),
          weight * length / (8.0 * ea) + h * length / weight * (std::hypot(1.0, v / h) - 1.0)};
}

struct Settled {
  double top_tension, bottom_tension, sag;
};

// Lets a cable between two fixed points settle by dynamic relaxation (kinetic damping: every
// node's velocity is zeroed whenever the kinetic energy passes a peak), then measures it.
Settled settle(const TetherParams& p, const Vector3d& a, const Vector3d& b,
               const Seabed* seabed = nullptr, std::vector<Vector3d>* shape = nullptr) {
  TetherModel cable(p, kRho, kG);
  cable.set_seabed(seabed);
  cable.lay_straight(a, b);
  const TetherEnds ends = fixed(a, b);
  const double h = 0.25 / cable.stiffest_rate();
  double previous = 0.0;
  for (int k = 0; k < 400000; ++k) {
    cable.step(k * h, h, [&](double) { return ends; });
    double kinetic = 0.0;
    for (const Vector3d& v : cable.velocities()) kinetic += v.squaredNorm();
    if (kinetic < previous) {
      for (Vector3d& v : cable.mutable_velocities()) v.setZero();
      kinetic = 0.0;
    }
    previous = kinetic;
    if (k > 1000 && kinetic == 0.0) {
      // At rest after a reset: done once a free step moves it no more than round-off.
      cable.step(0.0, h, [&](double) { return ends; });
      double moved = 0.0;
      for (const Vector3d& v : cable.velocities()) moved = std::max(moved, v.norm());
      if (moved < 1e-9) break;
      for (Vector3d& v : cable.mutable_velocities()) v.setZero();
    }
  }
  const TetherModel::Measurement m = cable.measure(ends);
  if (shape) *shape = cable.positions();
  double deepest = a[2];
  for (const Vector3d& x : cable.positions()) deepest = std::max(deepest, x[2]);
  return {m.top_tension_n, m.bottom_tension_n, deepest - a[2]};
}

// Proves a cable of 50 m hanging between level points 40 m apart in still water (w 2 N/m, EA 5 kN:
// it stretches by about 1 %) settles on Irvine's elastic catenary: the tension at both ends and
// the sag within 1 % with 50 segments, and the errors shrink as segments are added.
TEST(TetherModelTest, HangsOnIrvinesElasticCatenary) {
  const double length = 50.0, span = 40.0, w = 2.0, ea = 5000.0;
  const Catenary exact = irvine(span, length, w, ea);
  double previous_error = 1.0;
  for (const int n : {10, 25, 50, 100}) {
    TetherParams p = still_cable(length, n);
    p.mass_per_m_kg = 0.2;
    p.weight_in_water_n_per_m = w;
    p.axial_stiffness_n = ea;
    const Settled s = settle(p, Vector3d(0.0, 0.0, 20.0), Vector3d(span, 0.0, 20.0));
    const double top_error = std::abs(s.top_tension / exact.support_tension - 1.0);
    const double bottom_error = std::abs(s.bottom_tension / exact.support_tension - 1.0);
    const double sag_error = std::abs(s.sag / exact.sag - 1.0);
    std::printf(
        "%3d segments: end tensions %.4f / %.4f N (Irvine %.4f N), sag %.4f m (Irvine "
        "%.4f m); errors %.3f %% %.3f %% %.3f %%\n",
        n, s.top_tension, s.bottom_tension, exact.support_tension, s.sag, exact.sag,
        100.0 * top_error, 100.0 * bottom_error, 100.0 * sag_error);
    const double error = std::max({top_error, bottom_error, sag_error});
    if (n >= 50) {
      EXPECT_LT(top_error, 0.01) << n;
      EXPECT_LT(bottom_error, 0.01) << n;
      EXPECT_LT(sag_error, 0.01) << n;
    }
    EXPECT_LT(error, previous_error) << n << " segments: no closer than fewer";
    previous_error = error;
  }
}

// Proves with no drag and no damping the cable's energy (kinetic, elastic and of its weight in
// water) is conserved within 0.1 % over 10 s of swinging from a straight, stretched start.
TEST(TetherModelTest, ConservesEnergyWithoutDragOrDamping) {
  TetherParams p = still_cable(30.0, 30);
  p.mass_per_m_kg = 0.2;
  p.weight_in_water_n_per_m = 1.0;
  p.axial_stiffness_n = 2000.0;
  TetherModel cable(p, kRho, kG);
  const Vector3d a(0.0, 0.0, 10.0), b(25.0, 0.0, 15.0);
  cable.lay_straight(a, b);
  const TetherEnds ends = fixed(a, b);
  const double e0 = cable.energy();
  const double h = 1e-3;
  double worst = 0.0, swing = 0.0;
  for (int k = 0; k < 10000; ++k) {
    cable.step(k * h, h, [&](double) { return ends; });
    worst = std::max(worst, std::abs(cable.energy() - e0));
    for (const Vector3d& v : cable.velocities()) swing = std::max(swing, v.norm());
  }
  std::printf(
      "energy %.6f J at the start; largest change over 10 s %.3e J (%.4f %%), nodes up "
      "to %.2f m/s\n",
      e0, worst, 100.0 * worst / std::abs(e0), swing);
  EXPECT_GT(swing, 0.5);  // it does swing: the test is not of a cable at rest
  EXPECT_LT(worst, 1e-3 * std::abs(e0));
}

// Proves a longitudinal pulse on a taut cable (1 % pretension) travels at √(EA/m) within 2 %:
// the right-going half of a smooth velocity bump passes two nodes 30 m of cable apart.
TEST(TetherModelTest, AxialPulseTravelsAtTheBarSpeed) {
  TetherParams p = still_cable(100.0, 400);
  p.mass_per_m_kg = 0.043;
  p.weight_in_water_n_per_m = 0.0;
  p.axial_stiffness_n = 5.8e4;
  TetherModel cable(p, kRho, kG);
  const double stretched = 100.0 * 1.01;
  const Vector3d a(0.0, 0.0, 50.0), b(stretched, 0.0, 50.0);
  cable.lay_straight(a, b);
  const TetherEnds ends = fixed(a, b);
  const double l0 = 0.25, sigma = 2.0, s0 = 30.0;  // bump at 30 m of cable, 2 m wide
  for (int i = 1; i < 400; ++i) {
    const double s = i * l0;
    cable.mutable_velocities()[i] = Vector3d(1e-3 * std::exp(-std::pow((s - s0) / sigma, 2)), 0, 0);
  }
  const int first = 200, second = 320;  // at 50 m and 80 m of cable
  double peak[2] = {0.0, 0.0}, when[2] = {0.0, 0.0};
  const double h = 0.2 / cable.stiffest_rate();
  for (int k = 0; k * h < 0.08; ++k) {
    cable.step(k * h, h, [&](double) { return ends; });
    const int nodes[2] = {first, second};
    for (int j = 0; j < 2; ++j) {
      const double v = cable.velocities()[nodes[j]][0];
      if (v > peak[j]) {
        peak[j] = v;
        when[j] = (k + 1) * h;
      }
    }
  }
  const double speed = (second - first) * l0 / (when[1] - when[0]);
  const double bar = std::sqrt(p.axial_stiffness_n / p.mass_per_m_kg);
  std::printf(
      "pulse: %.1f m/s measured (peaks at %.5f s and %.5f s), sqrt(EA/m) = %.1f m/s "
      "(%+.2f %%)\n",
      speed, when[0], when[1], bar, 100.0 * (speed / bar - 1.0));
  EXPECT_GT(peak[1], 2e-4);
  EXPECT_NEAR(speed / bar, 1.0, 0.02);
}

// Proves a taut vertical cable in a uniform current feels, summed over its nodes, the drag
// ½ ρ C_d d L U² within 2 %, once it has settled, and the two ends hold it against exactly that
// (the horizontal reactions add up to the drag).
TEST(TetherModelTest, DragOfATautCableInACurrent) {
  TetherParams p;
  p.length_m = 20.0;
  p.segments = 20;
  p.tangential_drag_coefficient = 0.0;
  p.weight_in_water_n_per_m = 0.0;
  TetherModel cable(p, kRho, kG);
  const Vector3d a(0.0, 0.0, 2.0), b(0.0, 0.0, 2.0 + 20.0 * 1.02);  // 2 % stretched
  cable.lay_straight(a, b);
  const Vector3d current(0.5, 0.0, 0.0);
  cable.update_water(current, nullptr, 0.0);
  const TetherEnds ends = fixed(a, b);
  const double h = 0.5 / cable.stiffest_rate();
  for (int k = 0; k * h < 5.0; ++k) cable.step(k * h, h, [&](double) { return ends; });
  Vector3d drag = Vector3d::Zero();
  for (int i = 0; i <= p.segments; ++i) drag += cable.node_drag(i);
  const double expected =
      0.5 * kRho * p.normal_drag_coefficient * p.diameter_m * p.length_m * current.squaredNorm();
  const TetherModel::Measurement m = cable.measure(ends);
  const double held = m.top_force[0] + m.vehicle_force[0];  // the cable's pull on its ends
  std::printf(
      "taut cable in 0.5 m/s: drag %.4f N summed over the nodes, 1/2 rho Cd d L U^2 = "
      "%.4f N (%+.2f %%); the ends hold %.4f N\n",
      drag[0], expected, 100.0 * (drag[0] / expected - 1.0), held);
  EXPECT_NEAR(drag[0] / expected, 1.0, 0.02);
  EXPECT_NEAR(held / drag[0], 1.0, 0.02);
}

// Proves a heavy cable (2 N/m) let down from 10 m onto a flat seabed at 20 m, its lower end
// made fast on the bottom 20 m away, settles resting on it: the nodes on the bottom sink
// w / k = 0.2 mm into it (the contact's spring carrying their weight) within 1 %, none deeper.
TEST(TetherModelTest, RestsOnTheSeabed) {
  TetherParams p = still_cable(30.0, 30);
  p.mass_per_m_kg = 0.2;
  p.weight_in_water_n_per_m = 2.0;
  p.axial_stiffness_n = 5000.0;
  const Seabed bottom = Seabed::flat(20.0);
  std::vector<Vector3d> shape;
  settle(p, Vector3d(0.0, 0.0, 10.0), Vector3d(20.0, 0.0, 20.0), &bottom, &shape);
  const double sink = p.weight_in_water_n_per_m / p.seabed_contact.stiffness_n_m2;
  int resting = 0;
  double deepest = 0.0;
  for (std::size_t i = 1; i + 1 < shape.size(); ++i) {
    const double into = shape[i][2] - 20.0;
    deepest = std::max(deepest, into);
    if (std::abs(into / sink - 1.0) < 0.01) ++resting;
  }
  std::printf(
      "cable on a flat seabed: %d of %zu nodes rest on it, %.4f mm deep at most (w/k = "
      "%.4f mm)\n",
      resting, shape.size() - 2, 1e3 * deepest, 1e3 * sink);
  EXPECT_GE(resting, 3);
  EXPECT_LE(deepest, 1.01 * sink);
}

// Proves a bad tether section is refused naming the file and the key: NaN, a negative length,
// too few segments, a top with neither position nor path, a path whose times go back.
TEST(TetherModelTest, RefusesBadKeys) {
  const struct {
    const char* yaml;
    const char* key;
  } cases[] = {
      {"tether: {length_m: .nan, top: {position: [0, 0, 0]}}", "tether.length_m"},
      {"tether: {length_m: -5, top: {position: [0, 0, 0]}}", "tether.length_m"},
      {"tether: {segments: 1, top: {position: [0, 0, 0]}}", "tether.segments"},
      {"tether: {diameter_m: .nan, top: {position: [0, 0, 0]}}", "tether.diameter_m"},
      {"tether: {axial_stiffness_n: -1, top: {position: [0, 0, 0]}}", "tether.axial_stiffness_n"},
      {"tether: {top: {}}", "tether.top.position"},
      {"tether: {top: {position: [0, 0, .nan]}}", "tether.top.position"},
      {"tether: {top: {path: [{t: 0, position: [0, 0, 0]}, {t: 0, position: [1, 0, 0]}]}}", "t"},
  };
  for (const auto& c : cases) {
    std::string error;
    try {
      const ConfigNode root = ConfigNode::from_string(c.yaml, "plant.yaml");
      TetherParams::from_config(root.section("tether"));
    } catch (const ConfigError& e) {
      error = e.what();
    }
    EXPECT_NE(error.find("plant.yaml"), std::string::npos) << c.yaml << ": " << error;
    EXPECT_NE(error.find(c.key), std::string::npos) << c.yaml << ": " << error;
  }
}

// Proves a boat's path moves the top point along straight legs at their speed and holds it
// after the last point.
TEST(TetherModelTest, TopPathInterpolates) {
  TopPath path;
  path.points = {{0.0, Vector3d(0, 0, 0)}, {10.0, Vector3d(5, 0, 0)}, {20.0, Vector3d(5, 5, 0)}};
  EXPECT_EQ(path.position(5.0), Vector3d(2.5, 0, 0));
  EXPECT_EQ(path.velocity(5.0), Vector3d(0.5, 0, 0));
  EXPECT_EQ(path.position(15.0), Vector3d(5, 2.5, 0));
  EXPECT_EQ(path.position(30.0), Vector3d(5, 5, 0));
  EXPECT_EQ(path.velocity(30.0), Vector3d::Zero());
}

// Proves a seabed contact without stiffness but with damping still counts in the stability
// bound: its rate is c / m (the over-damped root), not the NaN that 0 · ∞ gave, which dropped it.
TEST(TetherModelTest, ADampedContactWithoutStiffnessCountsInTheBound) {
  TetherParams p = still_cable(30.0, 30);
  p.mass_per_m_kg = 0.1;
  p.seabed_contact.stiffness_n_m2 = 0.0;
  p.seabed_contact.damping_n_s_m2 = 1.0e5;
  TetherModel model(p, 1025.0, 9.81);
  const Seabed bottom = Seabed::flat(20.0);
  model.set_seabed(&bottom);
  EXPECT_NEAR(model.stiffest_rate(), 1.0e5 / 0.1, 1.0);
}

}  // namespace
}  // namespace rovsim
