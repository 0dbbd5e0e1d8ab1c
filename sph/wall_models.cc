// The Adami wall's states (docs/physics.md section 1, "Walls"): the wall particles' pressure,
// density and velocity from their fluid neighbours, before the pair loop; the wall models'
// velocities in the viscous term are wall_models.h's.
#include "simulation.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <sstream>

#include "step_policies.h"
#include "wall_models.h"

namespace sph {

// Adami, Hu & Adams 2012 (section 2.3): wall pressure from the Shepard-weighted fluid
// pressure plus the body-force term, p_w = [sum_f p_f W_wf + (g - a_w) . sum_f rho_f r_wf W_wf] /
// sum_f W_wf; wall density from the inverse equation of state; the wall velocity seen by the
// viscous term 2 v_w - v~, v~ = sum_f v_f W_wf / sum_f W_wf.
template <class Kernel>
void Simulation::adami_wall_states() {
  Particles& p = particles_;
  const Kernel kernel(physics_.smoothing_length);
  const double c2 = physics_.sound_speed * physics_.sound_speed;
  const double rho0 = physics_.reference_density, pb = physics_.background_pressure;
  const bool absolute = physics_.equation_of_state == EquationOfState::absolute;
  const double force_factor = physics_.body_force.factor(rates_time_);
  const double gx = physics_.body_force.x * force_factor, gy = physics_.body_force.y * force_factor;
  const std::size_t n = p.size();
#pragma omp parallel
  partitions_.wall_states.for_each(n, [&](std::size_t i) {
    if (!is_wall(p.kind[i])) return;
    double sum_w = 0.0, sum_pw = 0.0, sum_rx = 0.0, sum_ry = 0.0, sum_vx = 0.0, sum_vy = 0.0;
    neighbours_.for_each_neighbour(i, p.x, p.y, [&](std::uint32_t j, double dx, double dy, double r2) {
      if (is_wall(p.kind[j])) return;
      const double w = kernel.value(std::sqrt(r2));
      sum_w += w;
      sum_pw += p.p[j] * w;
      sum_rx += p.rho[j] * dx * w;
      sum_ry += p.rho[j] * dy * w;
      sum_vx += p.vx[j] * w;
      sum_vy += p.vy[j] * w;
    });
    if (sum_w > 0.0) {
      // The walls move at constant velocity here, so a_w = 0.
      p.p[i] = (sum_pw + gx * sum_rx + gy * sum_ry) / sum_w;
      p.ghost_vx[i] = 2.0 * p.vx[i] - sum_vx / sum_w;
      p.ghost_vy[i] = 2.0 * p.vy[i] - sum_vy / sum_w;
    } else {
      p.p[i] = absolute ? c2 * rho0 : pb;
      p.ghost_vx[i] = p.vx[i];
      p.ghost_vy[i] = p.vy[i];
    }
    p.rho[i] = absolute ? p.p[i] / c2 : rho0 + (p.p[i] - pb) / c2;
  });
}

#define RBC_SPH_INSTANTIATE(K, unused) template void Simulation::adami_wall_states<K>();
RBC_SPH_FOR_EACH_KERNEL(RBC_SPH_INSTANTIATE, 0)
#undef RBC_SPH_INSTANTIATE

}  // namespace sph
