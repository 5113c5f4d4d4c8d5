#include "tether/tether_params.h"

#include <cmath>

namespace rovsim {
namespace {

constexpr double kMaxLengthM = 1e4;
constexpr double kMaxPositionM = 1e4;

}  // namespace

Vector3d TopPath::position(double t) const {
  if (points.empty()) return Vector3d::Zero();
  if (t <= points.front().t) return points.front().position;
  for (std::size_t i = 1; i < points.size(); ++i) {
    if (t < points[i].t) {
      const Point& a = points[i - 1];
      const Point& b = points[i];
      const double s = (t - a.t) / (b.t - a.t);
      return a.position + s * (b.position - a.position);
    }
  }
  return points.back().position;
}

Vector3d TopPath::velocity(double t) const {
  if (points.size() < 2 || t < points.front().t) return Vector3d::Zero();
  for (std::size_t i = 1; i < points.size(); ++i) {
    if (t < points[i].t) {
      return (points[i].position - points[i - 1].position) / (points[i].t - points[i - 1].t);
    }
  }
  return Vector3d::Zero();
}

TetherParams TetherParams::from_config(const ConfigNode& c) {
  TetherParams p;
  p.length_m = c.get_in_range("length_m", p.length_m, 1e-3, kMaxLengthM);
  p.segments = c.get("segments", p.segments);
  if (p.segments < TetherParams::kMinSegments || p.segments > TetherParams::kMaxSegments) {
    c.fail("segments", "must be an integer in [" + std::to_string(TetherParams::kMinSegments) +
                           ", " + std::to_string(TetherParams::kMaxSegments) + "], got " +
                           std::to_string(p.segments));
  }
  p.diameter_m = c.get_in_range("diameter_m", p.diameter_m, 1e-4, 1.0);
  p.mass_per_m_kg = c.get_in_range("mass_per_m_kg", p.mass_per_m_kg, 1e-4, 1e3);
  p.weight_in_water_n_per_m =
      c.get_in_range("weight_in_water_n_per_m", p.weight_in_water_n_per_m, -1e4, 1e4);
  p.axial_stiffness_n = c.get_in_range("axial_stiffness_n", p.axial_stiffness_n, 1.0, 1e10);
  p.internal_damping_n_s = c.get_in_range("internal_damping_n_s", p.internal_damping_n_s, 0.0, 1e8);
  p.normal_drag_coefficient =
      c.get_in_range("normal_drag_coefficient", p.normal_drag_coefficient, 0.0, 10.0);
  p.tangential_drag_coefficient =
      c.get_in_range("tangential_drag_coefficient", p.tangential_drag_coefficient, 0.0, 10.0);
  p.normal_added_mass_coefficient =
      c.get_in_range("normal_added_mass_coefficient", p.normal_added_mass_coefficient, 0.0, 10.0);
  p.breaking_strength_n = c.get_in_range("breaking_strength_n", p.breaking_strength_n, 1.0, 1e9);
  p.water_update_hz = c.get_rate_hz("water_update_hz", p.water_update_hz, 1e4);
  const ConfigNode contact = c.section("seabed_contact");
  TetherSeabedContact& s = p.seabed_contact;
  s.stiffness_n_m2 = contact.get_in_range("stiffness_n_m2", s.stiffness_n_m2, 0.0, 1e9);
  s.damping_n_s_m2 = contact.get_in_range("damping_n_s_m2", s.damping_n_s_m2, 0.0, 1e9);
  s.friction_coefficient =
      contact.get_in_range("friction_coefficient", s.friction_coefficient, 0.0, 10.0);
  s.stiction_speed_m_s =
      contact.get_in_range("stiction_speed_m_s", s.stiction_speed_m_s, 1e-6, 10.0);
  const ConfigNode top = c.section("top");
  const bool fixed = top.has("position");
  const bool moving = top.has("path");
  if (fixed == moving)
    top.fail("position", "give the top's position: [x, y, z] or its path: [...]");
  auto check = [&](const ConfigNode& node, const Vector3d& v) {
    for (int i = 0; i < 3; ++i) {
      if (!std::isfinite(v[i]) || std::abs(v[i]) > kMaxPositionM) {
        node.fail("position", "x, y, z must be finite and within ±10000 m");
      }
    }
  };
  if (fixed) {
    TopPath::Point point;
    point.position = top.get("position", Vector3d(Vector3d::Zero()));
    check(top, point.position);
    p.top.points.push_back(point);
  } else {
    const std::vector<ConfigNode> points = top.list("path");
    if (points.empty()) top.fail("path", "needs at least one {t, position}");
    for (const ConfigNode& node : points) {
      TopPath::Point point;
      point.t = node.get_in_range("t", 0.0, 0.0, 1e9);
      point.position = node.get("position", Vector3d(Vector3d::Zero()));
      check(node, point.position);
      if (!p.top.points.empty() && !(point.t > p.top.points.back().t)) {
        node.fail("t", "the path's times must increase strictly");
      }
      p.top.points.push_back(point);
    }
  }
  return p;
}

}  // namespace rovsim
