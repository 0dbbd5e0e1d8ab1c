// The density pass (docs/physics.md section 1): the density by its form and the pressure from it.
#include "simulation.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <sstream>

#include "equation_of_state.h"
#include "step_policies.h"

namespace sph {

// Density (docs/physics.md section 1). Summation forms: thesis eq. 3.42 and 3.43, Hu & Adams 2006;
// continuity, thesis eq. 3.45, integrated as rho^{n+1} = rho^n + dt (d rho/dt)(x^{n+1}, v^{n+1/2});
// number_density_continuity integrates the number density's own rate, m_i sum_j v_ij . grad_i W_ij,
// which across phases of different rest density carries no spurious rate from the density jump.
// With Adami walls the wall densities come from the wall pressure instead (adami_wall_states).
// `form` is the run's density form, or continuity in dual time stepping's acoustic sub-steps: for
// a run whose form is the number density (or its continuity), the rate of that, d rho_i/dt = m_i sum_j
// v_ij . grad_i W_ij.
// With riemann_dissipation (density or full) the continuity rate adds the Riemann solver's
// acoustic diffusion, rho_i / c sum_j V_j (p_i - p_j) W'(r_ij) / rho0_ij over the fluid neighbours
// (Zhang, Hu & Adams 2017).
template <class Kernel>
void Simulation::density_pass(double dt, DensityForm form) {
  Particles& p = particles_;
  const Kernel kernel(physics_.smoothing_length);
  const double w0 = kernel.value(0.0);
  const std::size_t n = p.size();
  const bool number_density_rate =
      physics_.density == DensityForm::number_density || physics_.density == DensityForm::number_density_continuity;
  const bool skip_walls = physics_.wall_model == WallModel::adami;
  const double c2 = physics_.sound_speed * physics_.sound_speed;
  const double rho0 = physics_.reference_density, pb = physics_.background_pressure;
  const bool absolute = physics_.equation_of_state == EquationOfState::absolute;
  const double sound_speed = physics_.sound_speed;
  const bool riemann = physics_.riemann_dissipation != RiemannDissipation::none && is_continuity(form);
  // The new density and, from it, the pressure. The normalised summation and the Riemann
  // solver's diffusion read their neighbours' densities and pressures: they keep their results
  // apart (drho) until every particle has its sum.
  const bool reads_densities = form == DensityForm::normalised_summation || riemann;
  auto set_density = [&](std::size_t i, double value) {
    if (is_continuity(form)) p.rho[i] += dt * value;
    else p.rho[i] = value;
    p.p[i] = pressure(p.rho[i], p.rho0[i], c2, rho0, pb, absolute);
  };
#pragma omp parallel
  partitions_.density.for_each(n, [&](std::size_t i) {
    if (skip_walls && is_wall(p.kind[i])) return;
    double sum = 0.0, volume_sum = 0.0;
    switch (form) {
      case DensityForm::summation:
      case DensityForm::number_density: {
        // sum_j m_j W_ij (summation) or sum_j W_ij (number density), the particle's own term apart.
        const bool masses = form == DensityForm::summation;
        if constexpr (pair_loops_in_lanes) {
          Lanes lanes(0.0);
          const double* m = p.m.data();
          neighbours_.for_each_neighbour_block(
              i, p.x.data(), p.y.data(),
              [&](std::uint32_t, const LaneIndices& j, const Lanes&, const Lanes&, const Lanes& r2, LaneMask inside)
                  __attribute__((always_inline)) {
                    Lanes w = kernel.value(square_root(r2));
                    if (masses) w *= gather(m, j);
                    where(!inside, w) = 0.0;
                    lanes += w;
                  });
          sum = stdx::reduce(lanes);
        } else {
          neighbours_.for_each_neighbour(i, p.x, p.y, [&](std::uint32_t j, double, double, double r2) {
            sum += (masses ? p.m[j] : 1.0) * kernel.value(std::sqrt(r2));
          });
        }
        set_density(i, masses ? p.m[i] * w0 + sum : p.m[i] * (w0 + sum));
        break;
      }
      case DensityForm::normalised_summation:
        sum = p.m[i] * w0;
        volume_sum = p.m[i] / p.rho[i] * w0;
        neighbours_.for_each_neighbour(i, p.x, p.y, [&](std::uint32_t j, double, double, double r2) {
          const double w = kernel.value(std::sqrt(r2));
          sum += p.m[j] * w;
          volume_sum += p.m[j] / p.rho[j] * w;
        });
        p.drho[i] = sum / volume_sum;
        break;
      case DensityForm::continuity:
      case DensityForm::number_density_continuity: {
        double diffusion = 0.0;  // Riemann dissipation: sum_j V_j (p_i - p_j) W'_ij / rho0_ij
        neighbours_.for_each_neighbour(i, p.x, p.y, [&](std::uint32_t j, double dx, double dy, double r2) {
          const double r = std::sqrt(r2);
          const double dw = kernel.derivative(r);
          const double f = dw / r;  // grad_i W_ij = (x_ij / r) W'(r)
          const double rate = ((p.vx[i] - p.vx[j]) * dx + (p.vy[i] - p.vy[j]) * dy) * f;
          sum += number_density_rate ? rate : p.m[j] * rate;
          if (riemann && !is_wall(p.kind[j]))  // walls' states are boundary conditions, not a Riemann problem
            diffusion += p.m[j] / p.rho[j] * (p.p[i] - p.p[j]) / (0.5 * (p.rho0[i] + p.rho0[j])) * dw;
        });
        p.drho[i] = number_density_rate ? p.m[i] * sum : sum;
        if (riemann) p.drho[i] += p.rho[i] * diffusion / sound_speed;  // the Riemann solver's u* jump
        if (!reads_densities) set_density(i, p.drho[i]);
        break;
      }
    }
  });
  if (reads_densities) {
#pragma omp parallel for schedule(static)
    for (std::size_t i = 0; i < n; ++i)
      if (!(skip_walls && is_wall(p.kind[i]))) set_density(i, p.drho[i]);
  }
}

#define RBC_SPH_INSTANTIATE(K, unused) template void Simulation::density_pass<K>(double, DensityForm);
RBC_SPH_FOR_EACH_KERNEL(RBC_SPH_INSTANTIATE, 0)
#undef RBC_SPH_INSTANTIATE

}  // namespace sph
