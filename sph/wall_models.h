// The wall models' velocities as the viscous term sees a wall particle (docs/physics.md section
// 1, "Walls"): Morris 1997's extrapolation through the wall line and Adami, Hu & Adams 2012's
// 2 v_wall - v~; the Adami wall's pressure and density are its own pass (wall_models.cc).
#pragma once

#include <algorithm>
#include <cstddef>

#include "particles.h"
#include "physics.h"

namespace sph {

// Morris 1997 (section 3.2): the factor beta = min(beta_max, 1 + d_B / d_A) by which the velocity
// difference to wall particle B is extrapolated, d_B the depth of B behind the wall line, d_A the
// distance of fluid particle A in front of it along B's normal; (dx, dy) = x_A - x_B.
inline double morris_wall_factor(const Particles& p, std::size_t b, double dx, double dy, double beta_max) {
  const double d_b = p.wall_depth[b];
  const double d_a = dx * p.wall_nx[b] + dy * p.wall_ny[b] - d_b;
  return d_a > 0.0 ? std::min(beta_max, 1.0 + d_b / d_a) : beta_max;
}

// The velocity difference v_ij = v_i - v_j a pair sees in the viscous term, with the wall model's
// velocity for a wall particle (docs/physics.md section 1, "Walls").
template <WallModel wall>
inline void viscous_velocity_difference(const Particles& p, std::size_t i, std::size_t j, double dx,
                                        double dy, double beta_max, double& vx, double& vy) {
  const bool wall_i = is_wall(p.kind[i]), wall_j = is_wall(p.kind[j]);
  if (wall == WallModel::dummy || wall_i == wall_j) {
    vx = p.vx[i] - p.vx[j];
    vy = p.vy[i] - p.vy[j];
    return;
  }
  if constexpr (wall == WallModel::morris) {
    // v_A - v_B = beta (v_A - v_w), A the fluid particle, B the wall particle.
    const std::size_t a = wall_i ? j : i, b = wall_i ? i : j;
    const double sign = wall_i ? -1.0 : 1.0;  // (dx, dy) = x_i - x_j; x_A - x_B = sign (dx, dy)
    const double beta = morris_wall_factor(p, b, sign * dx, sign * dy, beta_max);
    vx = sign * beta * (p.vx[a] - p.vx[b]);
    vy = sign * beta * (p.vy[a] - p.vy[b]);
  } else {
    // Adami, Hu & Adams 2012 (section 2.3): the wall particle carries 2 v_wall - v~ (ghost_v).
    if (wall_j) {
      vx = p.vx[i] - p.ghost_vx[j];
      vy = p.vy[i] - p.ghost_vy[j];
    } else {
      vx = p.ghost_vx[i] - p.vx[j];
      vy = p.ghost_vy[i] - p.vy[j];
    }
  }
}

}  // namespace sph
