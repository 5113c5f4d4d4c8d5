// A thruster's steady-state curve in one direction: the thrust it delivers [N] for each commanded
// thrust [N] (both as magnitudes), as a piecewise-linear table that a user fills from a datasheet
// (docs/thruster-dynamics.md shows how, from Blue Robotics' T200 PWM–thrust table).
//
//   points (c_k, t_k), k = 1..n, with 0 < c_1 < c_2 < … < c_n and 0 <= t_1 <= t_2 <= … <= t_n;
//   (0, 0) is implied before the first point;
//   thrust(c) = t_k + (c − c_k) (t_{k+1} − t_k) / (c_{k+1} − c_k)   for c_k <= c <= c_{k+1},
//   thrust(c) = t_n                                                  for c >= c_n (flat beyond).
//
// An empty table is the identity, thrust(c) = c: the thruster delivers what it is asked. The
// curve is monotone (non-decreasing), so a larger command never gives less thrust.
#pragma once

#include <string>
#include <vector>

#include "common/config.h"

namespace rovsim {

class ThrustCurve {
 public:
  struct Point {
    double command_n = 0.0;  // [N] commanded thrust magnitude, > 0, strictly increasing
    double thrust_n = 0.0;   // [N] delivered thrust magnitude, >= 0, non-decreasing
  };

  ThrustCurve() = default;  // the identity
  // Throws std::invalid_argument, naming the point, if the table breaks the rules above or a
  // thrust exceeds max_thrust_n (the thruster's limit in this direction).
  ThrustCurve(std::vector<Point> points, double max_thrust_n);

  // Reads `key: [{command_n: …, thrust_n: …}, …]` of `config` (absent: the identity). Refused
  // with the file, key and value, for the same reasons as the constructor.
  static ThrustCurve from_config(const ConfigNode& config, const std::string& key,
                                 double max_thrust_n);

  bool identity() const { return points_.empty(); }
  const std::vector<Point>& points() const { return points_; }

  // [N] delivered thrust magnitude for a command magnitude c >= 0 [N]. Allocates nothing.
  double thrust(double command_n) const;
  // [N] the smallest command magnitude whose thrust is thrust_n >= 0 (the table read backwards:
  // on a flat stretch, its start); beyond the table's last thrust, its last command. For a
  // thrust the curve reaches, thrust(command(f)) = f. Allocates nothing.
  double command(double thrust_n) const;

 private:
  std::vector<Point> points_;
};

}  // namespace rovsim
