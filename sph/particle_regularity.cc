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
// near singular), and the particle shift dr_i = -C s_i h^2 sum_j V_j grad_i W_ij (Xu et al. 2009,
// Lind et al. 2012; s_i = 1, or by speed 4 |v_i| tau / h over the advection step tau), at most
// 0.1 h, which the next drift adds: where the particles are uniform the sum vanishes; it points
// toward the denser side, and the shift away from it. The shifted particle carries the velocity
// of the place it moves to, v_i + (grad v)_i dr_i (Lind et al. 2012's Taylor correction;
// docs/physics.md section 1, particle shifting), with the gradient from the fluid neighbours
// alone, corrected by their own moments: (grad v)_i = sum_j V_j (v_j - v_i) (x) grad_i W_ij
// M_f^-1, exact for a linear field however the support is cut by a wall.
template <class Kernel>
void Simulation::regularity_pass() {
  Particles& p = particles_;
  const Kernel kernel(physics_.smoothing_length);
  const double h = physics_.smoothing_length;
  const bool correct = physics_.kernel_correction;
  const double shift = physics_.shifting_coefficient * h * h, max_shift = 0.1 * h;
  const bool by_speed = physics_.shifting_scale == ShiftingScale::speed;
  const std::size_t n = p.size();
#pragma omp parallel
  partitions_.regularity.for_each(n, [&](std::size_t i) {
    if (is_wall(p.kind[i])) return;
    double mxx = 0.0, mxy = 0.0, myy = 0.0, gx = 0.0, gy = 0.0;
    // The fluid neighbours' moments and velocity differences, for the velocity gradient.
    double fxx = 0.0, fxy = 0.0, fyy = 0.0, uxx = 0.0, uxy = 0.0, uyx = 0.0, uyy = 0.0;
    neighbours_.for_each_neighbour(i, p.x, p.y, [&](std::uint32_t j, double dx, double dy, double r2) {
      const double r = std::sqrt(r2);
      const double f = p.m[j] / p.rho[j] * kernel.derivative(r) / r;  // V_j grad_i W_ij = (dx, dy) f
      mxx -= f * dx * dx;
      mxy -= f * dx * dy;
      myy -= f * dy * dy;
      gx += f * dx;
      gy += f * dy;
      if (shift > 0.0 && !is_wall(p.kind[j])) {
        fxx -= f * dx * dx;
        fxy -= f * dx * dy;
        fyy -= f * dy * dy;
        const double du = p.vx[j] - p.vx[i], dv = p.vy[j] - p.vy[i];
        uxx += f * du * dx;
        uxy += f * du * dy;
        uyx += f * dv * dx;
        uyy += f * dv * dy;
      }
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
      const double scale =
          by_speed ? std::min(1.0, 4.0 * std::hypot(p.vx[i], p.vy[i]) * advection_interval_ / h) : 1.0;
      double sx = -shift * scale * gx, sy = -shift * scale * gy;
      const double length = std::hypot(sx, sy);
      if (length > max_shift) {
        sx *= max_shift / length;
        sy *= max_shift / length;
      }
      p.shift_x[i] = sx;
      p.shift_y[i] = sy;
      // (grad v) dr with grad v = (sum V dv (x) grad W) M_f^-1; uncorrected where M_f is near singular.
      const double det = fxx * fyy - fxy * fxy, trace = fxx + fyy;
      double bxx = 1.0, bxy = 0.0, byy = 1.0;
      if (det > 1e-2 * trace * trace) {
        bxx = fyy / det;
        bxy = -fxy / det;
        byy = fxx / det;
      }
      const double ux = uxx * bxx + uxy * bxy, uy = uxx * bxy + uxy * byy;  // du/dx, du/dy
      const double vx = uyx * bxx + uyy * bxy, vy = uyx * bxy + uyy * byy;  // dv/dx, dv/dy
      p.shift_vx[i] = ux * sx + uy * sy;
      p.shift_vy[i] = vx * sx + vy * sy;
    }
  });
}

#define RBC_SPH_INSTANTIATE(K, unused) template void Simulation::regularity_pass<K>();
RBC_SPH_FOR_EACH_KERNEL(RBC_SPH_INSTANTIATE, 0)
#undef RBC_SPH_INSTANTIATE

}  // namespace sph
