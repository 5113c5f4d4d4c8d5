#include "seabed/seabed.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <sstream>
#include <stdexcept>

namespace rovsim {

namespace {

constexpr double kInfinity = std::numeric_limits<double>::infinity();

// One axis of the grid as the ray crosses it: the region k in [−1, n−1] (−1: before sample 0;
// n−1: at or beyond the last sample; else between samples k and k+1) and the next line.
struct AxisWalk {
  int k = 0;
  int step = 0;  // +1, −1 or 0 (the ray does not move along this axis)
  double next_t = kInfinity;

  AxisWalk(double origin, double direction, double first, double cell, int n) {
    const double s = (origin - first) / cell;
    const double f = std::floor(s);
    k = f < -1.0 ? -1 : f > n - 1 ? n - 1 : static_cast<int>(f);
    if (direction < 0.0 && s == f && k > -1 && f <= n - 1) --k;  // on a line, moving back
    step = direction > 0.0 ? 1 : direction < 0.0 ? -1 : 0;
    first_ = first;
    cell_ = cell;
    n_ = n;
    origin_ = origin;
    direction_ = direction;
    update();
  }
  void advance() {
    k += step;
    update();
  }
  bool outside() const { return k < 0 || k > n_ - 2; }
  // The patch's cell along this axis and the cell coordinate at `position`.
  int cell_index() const { return std::clamp(k, 0, n_ - 2); }

