// The wall lines of a channel periodic in x (docs/physics.md section 1, "Walls"): what the channel
// fill places wall particles behind, and what the run-time checks hold the fluid inside.
#pragma once

#include <vector>

namespace sph {

// A channel periodic in x with walls at rest along the piecewise-linear curves y = lower_y(x) and
// y = upper_y(x) through the knots (knot_x from 0 to period; the values at 0 and at period equal).
struct ProfiledChannel {
  double period = 0.0;
  std::vector<double> knot_x, lower_y, upper_y;
  double lower(double x) const;  // x wrapped into [0, period)
  double upper(double x) const;
  // How far (x, y) is behind the nearer wall line, along the normal of the wall's segment at x:
  // > 0 above the upper wall or below the lower one, <= 0 between them.
  double behind_wall(double x, double y) const;
};

}  // namespace sph
