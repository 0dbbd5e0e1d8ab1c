// The channel as plain data (docs/architecture.md): what coupling::ChannelGeometry, the one
// description of a channel, hands down to the mesh and to the particle fill.
#pragma once

#include <vector>

namespace reference_fem {

// The channel as plain data, handed down from coupling::ChannelGeometry: walls at
// y = centre_y -+ W(x)/2, W piecewise linear through the knots (knot_x from 0 to period).
struct ChannelShape {
  double period = 0.0, centre_y = 0.0;
  std::vector<double> knot_x, knot_width;

  double width(double x) const;  // x wrapped into [0, period)
  double lower_wall(double x) const { return centre_y - 0.5 * width(x); }
  double upper_wall(double x) const { return centre_y + 0.5 * width(x); }
  // Within the fluid's closure, 0 <= x <= period, with a tolerance of 1e-9 of the width.
  bool contains(double x, double y) const;
};

}  // namespace reference_fem
