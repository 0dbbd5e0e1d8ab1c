// The equation of state (docs/physics.md section 1), read by the density pass and by every pass
// that needs a particle's pressure from its density.
#pragma once

namespace sph {

// Equation of state (thesis eq. 3.51): p = c^2 rho, or p = c^2 (rho - rho0) + p_b. Where phases of
// different rest density rho0_i meet, each phase has its own sound speed, c_i^2 = c^2 rho0 / rho0_i,
// so that every phase is at the same pressure at its own rest density: p = c^2 rho0 (rho / rho0_i),
// or p = c^2 rho0 (rho - rho0_i) / rho0_i + p_b (identical to the above for a single phase).
inline double pressure(double rho, double rho0_i, double c2, double rho0, double pb, bool absolute) {
  const double c2_i = c2 * (rho0 / rho0_i);
  return absolute ? c2_i * rho : c2_i * (rho - rho0_i) + pb;
}

}  // namespace sph
