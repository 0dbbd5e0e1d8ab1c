// The particles' regularity, once per advection step (docs/physics.md section 1): the
// kernel-gradient correction of the viscous term and particle shifting.
#include "simulation.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <sstream>

#include "step_policies.h"

namespace sph {

// Once per advection step, from the moments of every particle's neighbourhood (walls included),
// V_j = m_j / rho_j: the kernel-gradient correction B_i = M_i^-1, M_i = sum_j V_j x_ji (x)
// grad_i W_ij = -sum_j V_j x_ij x_ij^T W'(r) / r (Bonet & Lok 1999; the identity where M_i is
// near singular), and the particle shift dr_i = -C h^2 sum_j V_j grad_i W_ij (Xu et al. 2009,
// Lind et al. 2012), at most 0.1 h, which the next drift adds: where the particles are uniform
// the sum vanishes; it points toward the denser side, and the shift away from it.
template <class Kernel>
void Simulation::regularity_pass() {
  Particles& p = particles_;
  const Kernel kernel(physics_.smoothing_length);
  const double h = physics_.smoothing_length;
  const bool correct = physics_.kernel_correction;
  const double shift = physics_.shifting_coefficient * h * h, max_shift = 0.1 * h;
  const std::size_t n = p.size();
#pragma omp parallel
  partitions_.regularity.for_each(n, [&](std::size_t i) {
    if (is_wall(p.kind[i])) return;
    double mxx = 0.0, mxy = 0.0, myy = 0.0, gx = 0.0, gy = 0.0;
    neighbours_.for_each_neighbour(i, p.x, p.y, [&](std::uint32_t j, double dx, double dy, double r2) {
      const double r = std::sqrt(r2);
      const double f = p.m[j] / p.rho[j] * kernel.derivative(r) / r;  // V_j grad_i W_ij = (dx, dy) f
      mxx -= f * dx * dx;
      mxy -= f * dx * dy;
      myy -= f * dy * dy;
      gx += f * dx;
      gy += f * dy;
    });
    if (correct) {
      const double det = mxx * myy - mxy * mxy, trace = mxx + myy;
      if (det > 1e-2 * trace * trace) {  // condition number below about 100
        p.correction_xx[i] = myy / det;
        p.correction_xy[i] = -mxy / det;
        p.correction_yy[i] = mxx / det;
      } else {
        p.correction_xx[i] = p.correction_yy[i] = 1.0;
        p.correction_xy[i] = 0.0;
      }
    }
    if (shift > 0.0) {
      double sx = -shift * gx, sy = -shift * gy;
      const double length = std::hypot(sx, sy);
      if (length > max_shift) {
        sx *= max_shift / length;
        sy *= max_shift / length;
      }
      p.shift_x[i] = sx;
      p.shift_y[i] = sy;
    }
  });
}

#define RBC_SPH_INSTANTIATE(K, unused) template void Simulation::regularity_pass<K>();
RBC_SPH_FOR_EACH_KERNEL(RBC_SPH_INSTANTIATE, 0)
#undef RBC_SPH_INSTANTIATE

}  // namespace sph
