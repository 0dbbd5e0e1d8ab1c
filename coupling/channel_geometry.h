// The one description of a channel (architecture.md): SPH scenes fill it with particles, the
// finite-element reference meshes it, tests and plots read its lengths. Walls at
// y = centre_y -+ W(x)/2 with a piecewise-linear width W(x), periodic in x with `period`.
#pragma once

#include <string>
#include <vector>

#include "sph/channel_fill.h"

namespace coupling {

struct ChannelGeometry {
  std::string name;
  double period = 0.0;    // m
  double centre_y = 0.0;  // m
  // W(x) as knots (x_k, W_k), x from 0 to period; linear in between.
  std::vector<double> knot_x, knot_width;

  // Parallel plates at y = lower_wall_y and y = lower_wall_y + gap (Couette, Poiseuille,
  // parachute channel). Throws std::invalid_argument naming the bad length.
  static ChannelGeometry straight(double gap, double period, double lower_wall_y = 0.0);

  double width(double x) const;
  double lower_wall(double x) const { return centre_y - 0.5 * width(x); }
  double upper_wall(double x) const { return centre_y + 0.5 * width(x); }
  bool is_straight() const;

  // The plain data the particle solver fills (straight channels; the plates' velocities given).
  sph::StraightChannel straight_channel(double lower_wall_velocity, double upper_wall_velocity) const;
};

}  // namespace coupling
