// The Poiseuille scene of the studies on a square period (studies/scenes/startup_scene.h,
// make_square_startup_scene at its defaults: 1 mm gap, water, F = 2e-4 m/s^2, c = 10 U_ref =
// 2.5e-4 m/s, quintic kernel, h = dx, Morris walls, summation density, p = c^2 rho), built from
// the SPH core
// alone, for the benchmark that links a core with only these policies compiled in (policy_cost.cc:
// it cannot link the studies, which link the general core). tests/studies/cost/test_bench.cc checks that
// it is the studies' scene, particle for particle and field for field of the physics.
#pragma once

#include "sph/channel_fill.h"
#include "sph/kernels.h"
#include "sph/physics.h"

namespace sph_benchmark {

struct Scene {
  sph::ChannelParticles fill;
  sph::Physics physics;
};

inline Scene poiseuille_square_scene(int across) {
  const double gap = 1e-3, nu = 1e-6, rho0 = 1e3, force = 2e-4, spacing = gap / across;
  Scene s;
  sph::Physics& p = s.physics;
  p.kernel = sph::KernelType::quintic_spline;
  p.smoothing_length = spacing;
  p.density = sph::DensityForm::summation;
  p.viscosity = sph::ViscosityForm::morris;
  p.wall_model = sph::WallModel::morris;
  p.equation_of_state = sph::EquationOfState::absolute;
  p.sound_speed = 10.0 * (force * gap * gap / (8.0 * nu));  // Mach 0.1
  p.reference_density = rho0;
  p.body_force.x = force;
  p.speed_limit = 10.0 * force * gap * gap / (8.0 * nu);  // 10 U_ref
  const double support = sph::support_factor(p.kernel) * p.smoothing_length;
  s.fill = sph::fill_straight_channel({gap, 0.0, gap, 0.0, 0.0}, across, sph::wall_rows_for_support(support, spacing),
                                      {rho0, nu * rho0});
  return s;
}

}  // namespace sph_benchmark