 private:
  void update() {
    const int line = step > 0 ? k + 1 : k;  // the next grid line the ray meets
    if (step == 0 || line < 0 || line > n_ - 1) {
      next_t = kInfinity;
    } else {
      next_t = (first_ + line * cell_ - origin_) / direction_;
    }
  }
  double first_ = 0.0, cell_ = 1.0, origin_ = 0.0, direction_ = 0.0;
  int n_ = 2;
};

// The smallest s in [0, length] with A s² + B s + C = 0, given C < 0 (the ray above the seabed
// at s = 0); nothing if there is none.
std::optional<double> first_root(double a, double b, double c, double length) {
  const double tolerance = 1e-12 * std::max(1.0, length);
  double roots[2] = {kInfinity, kInfinity};
  if (a == 0.0) {
    if (b == 0.0) return std::nullopt;
    roots[0] = -c / b;
  } else {
    const double discriminant = b * b - 4.0 * a * c;
    if (discriminant < 0.0) return std::nullopt;
    const double q = -0.5 * (b + std::copysign(std::sqrt(discriminant), b));
    roots[0] = q / a;
    if (q != 0.0) roots[1] = c / q;
  }
  std::optional<double> best;
  for (double s : roots) {
    if (!std::isfinite(s) || s < -tolerance || s > length + tolerance) continue;
    s = std::clamp(s, 0.0, length);
    if (!best || s < *best) best = s;
  }
  return best;
}

std::string format(double v) {
  std::ostringstream out;
  out << v;
  return out.str();
}

}  // namespace

Seabed Seabed::flat(double depth_m) {
  if (!std::isfinite(depth_m)) throw std::invalid_argument("Seabed: a flat depth must be finite");
  Seabed s;
  s.flat_depth_ = depth_m;
  return s;
}

Seabed Seabed::grid(DepthGrid grid, OutsideGrid outside) {
  if (grid.nx < 2 || grid.ny < 2) {
    throw std::invalid_argument("Seabed: a grid needs at least 2 × 2 samples");
  }
  if (grid.depth.size() != static_cast<std::size_t>(grid.nx) * grid.ny) {
    throw std::invalid_argument("Seabed: the depth list is not nx × ny long");
  }
  if (!(grid.cell_m > 0.0) || !std::isfinite(grid.cell_m) || !std::isfinite(grid.x0) ||
      !std::isfinite(grid.y0)) {
    throw std::invalid_argument("Seabed: the cell size must be > 0 and the origin finite");
  }
  for (double d : grid.depth) {
    if (!std::isfinite(d)) throw std::invalid_argument("Seabed: every depth must be finite");
  }
  Seabed s;
  s.grid_ = std::move(grid);
  s.outside_ = outside;
  return s;
}

Seabed::Patch Seabed::patch(double x, double y) const {
  // A NaN would pass the clamp below and index far outside the grid.
  if (!std::isfinite(x) || !std::isfinite(y)) {
    throw std::domain_error("Seabed: a depth asked at a non-finite position (" + std::to_string(x) +
                            ", " + std::to_string(y) + ")");
  }
  const double c = grid_.cell_m;
  const double sx = std::clamp((x - grid_.x0) / c, 0.0, grid_.nx - 1.0);
  const double sy = std::clamp((y - grid_.y0) / c, 0.0, grid_.ny - 1.0);
  Patch p;
  p.i = std::min(static_cast<int>(sx), grid_.nx - 2);
  p.j = std::min(static_cast<int>(sy), grid_.ny - 2);
  p.u = sx - p.i;
  p.v = sy - p.j;
  return p;
}

double Seabed::depth(double x, double y) const {
  if (is_flat()) return flat_depth_;
  const Patch p = patch(x, y);
  const double h00 = h(p.i, p.j), h10 = h(p.i + 1, p.j);
  const double h01 = h(p.i, p.j + 1), h11 = h(p.i + 1, p.j + 1);
  return h00 * (1.0 - p.u) * (1.0 - p.v) + h10 * p.u * (1.0 - p.v) + h01 * (1.0 - p.u) * p.v +
         h11 * p.u * p.v;
}

Vector3d Seabed::gradient(double x, double y) const {
  if (is_flat()) return Vector3d::Zero();
  const Patch p = patch(x, y);
  const double h00 = h(p.i, p.j), h10 = h(p.i + 1, p.j);
  const double h01 = h(p.i, p.j + 1), h11 = h(p.i + 1, p.j + 1);
  const double c = grid_.cell_m;
  const double last_x = grid_.x0 + (grid_.nx - 1) * c, last_y = grid_.y0 + (grid_.ny - 1) * c;
  const bool clamped_x = x < grid_.x0 || x > last_x;
  const bool clamped_y = y < grid_.y0 || y > last_y;
  const double dx = clamped_x ? 0.0 : ((h10 - h00) * (1.0 - p.v) + (h11 - h01) * p.v) / c;
  const double dy = clamped_y ? 0.0 : ((h01 - h00) * (1.0 - p.u) + (h11 - h10) * p.u) / c;
  return Vector3d(dx, dy, 0.0);
}

Vector3d Seabed::normal(double x, double y) const {
  const Vector3d g = gradient(x, y);
  return Vector3d(g.x(), g.y(), -1.0).normalized();
}

bool Seabed::contains(double x, double y) const {
  if (is_flat()) return true;
  const double c = grid_.cell_m;
  const double slack = 1e-9 * c;
  return x >= grid_.x0 - slack && x <= grid_.x0 + (grid_.nx - 1) * c + slack &&
         y >= grid_.y0 - slack && y <= grid_.y0 + (grid_.ny - 1) * c + slack;
}

std::string Seabed::outside_error(double x, double y) const {
  if (outside_ != OutsideGrid::kError || contains(x, y)) return "";
  const double c = grid_.cell_m;
  return "(x, y) = (" + format(x) + ", " + format(y) + ") m is outside the seabed grid (x in [" +
         format(grid_.x0) + ", " + format(grid_.x0 + (grid_.nx - 1) * c) + "], y in [" +
         format(grid_.y0) + ", " + format(grid_.y0 + (grid_.ny - 1) * c) + "] m)";
}

double Seabed::min_depth() const {
  if (is_flat()) return flat_depth_;
  return *std::min_element(grid_.depth.begin(), grid_.depth.end());
}

double Seabed::max_depth() const {
  if (is_flat()) return flat_depth_;
  return *std::max_element(grid_.depth.begin(), grid_.depth.end());
}

std::optional<SeabedHit> Seabed::first_hit(const Vector3d& origin, const Vector3d& direction,
                                           double max_range_m) const {
  auto hit_at = [&](double t) {
    SeabedHit hit;
    hit.range_m = t;
    hit.point = origin + t * direction;
    hit.normal = normal(hit.point.x(), hit.point.y());
    return hit;
  };
  if (!(max_range_m >= 0.0)) return std::nullopt;
  if (is_flat()) {
    if (origin.z() >= flat_depth_) return hit_at(0.0);
    if (!(direction.z() > 0.0)) return std::nullopt;
    const double t = (flat_depth_ - origin.z()) / direction.z();
    if (t > max_range_m) return std::nullopt;
    return hit_at(t);
  }
  const double c = grid_.cell_m;
  AxisWalk wx(origin.x(), direction.x(), grid_.x0, c, grid_.nx);
  AxisWalk wy(origin.y(), direction.y(), grid_.y0, c, grid_.ny);
  double t = 0.0;
  while (true) {
    const double t_end = std::max(t, std::min({wx.next_t, wy.next_t, max_range_m}));
    const bool skip = outside_ == OutsideGrid::kError && (wx.outside() || wy.outside());
    if (!skip) {
      // The ray from P = o + t d over s in [0, t_end − t], against the patch of this region,
      // in its cell coordinates X = X0 + X1 s, Y = Y0 + Y1 s (held at 0 or 1 on a clamped axis).
      const Vector3d p = origin + t * direction;
      const int i = wx.cell_index(), j = wy.cell_index();
      double x0 = wx.k < 0 ? 0.0 : wx.k > grid_.nx - 2 ? 1.0 : (p.x() - grid_.x0) / c - i;
      double y0 = wy.k < 0 ? 0.0 : wy.k > grid_.ny - 2 ? 1.0 : (p.y() - grid_.y0) / c - j;
      const double x1 = wx.outside() ? 0.0 : direction.x() / c;
      const double y1 = wy.outside() ? 0.0 : direction.y() / c;
      x0 = std::clamp(x0, 0.0, 1.0);
      y0 = std::clamp(y0, 0.0, 1.0);
      const double a = h(i, j), b = h(i + 1, j) - h(i, j), cc = h(i, j + 1) - h(i, j);
      const double e = h(i + 1, j + 1) - h(i + 1, j) - h(i, j + 1) + h(i, j);
      // f(s) = z(s) − h(X(s), Y(s)) = A s² + B s + C: >= 0 on or below the seabed.
      const double cq = p.z() - (a + b * x0 + cc * y0 + e * x0 * y0);
      if (cq >= 0.0) return hit_at(t);
      const double bq = direction.z() - (b * x1 + cc * y1 + e * (x0 * y1 + x1 * y0));
      const double aq = -e * x1 * y1;
      if (const std::optional<double> s = first_root(aq, bq, cq, t_end - t)) {
        return hit_at(t + *s);
      }
    }
    if (t_end >= max_range_m) return std::nullopt;
    const bool cross_x = wx.next_t <= t_end, cross_y = wy.next_t <= t_end;
    if (cross_x) wx.advance();
    if (cross_y) wy.advance();
    if (!cross_x && !cross_y) return std::nullopt;  // cannot happen: t_end is one of them
    t = t_end;
  }
}

}  // namespace rovsim
