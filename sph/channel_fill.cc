#include "channel_fill.h"

#include <algorithm>
#include <cmath>
#include <functional>
#include <limits>
#include <sstream>
#include <stdexcept>

namespace sph {

int wall_rows_for_support(double support_radius, double spacing) {
  return static_cast<int>(std::ceil(support_radius / spacing - 1e-9));
}

double straight_channel_particles(const StraightChannel& channel, int particles_across, int wall_rows) {
  const double dy = (channel.upper_wall_y - channel.lower_wall_y) / particles_across;
  const double columns = std::max(1.0, std::round(channel.period / dy));
  return columns * (double(particles_across) + 2.0 * wall_rows);
}

ChannelParticles fill_straight_channel(const StraightChannel& channel, int particles_across,
                                       int wall_rows, const FluidProperties& fluid) {
  const double width = channel.upper_wall_y - channel.lower_wall_y;
  if (particles_across < 1 || !(width > 0.0) || !(channel.period > 0.0) || wall_rows < 1) {
    std::ostringstream message;
    message << "cannot fill a channel of width " << width << " m and period " << channel.period
            << " m with " << particles_across << " particles across and " << wall_rows << " wall rows";
    throw std::invalid_argument(message.str());
  }
  ChannelParticles result;
  result.particles_across = particles_across;
  result.wall_rows = wall_rows;
  result.spacing_y = width / particles_across;
  result.columns = std::max(1, static_cast<int>(std::lround(channel.period / result.spacing_y)));
  result.spacing_x = channel.period / result.columns;
  const double dx = result.spacing_x, dy = result.spacing_y;
  const double mass = fluid.density * dx * dy;

  Particles& p = result.particles;
  for (int j = 0; j < particles_across; ++j)
    for (int i = 0; i < result.columns; ++i)
      p.add(Kind::fluid, (i + 0.5) * dx, channel.lower_wall_y + (j + 0.5) * dy, mass, fluid.density,
            fluid.dynamic_viscosity);

  // Wall rows: particle k rows behind the wall line sits at depth (k + 1/2) dy, normal into the
  // fluid, moving with its wall.
  auto add_wall = [&](double wall_y, double normal_y, double velocity) {
    for (int k = 0; k < wall_rows; ++k)
      for (int i = 0; i < result.columns; ++i) {
        const double depth = (k + 0.5) * dy;
        const std::size_t index = p.add(Kind::wall, (i + 0.5) * dx, wall_y - normal_y * depth, mass,
                                        fluid.density, fluid.dynamic_viscosity);
        p.vx[index] = velocity;
        p.wall_nx[index] = 0.0;
        p.wall_ny[index] = normal_y;
        p.wall_depth[index] = depth;
      }
  };
  add_wall(channel.lower_wall_y, 1.0, channel.lower_wall_velocity);
  add_wall(channel.upper_wall_y, -1.0, channel.upper_wall_velocity);

  result.domain.x_min = 0.0;
  result.domain.period_x = channel.period;
  result.domain.y_min = channel.lower_wall_y - wall_rows * dy;
  result.domain.y_max = channel.upper_wall_y + wall_rows * dy;
  result.domain.walls = {channel.period, {0.0, channel.period}, {channel.lower_wall_y, channel.lower_wall_y},
                         {channel.upper_wall_y, channel.upper_wall_y}};
  result.domain.wall_tolerance = 0.5 * dy;
  return result;
}

}  // namespace sph

