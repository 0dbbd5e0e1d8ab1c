// A doubly periodic box of jittered fluid particles with random velocities (no walls, no body
// force), and its total momentum and kinetic energy: what the step-loop suites conserve or watch
// decay (test_simulation.cc, test_implicit_viscosity.cc). The physics is each suite's own.
#pragma once

#include <cmath>
#include <random>

#include "sph/cell_list.h"
#include "sph/particles.h"
#include "sph/physics.h"

namespace sph_test {

struct Box {
  sph::Particles particles;
  sph::Domain domain;
  sph::Physics physics;  // reference_density set; the rest is the caller's
};

// n x n particles of spacing dx, lattice positions jittered by up to `jitter` x dx in each
// direction, each velocity component uniform in (-speed, speed); water-like rho0 and mu.
inline Box jittered_periodic_box(int n, double dx, double jitter, double speed, unsigned seed,
                                 double rho0 = 1e3, double mu = 1e-3) {
  Box b;
  std::mt19937 random(seed);
  std::uniform_real_distribution<double> shift(-jitter * dx, jitter * dx), velocity(-speed, speed);
  for (int j = 0; j < n; ++j)
    for (int i = 0; i < n; ++i) {
      const std::size_t k = b.particles.add(sph::Kind::fluid, (i + 0.5) * dx + shift(random),
                                            (j + 0.5) * dx + shift(random), rho0 * dx * dx, rho0, mu);
      b.particles.vx[k] = velocity(random);
      b.particles.vy[k] = velocity(random);
    }
  b.domain = {0.0, n * dx, 0.0, n * dx, true};
  b.physics.reference_density = rho0;
  return b;
}

// sum m v, and sum m |v| as the scale round-off is measured against; sum m |v|^2 / 2.
struct Momentum {
  double x = 0.0, y = 0.0, scale = 0.0, kinetic_energy = 0.0;
};

inline Momentum total_momentum(const sph::Particles& p) {
  Momentum m;
  for (std::size_t i = 0; i < p.size(); ++i) {
    m.x += p.m[i] * p.vx[i];
    m.y += p.m[i] * p.vy[i];
    m.scale += p.m[i] * std::hypot(p.vx[i], p.vy[i]);
    m.kinetic_energy += 0.5 * p.m[i] * (p.vx[i] * p.vx[i] + p.vy[i] * p.vy[i]);
  }
  return m;
}

}  // namespace sph_test
