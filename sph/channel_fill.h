// Fills a channel with particles: fluid on a square lattice between the walls, and rows of wall
// particles behind each wall line, as deep as the kernel support (docs/physics.md section 1, "Walls").
// The channel arrives as plain data (docs/architecture.md: its one description lives in coupling/).
#pragma once

#include <vector>

#include "cell_list.h"
#include "contour.h"
#include "kernels.h"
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
// How many particles fill_straight_channel makes, counted without making them (as a double: a
// size that does not fit in memory is still counted).
double straight_channel_particles(const StraightChannel& channel, int particles_across, int wall_rows);

// The number of wall rows that covers a kernel support radius at a spacing.
int wall_rows_for_support(double support_radius, double spacing);

// Walls of any shape (docs/physics.md section 1, "Walls"): one square lattice of spacing about
// `spacing` (x adjusted to fit the period, rows from the lowest point of the lower wall) over the
// whole channel; lattice points between the walls are fluid, those behind a wall line by less than
// wall_rows x spacing are wall particles, with the unit normal into the fluid and the depth behind
// the wall line from the nearest point of the wall curve. For straight walls this is the fill of
// fill_straight_channel. Throws std::invalid_argument for a non-positive spacing, fewer than one
// wall row, knots that do not span the period, or walls that touch.
ChannelParticles fill_profiled_channel(const ProfiledChannel& channel, double spacing, int wall_rows,
                                       const FluidProperties& fluid);
// At most how many particles fill_profiled_channel makes: the lattice points it visits.
double profiled_channel_lattice_points(const ProfiledChannel& channel, double spacing, int wall_rows);

// A cell in the channel (docs/physics.md section 3): membrane particles at the vertices of `membrane`
// (counterclockwise, unwrapped, inside the channel), ring positions 0 .. N-1 in order; the fluid
// particles closer than `clearance` (at least half a spacing) to the membrane removed, those
// inside become cytoplasm. A clearance of the membrane repulsion's range makes the rest state an
// equilibrium. Called again, it adds the next cell (Particles::cell one more than the last).
// Throws std::invalid_argument if the membrane comes closer than one spacing to a wall, or closer
// than the clearance to a cell already there (or holds one).
struct CellPhases {
  FluidProperties cytoplasm, membrane;
  double clearance = 0.0;  // m
};
void add_cell(ChannelParticles& fill, const ProfiledChannel& channel, const Contour& membrane,
              const CellPhases& phases);

// The masses of Hu & Adams 2006 for a particle arrangement that is not a lattice: every particle
// but the walls gets m_i = rho0_i / sigma_i, sigma_i = sum_j W_ij its number density, so that every
// phase starts exactly at its rest density.
void set_masses_from_number_density(Particles& particles, const Domain& domain, KernelType kernel,
                                    double smoothing_length);

}  // namespace sph
