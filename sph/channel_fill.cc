#include "channel_fill.h"

#include <cmath>
#include <sstream>
#include <stdexcept>

namespace sph {

int wall_rows_for_support(double support_radius, double spacing) {
  return static_cast<int>(std::ceil(support_radius / spacing - 1e-9));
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
  return result;
}

}  // namespace sph
