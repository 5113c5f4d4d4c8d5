#include "vehicle/thrust_curve.h"

#include <sstream>
#include <stdexcept>
#include <utility>

namespace rovsim {
namespace {

constexpr double kMaxCommandN = 1e6;  // [N] as ThrusterLayout's limits: beyond any thruster
constexpr int kMaxPoints = 1000;      // a datasheet at 4 µs steps has 201 points over 800 µs

std::string text(double value) {
  std::ostringstream out;
  out.precision(10);
  out << value;
  return out.str();
}

// The key of point k that breaks a rule and what is wrong with it, or {"", ""} if none.
struct Problem {
  std::string key;
  std::string what;
};

Problem problem(const std::vector<ThrustCurve::Point>& points, std::size_t k, double max_thrust_n) {
  const ThrustCurve::Point& p = points[k];
  const double previous_command = k == 0 ? 0.0 : points[k - 1].command_n;
  const double previous_thrust = k == 0 ? 0.0 : points[k - 1].thrust_n;
  if (!(p.command_n > previous_command && p.command_n <= kMaxCommandN)) {
    return {"command_n", "command_n must be larger than the point before's (" +
                             text(previous_command) + " N) and at most " + text(kMaxCommandN) +
                             " N, got " + text(p.command_n)};
  }
  if (!(p.thrust_n >= previous_thrust && p.thrust_n <= max_thrust_n)) {
    return {"thrust_n", "thrust_n must be at least the point before's (" + text(previous_thrust) +
                            " N, the curve is monotone) and at most the thruster's limit " +
                            text(max_thrust_n) + " N, got " + text(p.thrust_n)};
  }
  return {};
}

}  // namespace

ThrustCurve::ThrustCurve(std::vector<Point> points, double max_thrust_n)
    : points_(std::move(points)) {
  if (points_.size() > static_cast<std::size_t>(kMaxPoints)) {
    throw std::invalid_argument("a thrust curve has at most " + std::to_string(kMaxPoints) +
                                " points, got " + std::to_string(points_.size()));
  }
  for (std::size_t k = 0; k < points_.size(); ++k) {
    const Problem bad = problem(points_, k, max_thrust_n);
    if (!bad.key.empty()) {
      throw std::invalid_argument("thrust curve point " + std::to_string(k + 1) + ": " + bad.what);
    }
  }
}

ThrustCurve ThrustCurve::from_config(const ConfigNode& config, const std::string& key,
                                     double max_thrust_n) {
  if (!config.has(key)) return ThrustCurve();
  const std::vector<ConfigNode> entries = config.list(key);
  if (entries.empty()) config.fail(key, "an empty curve: leave the key out for the identity");
  if (entries.size() > static_cast<std::size_t>(kMaxPoints)) {
    config.fail(key, "at most " + std::to_string(kMaxPoints) + " points, got " +
                         std::to_string(entries.size()));
  }
  std::vector<Point> points;
  for (std::size_t k = 0; k < entries.size(); ++k) {
    for (const char* name : {"command_n", "thrust_n"}) {
      if (!entries[k].has(name)) entries[k].fail(name, "missing");
    }
    Point p;
    p.command_n = entries[k].get("command_n", p.command_n);
    p.thrust_n = entries[k].get("thrust_n", p.thrust_n);
    points.push_back(p);
    const Problem bad = problem(points, k, max_thrust_n);
    if (!bad.key.empty()) entries[k].fail(bad.key, bad.what);
  }
  return ThrustCurve(std::move(points), max_thrust_n);
}

double ThrustCurve::thrust(double command_n) const {
  if (points_.empty()) return command_n;
  double c0 = 0.0;
  double t0 = 0.0;
  for (const Point& p : points_) {
    if (command_n <= p.command_n) {
      return t0 + (command_n - c0) * (p.thrust_n - t0) / (p.command_n - c0);
    }
    c0 = p.command_n;
    t0 = p.thrust_n;
  }
  return t0;
}

double ThrustCurve::command(double thrust_n) const {
  if (points_.empty()) return thrust_n;
  if (thrust_n <= 0.0) return 0.0;
  double c0 = 0.0;
  double t0 = 0.0;
  for (const Point& p : points_) {
    if (thrust_n <= p.thrust_n && p.thrust_n > t0) {
      return c0 + (thrust_n - t0) * (p.command_n - c0) / (p.thrust_n - t0);
    }
    c0 = p.command_n;
    t0 = p.thrust_n;
  }
  return c0;
}

}  // namespace rovsim