namespace sph {

namespace {

// The nearest point to (px, py) of the polyline through (kx, ky), periodic copies at +-period
// included (kx may be empty of a period: then no copies); returns the squared distance.
double nearest_point(const std::vector<double>& kx, const std::vector<double>& ky, double period, double px,
                     double py, double& nx, double& ny) {
  double best = std::numeric_limits<double>::infinity();
  const std::size_t segments = kx.size() - 1;
  for (double shift : {-period, 0.0, period}) {
    if (period == 0.0 && shift != 0.0) continue;
    for (std::size_t k = 0; k < segments; ++k) {
      const double ax = kx[k] + shift, ay = ky[k], bx = kx[k + 1] + shift, by = ky[k + 1];
      const double ex = bx - ax, ey = by - ay;
      const double length2 = ex * ex + ey * ey;
      double s = length2 > 0.0 ? ((px - ax) * ex + (py - ay) * ey) / length2 : 0.0;
      s = std::clamp(s, 0.0, 1.0);
      const double cx = ax + s * ex, cy = ay + s * ey;
      const double d2 = (px - cx) * (px - cx) + (py - cy) * (py - cy);
      if (d2 < best) {
        best = d2;
        nx = cx;
        ny = cy;
      }
    }
  }
  return best;
}

void check_profile(const ProfiledChannel& c) {
  const std::size_t n = c.knot_x.size();
  std::ostringstream message;
  if (!(c.period > 0.0)) message << "channel period = " << c.period << " m; it must be > 0";
  else if (n < 2 || c.lower_y.size() != n || c.upper_y.size() != n)
    message << "a profiled channel needs at least 2 knots with a lower and an upper wall height each";
  else if (c.knot_x.front() != 0.0 || std::abs(c.knot_x.back() - c.period) > 1e-12 * c.period)
    message << "the wall knots must span [0, period] = [0, " << c.period << "] m";
  else if (!std::is_sorted(c.knot_x.begin(), c.knot_x.end(), std::less_equal<double>()))
    message << "the wall knots must be strictly increasing in x";
  else if (c.lower_y.front() != c.lower_y.back() || c.upper_y.front() != c.upper_y.back())
    message << "the walls must be periodic: the same height at x = 0 and x = period";
  else
    for (std::size_t k = 0; k < n; ++k)
      if (!(c.upper_y[k] > c.lower_y[k])) {
        message << "the walls touch at x = " << c.knot_x[k] << " m";
        break;
      }
  if (!message.str().empty()) throw std::invalid_argument(message.str());
}

// Appends particle i of `from` to `to` with every field.
void copy_particle(const Particles& from, std::size_t i, Particles& to) {
  const std::size_t k = to.add(from.kind[i], from.x[i], from.y[i], from.m[i], from.rho[i], from.mu[i]);
  to.rho0[k] = from.rho0[i];
  to.vx[k] = from.vx[i];
  to.vy[k] = from.vy[i];
  to.wall_nx[k] = from.wall_nx[i];
  to.wall_ny[k] = from.wall_ny[i];
  to.wall_depth[k] = from.wall_depth[i];
  to.ring[k] = from.ring[i];
  to.cell[k] = from.cell[i];
}

}  // namespace

double profiled_channel_lattice_points(const ProfiledChannel& channel, double spacing, int wall_rows) {
  const double columns = std::max(1.0, std::round(channel.period / spacing));
  const double bottom = *std::min_element(channel.lower_y.begin(), channel.lower_y.end());
  const double top = *std::max_element(channel.upper_y.begin(), channel.upper_y.end());
  return columns * (std::ceil((top - bottom) / spacing) + 2.0 * wall_rows);
}

ChannelParticles fill_profiled_channel(const ProfiledChannel& channel, double spacing, int wall_rows,
                                       const FluidProperties& fluid) {
  check_profile(channel);
  if (!(spacing > 0.0) || wall_rows < 1) {
    std::ostringstream message;
    message << "cannot fill a channel at spacing " << spacing << " m with " << wall_rows << " wall rows";
    throw std::invalid_argument(message.str());
  }
  ChannelParticles result;
  result.wall_rows = wall_rows;
  result.spacing_y = spacing;
  result.columns = std::max(1, static_cast<int>(std::lround(channel.period / spacing)));
  result.spacing_x = channel.period / result.columns;
  const double dx = result.spacing_x, dy = spacing;
  const double mass = fluid.density * dx * dy;
  const double depth_limit = wall_rows * dy;
  const double bottom = *std::min_element(channel.lower_y.begin(), channel.lower_y.end());
  const double top = *std::max_element(channel.upper_y.begin(), channel.upper_y.end());
  const int first_row = -wall_rows, last_row = static_cast<int>(std::ceil((top - bottom) / dy)) + wall_rows;

  Particles& p = result.particles;
  Particles walls;
  for (int j = first_row; j < last_row; ++j) {
    const double y = bottom + (j + 0.5) * dy;
    for (int i = 0; i < result.columns; ++i) {
      const double x = (i + 0.5) * dx;
      const double lower = channel.lower(x), upper = channel.upper(x);
      if (y > lower && y < upper) {
        p.add(Kind::fluid, x, y, mass, fluid.density, fluid.dynamic_viscosity);
        continue;
      }
      const bool below = y <= lower;
      double cx = 0.0, cy = 0.0;
      const double d2 = below ? nearest_point(channel.knot_x, channel.lower_y, channel.period, x, y, cx, cy)
                              : nearest_point(channel.knot_x, channel.upper_y, channel.period, x, y, cx, cy);
      const double depth = std::sqrt(d2);
      if (depth >= depth_limit * (1.0 - 1e-12)) continue;
      const std::size_t k = walls.add(Kind::wall, x, y, mass, fluid.density, fluid.dynamic_viscosity);
      walls.wall_depth[k] = depth;
      if (depth > 1e-12 * dy) {
        walls.wall_nx[k] = (cx - x) / depth;
        walls.wall_ny[k] = (cy - y) / depth;
      } else {
        walls.wall_ny[k] = below ? 1.0 : -1.0;
      }
    }
  }
  // Fluid first, then the walls, as in fill_straight_channel.
  for (std::size_t k = 0; k < walls.size(); ++k) copy_particle(walls, k, p);
  for (std::size_t k = 0; k < p.size(); ++k) p.id[k] = static_cast<std::int64_t>(k);
  result.particles_across = static_cast<int>(std::lround((channel.upper(0.0) - channel.lower(0.0)) / dy));
  result.domain.x_min = 0.0;
  result.domain.period_x = channel.period;
  result.domain.y_min = bottom - depth_limit;
  result.domain.y_max = top + depth_limit;
  result.domain.walls = channel;
  result.domain.wall_tolerance = 0.5 * dy;
  return result;
}

void add_cell(ChannelParticles& fill, const ProfiledChannel& channel, const Contour& membrane,
              const CellPhases& phases) {
  const std::size_t n = membrane.size();
  const double spacing = fill.spacing_y;
  if (n < 3) throw std::invalid_argument("a membrane needs at least 3 particles");
  for (std::size_t k = 0; k < n; ++k) {
    double cx, cy;
    const double x = membrane.x[k], y = membrane.y[k];
    const double to_lower = std::sqrt(nearest_point(channel.knot_x, channel.lower_y, channel.period, x, y, cx, cy));
    const double to_upper = std::sqrt(nearest_point(channel.knot_x, channel.upper_y, channel.period, x, y, cx, cy));
    const bool inside = y > channel.lower(x) && y < channel.upper(x);
    if (!inside || std::min(to_lower, to_upper) < spacing) {
      std::ostringstream message;
      message << "the cell overlaps a wall: its membrane point " << k << " at (x, y) = (" << x << ", " << y
              << ") m is " << (inside ? "" : "outside the channel, ") << std::min(to_lower, to_upper)
              << " m from the nearest wall; allowed: inside the channel and >= one spacing (" << spacing
              << " m) from both walls";
      throw std::invalid_argument(message.str());
    }
  }
  const auto [x_lo, x_hi] = std::minmax_element(membrane.x.begin(), membrane.x.end());
  const double x_mid = 0.5 * (*x_lo + *x_hi);
  std::vector<double> ring_x(membrane.x), ring_y(membrane.y);
  ring_x.push_back(membrane.x.front());
  ring_y.push_back(membrane.y.front());

  const double clearance = std::max(0.5 * spacing, phases.clearance);
  const Particles& old = fill.particles;
  // The new cell's index: one more than the last cell already in the channel.
  std::int32_t cell = 0;
  for (std::size_t i = 0; i < old.size(); ++i)
    if (old.kind[i] == Kind::membrane) cell = std::max(cell, old.cell[i] + 1);
  Particles p;
  const double area = fill.spacing_x * fill.spacing_y;
  for (std::size_t i = 0; i < old.size(); ++i) {
    const bool of_a_cell = old.kind[i] == Kind::membrane || old.kind[i] == Kind::cytoplasm;
    if (old.kind[i] != Kind::fluid && !of_a_cell) {
      copy_particle(old, i, p);
      continue;
    }
    const double x = x_mid + std::remainder(old.x[i] - x_mid, channel.period), y = old.y[i];
    double cx, cy;
    const bool near = nearest_point(ring_x, ring_y, 0.0, x, y, cx, cy) < clearance * clearance;
    if (of_a_cell) {  // another cell's particle: outside the new membrane and clear of it
      if (near || membrane.contains(x, y)) {
        std::ostringstream message;
        message << "the cell overlaps cell " << old.cell[i] << ": that cell's particle at (x, y) = (" << old.x[i]
                << ", " << old.y[i] << ") m is " << (near ? "closer than the clearance to" : "inside")
                << " the new membrane; allowed: cells apart by at least the clearance (" << clearance << " m)";
        throw std::invalid_argument(message.str());
      }
      copy_particle(old, i, p);
      continue;
    }
    if (near) continue;
    if (!membrane.contains(x, y)) {
      copy_particle(old, i, p);
      continue;
    }
    const FluidProperties& c = phases.cytoplasm;
    const std::size_t index = p.add(Kind::cytoplasm, old.x[i], old.y[i], c.density * area, c.density, c.dynamic_viscosity);
    p.cell[index] = cell;
  }
  for (std::size_t k = 0; k < n; ++k) {
    const std::size_t before = (k + n - 1) % n, after = (k + 1) % n;
    const double l = 0.5 * (std::hypot(membrane.x[k] - membrane.x[before], membrane.y[k] - membrane.y[before]) +
                            std::hypot(membrane.x[after] - membrane.x[k], membrane.y[after] - membrane.y[k]));
    const FluidProperties& m = phases.membrane;
    const double x = membrane.x[k] - channel.period * std::floor(membrane.x[k] / channel.period);
    const std::size_t index = p.add(Kind::membrane, x, membrane.y[k], m.density * l * fill.spacing_x, m.density,
                                    m.dynamic_viscosity);
    p.ring[index] = static_cast<std::int32_t>(k);
    p.cell[index] = cell;
  }
  for (std::size_t k = 0; k < p.size(); ++k) p.id[k] = static_cast<std::int64_t>(k);
  fill.particles = std::move(p);
}

void set_masses_from_number_density(Particles& p, const Domain& domain, KernelType kernel_type,
                                    double smoothing_length) {
  with_kernel(kernel_type, smoothing_length, [&](const auto& kernel) {
    CellList cells(domain, kernel.radius());
    cells.build(p.x, p.y);
    const double w0 = kernel.value(0.0);
    std::vector<double> sigma(p.size(), w0);
    for (std::size_t i = 0; i < p.size(); ++i)
      cells.for_each_neighbour(i, p.x, p.y, [&](std::uint32_t, double, double, double r2) {
        sigma[i] += kernel.value(std::sqrt(r2));
      });
    for (std::size_t i = 0; i < p.size(); ++i) {
      if (is_wall(p.kind[i])) continue;
      p.m[i] = p.rho0[i] / sigma[i];
      p.rho[i] = p.rho0[i];
    }
  });
}

}  // namespace sph
