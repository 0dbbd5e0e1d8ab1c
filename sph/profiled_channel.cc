#include "profiled_channel.h"

#include <algorithm>
#include <cmath>
#include <cstddef>

namespace sph {

namespace {

// Linear interpolation through the knots, x wrapped into [0, period).
double interpolate(const std::vector<double>& knot_x, const std::vector<double>& value, double period, double x) {
  x -= period * std::floor(x / period);
  const auto upper = std::upper_bound(knot_x.begin(), knot_x.end(), x);
  const std::size_t k = std::min<std::size_t>(std::max<std::ptrdiff_t>(upper - knot_x.begin(), 1), knot_x.size() - 1);
  const double s = (x - knot_x[k - 1]) / (knot_x[k] - knot_x[k - 1]);
  return value[k - 1] + s * (value[k] - value[k - 1]);
}

}  // namespace

double ProfiledChannel::lower(double x) const { return interpolate(knot_x, lower_y, period, x); }
double ProfiledChannel::upper(double x) const { return interpolate(knot_x, upper_y, period, x); }

double ProfiledChannel::behind_wall(double x, double y) const {
  // Straight walls (two knots) need no interpolation.
  if (knot_x.size() == 2) return std::max(lower_y[0] - y, y - upper_y[0]);
  return std::max(lower(x) - y, y - upper(x));
}

}  // namespace sph
