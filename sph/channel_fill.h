// Fills a channel with particles: fluid on a square lattice between the walls, and rows of wall
// particles behind each wall line, as deep as the kernel support (physics.md section 1, "Walls").
// The channel arrives as plain data (architecture.md: its one description lives in coupling/).
#pragma once

#include "cell_list.h"
#include "particles.h"

namespace sph {

// A straight channel periodic in x: walls along y = lower_wall_y and y = upper_wall_y, each moving
// along x at its own velocity (a Couette plate).
struct StraightChannel {
  double period = 0.0;
  double lower_wall_y = 0.0, upper_wall_y = 0.0;
  double lower_wall_velocity = 0.0, upper_wall_velocity = 0.0;
};

struct FluidProperties {
  double density = 0.0;            // kg/m^3
  double dynamic_viscosity = 0.0;  // Pa s
};

struct ChannelParticles {
  Particles particles;
  Domain domain;
  double spacing_x = 0.0, spacing_y = 0.0;  // lattice spacing (m); x adjusted to fit the period
  int particles_across = 0, columns = 0, wall_rows = 0;
};

// particles_across fluid rows at y = lower + (j + 1/2) dy, dy = width / particles_across; columns
// = round(period / dy) at x = (i + 1/2) dx, dx = period / columns; wall_rows rows behind each wall
// at the same spacing. Throws std::invalid_argument for fewer than 1 row or column.
ChannelParticles fill_straight_channel(const StraightChannel& channel, int particles_across,
                                       int wall_rows, const FluidProperties& fluid);

// The number of wall rows that covers a kernel support radius at a spacing.
int wall_rows_for_support(double support_radius, double spacing);

}  // namespace sph
