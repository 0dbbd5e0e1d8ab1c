// Velocity profiles across a channel at a given x (docs/physics.md section 5): the velocity at the
// Gauss-Legendre points of the section between the walls, read from the particles by kernel
// interpolation (not bin averages of scattered particles) or from any other field, and the
// section's flow rate Q(x) = int u dy integrated by the same rule (exact for the parabola with
// two or more points).
#pragma once

#include <array>
#include <functional>
#include <vector>

#include "channel_geometry.h"
#include "particle_interpolation.h"

namespace coupling {

struct VelocityProfile {
  double x = 0.0;
  std::vector<double> y, weight;  // the points across the section and their quadrature weights (m)
  std::vector<double> u, v;       // m/s
  double flow_rate() const;       // sum weight u, m^2/s per unit depth
};

// The n Gauss-Legendre points across the channel at x (between its walls), velocities zero.
// Throws std::invalid_argument for n < 1.
VelocityProfile section_points(const ChannelGeometry& channel, double x, int n);

// The profile of any velocity field (u, v)(x, y): a finite-element solution, an exact one.
VelocityProfile evaluate_profile(VelocityProfile points,
                                 const std::function<std::array<double, 2>(double, double)>& velocity);

// The particles' velocity (u_j, v_j in the interpolator's order) at the points. Throws
// std::runtime_error if a point has no particle within the support.
VelocityProfile interpolate_profile(VelocityProfile points, const ParticleInterpolator& particles,
                                    const std::vector<double>& u, const std::vector<double>& v,
                                    InterpolationMethod method);

}  // namespace coupling
