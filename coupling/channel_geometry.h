// The one description of a channel (docs/architecture.md): SPH scenes fill it with particles, the
// finite-element reference meshes it, tests and plots read its lengths. Walls at
// y = centre_y -+ W(x)/2 with a piecewise-linear width W(x), periodic in x with `period`: the
// plain data of reference_fem::ChannelShape, plus a name and the channels of docs/physics.md.
#pragma once

#include <string>

#include "reference_fem/channel_shape.h"
#include "sph/channel_fill.h"

namespace coupling {

// The converging-diverging channel of docs/physics.md section 3 (thesis section 4.2.2), in metres:
// wide ends of `wide_width` over `wide_length` at each end, linear tapers of `taper_length`,
// and the throat of `throat_width` over what remains of the period.
struct ContractionLengths {
  double period = 50e-6;
  double wide_width = 15e-6;
  double throat_width = 5e-6;
  double wide_length = 5e-6;
  double taper_length = 10e-6;
  double throat_length() const { return period - 2.0 * (wide_length + taper_length); }
};

struct ChannelGeometry : reference_fem::ChannelShape {
  std::string name;

  // Parallel plates at y = lower_wall_y and y = lower_wall_y + gap (Couette, Poiseuille,
  // parachute channel). Throws std::invalid_argument naming the bad length.
  static ChannelGeometry straight(double gap, double period, double lower_wall_y = 0.0);
  // Centred on y = centre_y. Throws std::invalid_argument naming the bad length: non-positive
  // lengths, a throat wider than the ends, tapers and ends longer than the period.
  static ChannelGeometry contraction(const ContractionLengths& lengths, double centre_y = 0.0);

  bool is_straight() const;
  double narrowest_width() const;
  // The flow rate per unit depth (m^2/s) that a body force F drives through the channel by
  // lubrication theory: the force balances the wall friction along the period,
  // F L = 12 nu Q int_0^L W(x)^-3 dx (exact for the straight channel, Q = F W^3 / (12 nu)).
  double lubrication_flow_rate(double body_force, double kinematic_viscosity) const;

  // The plain data the particle solver fills (straight channels; the plates' velocities given).
  sph::StraightChannel straight_channel(double lower_wall_velocity, double upper_wall_velocity) const;
  // The same channel as walls of any shape at rest (the contraction's tapers): its knots exactly.
  sph::ProfiledChannel profiled_channel() const;
};

}  // namespace coupling
