// The viscous force of a pair of particles (docs/physics.md section 1): Morris 1997's coefficient,
// Hu & Adams 2006's with several phases, and the kernel-gradient correction of the pair. The
// momentum pass (momentum.cc) sums them with the pressure force in one loop; the implicit
// viscosity assembles its operator from the same coefficients.
#pragma once

#include <cstddef>

#include "particles.h"

namespace sph {

// The interface viscosity mu~_ij of two particles (Hu & Adams 2006): harmonic 2 mu_i mu_j /
// (mu_i + mu_j) or the arithmetic mean; T a double or the lanes of eight pairs (sph/lanes.h).
template <class T>
[[gnu::always_inline]] inline T interface_viscosity(double mu_i, const T& mu_j, bool harmonic) {
  return harmonic ? T(2.0 * mu_i * mu_j / (mu_i + mu_j)) : T(0.5 * (mu_i + mu_j));
}

// The Morris viscous pair coefficient c_ij of a_i = sum_j c_ij v_ij (c_ij <= 0): Morris 1997,
// m_j (mu_i + mu_j) r W'(r) / (rho_i rho_j (r^2 + eta^2)); with several phases Hu & Adams 2006,
// (V_i^2 + V_j^2) / m_i mu~_ij r W'(r) / (r^2 + eta^2), `volumes` = (V_i^2 + V_j^2) / m_i.
// m_i c_ij is symmetric in i and j in both forms.
template <bool multiphase>
inline double viscous_pair_coefficient(const Particles& p, std::size_t i, std::size_t j, double r, double r2,
                                       double dw, double eta2, bool harmonic, double volumes) {
  if constexpr (multiphase) {
    const double mu_ij = interface_viscosity(p.mu[i], p.mu[j], harmonic);
    return volumes * mu_ij * r * dw / (r2 + eta2);
  } else {
    (void)harmonic;
    (void)volumes;
    return p.m[j] * (p.mu[i] + p.mu[j]) * r * dw / (p.rho[i] * p.rho[j] * (r2 + eta2));
  }
}

// The kernel-gradient correction of a viscous pair (Physics::kernel_correction): x_ij . B grad_i W_ij
// over x_ij . grad_i W_ij, e^T B e with e = x_ij / r, B the pair's mean (B_i + B_j) / 2, symmetric
// in i and j; B_i alone for a wall neighbour (walls have none of their own).
inline double correction_factor(const Particles& p, std::size_t i, std::size_t j, double dx, double dy, double r2) {
  double bxx = p.correction_xx[i], bxy = p.correction_xy[i], byy = p.correction_yy[i];
  if (!is_wall(p.kind[j])) {
    bxx = 0.5 * (bxx + p.correction_xx[j]);
    bxy = 0.5 * (bxy + p.correction_xy[j]);
    byy = 0.5 * (byy + p.correction_yy[j]);
  }
  return (bxx * dx * dx + 2.0 * bxy * dx * dy + byy * dy * dy) / r2;
}
}  // namespace sph
