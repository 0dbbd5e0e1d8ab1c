#include "profiled_channel.h"

#include <algorithm>
#include <cmath>
#include <cstddef>

namespace sph {

namespace {

// The segment of the knots that holds x, from knot k - 1 to knot k: returns k, and wraps x into
// [0, period) in place.
std::size_t segment(const std::vector<double>& knot_x, double period, double& x) {
  x -= period * std::floor(x / period);
  const auto upper = std::upper_bound(knot_x.begin(), knot_x.end(), x);
  return std::min<std::size_t>(std::max<std::ptrdiff_t>(upper - knot_x.begin(), 1), knot_x.size() - 1);
}

// Linear interpolation through the knots, x wrapped into [0, period).
double interpolate(const std::vector<double>& knot_x, const std::vector<double>& value, double period, double x) {
  const std::size_t k = segment(knot_x, period, x);
  const double s = (x - knot_x[k - 1]) / (knot_x[k] - knot_x[k - 1]);
  return value[k - 1] + s * (value[k] - value[k - 1]);
}

// How far (x, y) is behind the wall line through `value` on segment k (side +1: the fluid above
// it, -1: below), along the segment's normal.
double behind(const std::vector<double>& knot_x, const std::vector<double>& value, std::size_t k, double x, double y,
              double side) {
  const double slope = (value[k] - value[k - 1]) / (knot_x[k] - knot_x[k - 1]);
  const double wall = value[k - 1] + slope * (x - knot_x[k - 1]);
  return side * (wall - y) / std::sqrt(1.0 + slope * slope);
}

}  // namespace

double ProfiledChannel::lower(double x) const { return interpolate(knot_x, lower_y, period, x); }
double ProfiledChannel::upper(double x) const { return interpolate(knot_x, upper_y, period, x); }

double ProfiledChannel::behind_wall(double x, double y) const {
  // Straight walls (two knots) need no search.
  if (knot_x.size() == 2) return std::max(lower_y[0] - y, y - upper_y[0]);
  const std::size_t k = segment(knot_x, period, x);  // the same segment for both walls
  return std::max(behind(knot_x, lower_y, k, x, y, 1.0), behind(knot_x, upper_y, k, x, y, -1.0));
}

}  // namespace sph
