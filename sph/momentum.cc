// The forces (docs/physics.md section 1): the momentum pass, one fused loop over the pairs for the
// pressure force, the viscous force (viscous_force.h, with the wall models' velocities of
// wall_models.h), the membrane's repulsion, XSPH and the Riemann solver's dissipation; and the
// strain-rate form's first pass.
#include "simulation.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <sstream>

#include "lanes.h"
#include "step_policies.h"
#include "viscous_force.h"
#include "wall_models.h"

namespace sph {

// Deviatoric strain rate (thesis eq. 3.49-3.50, Liu & Liu 2003 eq. 4.46 in 2D):
// eps^{ab}_i = L^{ab} + L^{ba} - delta^{ab} (L^{xx} + L^{yy}), L^{ab} = sum_j (m_j / rho_j) v_ji^a
// d W_ij / d x_i^b, with the wall model's velocities for wall neighbours.
template <class Kernel, WallModel wall>
void Simulation::strain_rate_pass() {
  Particles& p = particles_;
  const Kernel kernel(physics_.smoothing_length);
  const double beta_max = physics_.morris_beta_max;
  const std::size_t n = p.size();
#pragma omp parallel
  partitions_.strain_rate.for_each(n, [&](std::size_t i) {
    double lxx = 0.0, lxy = 0.0, lyx = 0.0, lyy = 0.0;
    neighbours_.for_each_neighbour(i, p.x, p.y, [&](std::uint32_t j, double dx, double dy, double r2) {
      const double r = std::sqrt(r2);
      const double f = p.m[j] / p.rho[j] * kernel.derivative(r) / r;
      double vx, vy;
      viscous_velocity_difference<wall>(p, i, j, dx, dy, beta_max, vx, vy);
      // v_ji = -v_ij
      lxx -= vx * dx * f;
      lxy -= vx * dy * f;
      lyx -= vy * dx * f;
      lyy -= vy * dy * f;
    });
    p.strain_xx[i] = lxx - lyy;
    p.strain_yy[i] = lyy - lxx;
    p.strain_xy[i] = lxy + lyx;
  });
}

// The repulsion of two particles closer than `range` over m_i, F_ij / m_i = D [(R/r)^12 - (R/r)^4]
// x_ij / r^2 / m_i (thesis eq. 3.53): the factor of x_ij; T a double or the lanes of eight pairs.
template <class T>
[[gnu::always_inline]] inline T repulsion_factor(double strength, const T& range, const T& r2, double inv_m_i) {
  const T s2 = range * range / r2, s4 = s2 * s2;
  return strength * (s4 * s4 * s4 - s4) / r2 * inv_m_i;
}

// Momentum (thesis eq. 3.47; Morris 1997) for every particle but the walls:
// dv_i/dt = - sum_j m_j (p_i / rho_i^2 + p_j / rho_j^2) grad_i W_ij + viscous_i + F(t);
// with XSPH (thesis eq. 3.52, with v_ij: the thesis' x_ij is a typo) alongside.
// With several phases, the multiphase form of Hu & Adams 2006 (eq. 8 there), V_i = m_i / rho_i:
// dv_i/dt = 1/m_i sum_j (V_i^2 + V_j^2) [-p~_ij grad_i W_ij + mu~_ij (x_ij . grad_i W_ij)
//           / (r^2 + eta^2) v_ij], p~_ij = (rho_j p_i + rho_i p_j) / (rho_i + rho_j),
// mu~_ij the interface viscosity; it reduces to the form above for a single phase, and a uniform
// pressure exerts no force across a density jump. With a cell, every two particles closer than r0
// also repel (membrane.h), but the ring neighbours on a membrane: the membranes of other cells,
// the fluid, the walls; two fluid particles closer than r0 / 2. riemann_dissipation = full adds the
// Riemann solver's dissipative pressure to each pair's (physics.h). With dual time stepping the viscous
// part goes to prior_ax, held over the advection step; ViscousTerm::none leaves it out.
template <class Kernel, ViscousTerm viscous, WallModel wall, bool multiphase>
void Simulation::momentum_pass() {
  Particles& p = particles_;
  const Kernel kernel(physics_.smoothing_length);
  const double eta2 = physics_.viscous_regularisation * physics_.smoothing_length * physics_.smoothing_length;
  const double beta_max = physics_.morris_beta_max;
  const double xsph = physics_.xsph_epsilon;
  const double force_factor = physics_.body_force.factor(rates_time_);
  const double fx = physics_.body_force.x * force_factor, fy = physics_.body_force.y * force_factor;
  const bool per_unit_volume = physics_.body_force.per_unit_volume;
  const double rho0 = physics_.reference_density;
  const bool harmonic = physics_.interface_viscosity == InterfaceViscosity::harmonic;
  const double repulsion = has_cell() ? membranes_[0].laws.repulsion_strength : 0.0;
  const double r0 = has_cell() ? membranes_[0].laws.repulsion_range : 0.0;
  const std::int32_t* ring_sizes = ring_sizes_.data();
  const std::size_t n = p.size();
  constexpr bool implicit = viscous == ViscousTerm::implicit_morris;
  constexpr bool viscous_in_sum = viscous == ViscousTerm::morris || viscous == ViscousTerm::strain_rate;
  const bool dual = dual_, correct = physics_.kernel_correction;
  const bool riemann = physics_.riemann_dissipation == RiemannDissipation::full;
  const double sound_speed = physics_.sound_speed;
  ViscousOperator& op = viscous_operator_;
  if constexpr (implicit) op.resize(n, neighbours_.entries());
  const double radius2 = neighbours_.radius_squared();
  // The pair loop in SIMD lanes where the pair holds nothing but what they compute: the pressure,
  // the repulsion and Morris's viscous term, explicit or the implicit operator's weights.
  const bool lanes = pair_loops_in_lanes && (viscous == ViscousTerm::morris || implicit) && !riemann && !correct &&
                     !(xsph > 0.0);
  std::uint64_t pairs = 0;
  double max_a2 = 0.0;
#pragma omp parallel reduction(+ : pairs) reduction(max : max_a2)
  partitions_.momentum.for_each(n, [&](std::size_t i) {
    if (is_wall(p.kind[i])) return;
    const double pi_over_rho2 = p.p[i] / (p.rho[i] * p.rho[i]);
    const double v_i = p.m[i] / p.rho[i], inv_m_i = 1.0 / p.m[i];
    const bool membrane_i = multiphase && p.kind[i] == Kind::membrane;
    double ax = 0.0, ay = 0.0, xsph_x = 0.0, xsph_y = 0.0;
    double viscous_x = 0.0, viscous_y = 0.0;
    double wall_diagonal = 0.0, wall_source_x = 0.0, wall_source_y = 0.0;  // implicit viscosity
    std::uint64_t my_pairs = 0;
    auto pair = [&](std::uint32_t k, std::uint32_t j, double dx, double dy, double r2) {
      ++my_pairs;
      const double r = std::sqrt(r2);
      const double dw = kernel.derivative(r);
      const double f = dw / r;  // grad_i W_ij = (dx, dy) f
      double volumes = 0.0;     // (V_i^2 + V_j^2) / m_i, the multiphase weight
      // The Riemann solver's dissipative pressure between approaching particles (Zhang, Hu & Adams
      // 2017, with their low-dissipation limiter; docs/physics.md section 1, density):
      // 1/2 rho0_ij w min(3 w, c), w = -v_ij . x_ij / r, added to the pair's pressure.
      double dissipation = 0.0;
      if (riemann) {
        const double w = -((p.vx[i] - p.vx[j]) * dx + (p.vy[i] - p.vy[j]) * dy) / r;
        if (w > 0.0) dissipation = 0.25 * (p.rho0[i] + p.rho0[j]) * w * std::min(3.0 * w, sound_speed);
      }
      if constexpr (multiphase) {
        const double v_j = p.m[j] / p.rho[j];
        volumes = (v_i * v_i + v_j * v_j) * inv_m_i;
        const double p_ij = (p.rho[j] * p.p[i] + p.rho[i] * p.p[j]) / (p.rho[i] + p.rho[j]) + dissipation;
        ax -= volumes * p_ij * f * dx;
        ay -= volumes * p_ij * f * dy;
        // Membrane repulsion, F_ij = D [(r0/r)^12 - (r0/r)^4] x_ij / r^2 (thesis eq. 3.53), between
        // any two particles closer than r0 but ring neighbours; two fluid particles (plasma or
        // cytoplasm) by the same law with half the range (docs/physics.md section 3).
        const bool fluid_pair = !membrane_i && p.kind[j] != Kind::membrane && !is_wall(p.kind[j]);
        const double range = fluid_pair ? 0.5 * r0 : r0;
        if (r < range) {
          bool neighbours_on_ring = false;
          if (membrane_i && p.kind[j] == Kind::membrane && p.cell[i] == p.cell[j]) {
            const std::int32_t d = std::abs(p.ring[i] - p.ring[j]);
            neighbours_on_ring = d == 1 || d == ring_sizes[p.cell[i]] - 1;
          }
          if (!neighbours_on_ring) {
            const double push = repulsion_factor(repulsion, range, r2, inv_m_i);
            ax += push * dx;
            ay += push * dy;
          }
        }
      } else {
        double pressure = -p.m[j] * (pi_over_rho2 + p.p[j] / (p.rho[j] * p.rho[j])) * f;
        if (riemann) pressure -= p.m[j] * 2.0 * dissipation / (p.rho[i] * p.rho[j]) * f;
        ax += pressure * dx;
        ay += pressure * dy;
      }
      if constexpr (viscous == ViscousTerm::morris) {
        // Morris 1997: m_j (mu_i + mu_j) x_ij . grad_i W_ij / (rho_i rho_j (r^2 + eta^2)) v_ij
        double vx, vy;
        viscous_velocity_difference<wall>(p, i, j, dx, dy, beta_max, vx, vy);
        double coefficient = viscous_pair_coefficient<multiphase>(p, i, j, r, r2, dw, eta2, harmonic, volumes);
        if (correct) coefficient *= correction_factor(p, i, j, dx, dy, r2);
        viscous_x += coefficient * vx;
        viscous_y += coefficient * vy;
      } else if constexpr (viscous == ViscousTerm::strain_rate) {
        // Thesis eq. 3.47-3.48: sum_j m_j (mu_i eps_i / rho_i^2 + mu_j eps_j / rho_j^2) . grad_i W_ij
        const double si = p.mu[i] / (p.rho[i] * p.rho[i]), sj = p.mu[j] / (p.rho[j] * p.rho[j]);
        const double sxx = si * p.strain_xx[i] + sj * p.strain_xx[j];
        const double sxy = si * p.strain_xy[i] + sj * p.strain_xy[j];
        const double syy = si * p.strain_yy[i] + sj * p.strain_yy[j];
        viscous_x += p.m[j] * (sxx * dx + sxy * dy) * f;
        viscous_y += p.m[j] * (sxy * dx + syy * dy) * f;
      } else if constexpr (implicit) {
        // Implicit: not in the sum, but the pair's part of the viscous operator (implicit_viscosity.h)
        // at these positions: w_ij = -m_i c_ij for a neighbour that is not a wall; a wall neighbour
        // adds -m_i c_ij (beta_ij v_i - g_ij) with beta = 1, g = v_j (dummy walls), beta = 1,
        // g = 2 v_w - v~ (Adami: v~ of this step, so the extrapolation lags the solve by a half
        // step), or Morris 1997's beta and g = beta v_w (Morris walls).
        double w = -p.m[i] * viscous_pair_coefficient<multiphase>(p, i, j, r, r2, dw, eta2, harmonic, volumes);
        if (correct) w *= correction_factor(p, i, j, dx, dy, r2);
        if (!is_wall(p.kind[j])) {
          op.weight[k] = w;
        } else if constexpr (wall == WallModel::morris) {
          const double beta = morris_wall_factor(p, j, dx, dy, beta_max);
          wall_diagonal += w * beta;
          wall_source_x += w * beta * p.vx[j];
          wall_source_y += w * beta * p.vy[j];
        } else {
          const double gx = wall == WallModel::adami ? p.ghost_vx[j] : p.vx[j];
          const double gy = wall == WallModel::adami ? p.ghost_vy[j] : p.vy[j];
          wall_diagonal += w;
          wall_source_x += w * gx;
          wall_source_y += w * gy;
        }
      }
      if (xsph > 0.0) {
        const double w = p.m[j] / p.rho[j] * kernel.value(r);
        xsph_x -= w * (p.vx[i] - p.vx[j]);
        xsph_y -= w * (p.vy[i] - p.vy[j]);
      }
    };
    if (lanes) {
      // Nothing in the pair but the pressure, the repulsion and Morris's viscous term: the same
      // sums in SIMD lanes (sph/lanes.h), eight list entries at a time.
      Lanes lane_ax(0.0), lane_ay(0.0), lane_viscous_x(0.0), lane_viscous_y(0.0);
      Lanes lane_wall_diagonal(0.0), lane_wall_source_x(0.0), lane_wall_source_y(0.0);
      const double vx_i = p.vx[i], vy_i = p.vy[i], mu_i = p.mu[i], rho_i = p.rho[i], p_i = p.p[i], m_i = p.m[i];
      const std::uint32_t end = neighbours_.entries_end(i);
      neighbours_.for_each_neighbour_block(
          i, p.x.data(), p.y.data(),
          [&](std::uint32_t k0, const LaneIndices& j, const Lanes& dx, const Lanes& dy, const Lanes& r2,
              LaneMask inside) __attribute__((always_inline)) {
            const Lanes r = square_root(r2), dw = kernel.derivative(r), f = dw / r;
            const Lanes m_j = gather(p.m.data(), j), rho_j = gather(p.rho.data(), j), p_j = gather(p.p.data(), j);
            const Lanes mu_j = gather(p.mu.data(), j);
            const Lanes kind_j([&](auto l) { return double(p.kind[j[l]]); });
            const LaneMask walls = kind_j == double(Kind::wall) && inside;
            Lanes pressure, coefficient;
            if constexpr (multiphase) {
              const Lanes v_j = m_j / rho_j, volumes = (v_i * v_i + v_j * v_j) * inv_m_i;
              pressure = -volumes * (rho_j * p_i + rho_i * p_j) / (rho_i + rho_j) * f;
              const Lanes mu_ij = interface_viscosity(mu_i, mu_j, harmonic);
              coefficient = volumes * mu_ij * r * dw / (r2 + eta2);
              // The repulsion, r0 from a membrane or wall particle, r0 / 2 between two fluid ones.
              Lanes range(r0);
              if (!membrane_i) where(kind_j == double(Kind::fluid) || kind_j == double(Kind::cytoplasm), range) = 0.5 * r0;
              LaneMask near = inside && r < range;
              if (stdx::any_of(near)) {
                if (membrane_i) {
                  const std::int32_t ring_i = p.ring[i], cell_i = p.cell[i], ring_size = ring_sizes[cell_i];
                  const Lanes on_ring([&](auto l) {
                    const std::uint32_t jl = j[l];
                    if (p.kind[jl] != Kind::membrane || p.cell[jl] != cell_i) return 0.0;
                    const std::int32_t d = std::abs(ring_i - p.ring[jl]);
                    return d == 1 || d == ring_size - 1 ? 1.0 : 0.0;
                  });
                  near = near && on_ring < 0.5;
                }
                Lanes push = repulsion_factor(repulsion, range, r2, inv_m_i);
                where(!near, push) = 0.0;
                lane_ax += push * dx;
                lane_ay += push * dy;
              }
            } else {
              pressure = -m_j * (pi_over_rho2 + p_j / (rho_j * rho_j)) * f;
              coefficient = m_j * (mu_i + mu_j) * r * dw / (rho_i * rho_j * (r2 + eta2));
            }
            where(!inside, pressure) = 0.0;
            where(!inside, coefficient) = 0.0;
            lane_ax += pressure * dx;
            lane_ay += pressure * dy;
            my_pairs += static_cast<std::uint64_t>(stdx::popcount(inside));
            // Morris walls: the velocity difference to a wall neighbour extrapolated by beta
            // (wall_models.h, morris_wall_factor)
            Lanes beta(1.0);
            const bool any_wall = stdx::any_of(walls);
            if constexpr (wall == WallModel::morris) {
              if (any_wall) {
                const Lanes d_b = gather(p.wall_depth.data(), j);
                const Lanes d_a = dx * gather(p.wall_nx.data(), j) + dy * gather(p.wall_ny.data(), j) - d_b;
                where(walls, beta) = stdx::min(Lanes(beta_max), 1.0 + d_b / d_a);
                where(walls && !(d_a > 0.0), beta) = beta_max;
              }
            }
            if constexpr (implicit) {
              // The operator's weights w_ij = -m_i c_ij of this block's entries, a wall
              // neighbour's on the diagonal and in the source instead (as the scalar pair above).
              const Lanes w = -m_i * coefficient;
              Lanes weight = w;
              where(walls, weight) = 0.0;
              const std::uint32_t count = std::min<std::uint32_t>(lane_count, end - k0);
              if (count == lane_count) {
                weight.copy_to(op.weight.data() + k0, stdx::element_aligned);
              } else {
                for (std::uint32_t l = 0; l < count; ++l) op.weight[k0 + l] = weight[l];
              }
              if (any_wall) {
                Lanes wall_w = w * beta;
                where(!walls, wall_w) = 0.0;
                const double* gx = wall == WallModel::adami ? p.ghost_vx.data() : p.vx.data();
                const double* gy = wall == WallModel::adami ? p.ghost_vy.data() : p.vy.data();
                lane_wall_diagonal += wall_w;
                lane_wall_source_x += wall_w * gather(gx, j);
                lane_wall_source_y += wall_w * gather(gy, j);
              }
            } else {
              // v_ij, with the wall model's velocity for a wall neighbour (wall_models.h)
              Lanes vx = vx_i - gather(p.vx.data(), j), vy = vy_i - gather(p.vy.data(), j);
              if constexpr (wall == WallModel::morris) {
                vx *= beta;
                vy *= beta;
              } else if constexpr (wall == WallModel::adami) {
                if (any_wall) {
                  where(walls, vx) = vx_i - gather(p.ghost_vx.data(), j);
                  where(walls, vy) = vy_i - gather(p.ghost_vy.data(), j);
                }
              }
              lane_viscous_x += coefficient * vx;
              lane_viscous_y += coefficient * vy;
            }
          });
      ax = stdx::reduce(lane_ax);
      ay = stdx::reduce(lane_ay);
      if constexpr (implicit) {
        op.wall_diagonal[i] = stdx::reduce(lane_wall_diagonal);
        op.wall_source_x[i] = stdx::reduce(lane_wall_source_x);
        op.wall_source_y[i] = stdx::reduce(lane_wall_source_y);
      } else {
        viscous_x = stdx::reduce(lane_viscous_x);
        viscous_y = stdx::reduce(lane_viscous_y);
      }
    } else if constexpr (implicit) {
      // Every list entry, so that the operator's weights are indexed like the list.
      neighbours_.for_each_entry(i, p.x, p.y, [&](std::uint32_t k, std::uint32_t j, double dx, double dy, double r2) {
        op.weight[k] = 0.0;
        if (r2 < radius2) pair(k, j, dx, dy, r2);
      });
      op.wall_diagonal[i] = wall_diagonal;
      op.wall_source_x[i] = wall_source_x;
      op.wall_source_y[i] = wall_source_y;
    } else {
      (void)radius2;
      neighbours_.for_each_neighbour(i, p.x, p.y,
                                     [&](std::uint32_t j, double dx, double dy, double r2) { pair(0, j, dx, dy, r2); });
    }
    // The body force: the same acceleration for every phase, or the same force per unit volume.
    const double force_scale = multiphase && per_unit_volume ? rho0 / p.rho0[i] : 1.0;
    ax += fx * force_scale;
    ay += fy * force_scale;
    if (viscous_in_sum && dual) {
      p.prior_ax[i] = viscous_x;
      p.prior_ay[i] = viscous_y;
    } else {
      ax += viscous_x;
      ay += viscous_y;
    }
    p.ax[i] = ax;
    p.ay[i] = ay;
    p.xsph_vx[i] = xsph * xsph_x;
    p.xsph_vy[i] = xsph * xsph_y;
    pairs += my_pairs;
    const double total_x = dual ? ax + p.prior_ax[i] : ax, total_y = dual ? ay + p.prior_ay[i] : ay;
    max_a2 = std::max(max_a2, total_x * total_x + total_y * total_y);
  });
  pair_interactions_ += pairs;
  max_acceleration_ = std::max(std::sqrt(max_a2), physics_.body_force.magnitude_bound());
}

#define RBC_SPH_STRAIN_RATE(W, K) template void Simulation::strain_rate_pass<K, W>();
#define RBC_SPH_STRAIN_RATE_KERNEL(K, unused) RBC_SPH_FOR_EACH_WALL(RBC_SPH_STRAIN_RATE, K)
RBC_SPH_FOR_EACH_KERNEL(RBC_SPH_STRAIN_RATE_KERNEL, 0)
#undef RBC_SPH_STRAIN_RATE_KERNEL
#undef RBC_SPH_STRAIN_RATE

#define RBC_SPH_MOMENTUM(M, K, V, W) template void Simulation::momentum_pass<K, V, W, M>();
#define RBC_SPH_MOMENTUM_WALL(W, K, V) RBC_SPH_FOR_EACH_PHASES(RBC_SPH_MOMENTUM, K, V, W)
#define RBC_SPH_MOMENTUM_VISCOUS(V, K) RBC_SPH_FOR_EACH_WALL(RBC_SPH_MOMENTUM_WALL, K, V)
#define RBC_SPH_MOMENTUM_KERNEL(K, unused) RBC_SPH_FOR_EACH_VISCOUS(RBC_SPH_MOMENTUM_VISCOUS, K)
RBC_SPH_FOR_EACH_KERNEL(RBC_SPH_MOMENTUM_KERNEL, 0)
#undef RBC_SPH_MOMENTUM_KERNEL
#undef RBC_SPH_MOMENTUM_VISCOUS
#undef RBC_SPH_MOMENTUM_WALL
#undef RBC_SPH_MOMENTUM

}  // namespace sph
