// The wall models against the hydrostatic column (Adami, Hu & Adams 2012, section 4.1): fluid at
// rest between two walls, gravity g normal to them; the exact state is zero velocity and a
// pressure linear in depth. Adami's wall pressure carries the body-force term (g . sum_f rho_f
// r_wf W_wf) / sum_f W_wf (docs/physics.md section 1, "Walls"), the only place it acts: in every
// straight-channel flow the body force runs along the walls and the term is zero.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "lattice_sums.h"
#include "sph/channel_fill.h"
#include "sph/simulation.h"

namespace {

constexpr double column_height = 1.0, gravity = 1.0, rest_density = 1.0;
constexpr int particles_across = 20;

struct Column {
  double slope = 0.0;           // dp/dy of the least-squares line through the fluid's pressures
  double mean_density = 0.0;    // of the fluid particles
  double profile_error = 0.0;   // max_i |p_i - the line| / (rho0 g H)
  double largest_speed = 0.0;   // max_i |v_i| / sqrt(g H)
};

// H = 1, 20 particles across, a period of one height; the Adami/SPHinXsys numerics (Wendland C2 at
// h = 1.3 dx, summation density, the equation of state without a background pressure), c = 10
// sqrt(g H) (the density varies by g H / c^2 = 1% over the depth) and nu = 0.1, which damps the
// start's sound waves (decay time H^2 / (pi^2 nu) = 1) to rest by t = 20.
Column hydrostatic_column(sph::WallModel wall_model) {
  const double dx = column_height / particles_across, nu = 0.1;
  sph::Physics physics;
  physics.kernel = sph::KernelType::wendland_c2;
  physics.smoothing_length = 1.3 * dx;
  physics.wall_model = wall_model;
  physics.equation_of_state = sph::EquationOfState::relative;
  physics.density = sph::DensityForm::summation;
  physics.sound_speed = 10.0 * std::sqrt(gravity * column_height);
  physics.reference_density = rest_density;
  physics.body_force.y = -gravity;
  sph::StraightChannel channel;
  channel.period = column_height;
  channel.upper_wall_y = column_height;
  const int rows = sph::wall_rows_for_support(sph::support_factor(physics.kernel) * physics.smoothing_length, dx);
  sph::ChannelParticles fill =
      sph::fill_straight_channel(channel, particles_across, rows, {rest_density, nu * rest_density});
  sph::Simulation simulation(fill.particles, physics, fill.domain);
  simulation.advance_to(20.0);

  const sph::Particles& p = simulation.particles();
  double n = 0, sy = 0, sp = 0, syy = 0, syp = 0, srho = 0;
  Column column;
  for (std::size_t i = 0; i < p.size(); ++i) {
    if (p.kind[i] != sph::Kind::fluid) continue;
    n += 1;
    sy += p.y[i];
    sp += p.p[i];
    syy += p.y[i] * p.y[i];
    syp += p.y[i] * p.p[i];
    srho += p.rho[i];
    column.largest_speed =
        std::max(column.largest_speed, std::hypot(p.vx[i], p.vy[i]) / std::sqrt(gravity * column_height));
  }
  column.slope = (n * syp - sy * sp) / (n * syy - sy * sy);
  column.mean_density = srho / n;
  const double intercept = (sp - column.slope * sy) / n;
  for (std::size_t i = 0; i < p.size(); ++i)
    if (p.kind[i] == sph::Kind::fluid)
      column.profile_error = std::max(column.profile_error, std::abs(p.p[i] - (intercept + column.slope * p.y[i])) /
                                                                (rest_density * gravity * column_height));
  return column;
}

// The lattice constant of the kernel's gradient: kappa = M_yy = -sum_j dx^2 y_j^2 W'(r_j) / r_j over
// the square lattice around a particle (1 for the continuous kernel). The symmetric pressure force
// sum_j m (p_i / rho_i^2 + p_j / rho_j^2) grad W of a linear pressure on the lattice is kappa
// (rho0 / rho^2) dp/dy, so the column balances gravity at dp/dy = -rho^2 g / (rho0 kappa).
double wendland_gradient_lattice_constant() { return sph_test::lattice_sums<sph::WendlandC2>(1.3, 0.0, 0.0).moment_yy; }

// Measured: the pressure within 2.9e-3 rho0 g H of a straight line at every fluid particle, its
// slope within 0.2% of the balance above (kappa = 0.974), the fluid at rest to 6.3e-8 sqrt(g H).
// Without the wall's body-force term the rows next to the walls zigzag by 3.0e-2 rho0 g H: the
// bound, 6e-3, is twice the measured error and a fifth of that.
TEST(WallModels, AdamiWallsHoldTheHydrostaticColumnThroughTheirBodyForceTerm) {
  const Column c = hydrostatic_column(sph::WallModel::adami);
  EXPECT_LT(c.profile_error, 6e-3);
  const double kappa = wendland_gradient_lattice_constant();
  EXPECT_NEAR(kappa, 0.974, 1e-3);
  const double balance = -c.mean_density * c.mean_density * gravity / (rest_density * kappa);
  EXPECT_NEAR(c.slope / balance, 1.0, 5e-3) << "dp/dy = " << c.slope << ", the balance " << balance;
  // Against the continuous hydrostatic gradient -rho g, the lattice constant and the 1% compression
  // make the slope 4.6% steeper; a sign or factor error in the pressure force or the body force moves
  // it by far more.
  EXPECT_NEAR(c.slope / (-c.mean_density * gravity), 1.0, 0.06);
  EXPECT_LT(c.largest_speed, 1.3e-7);
}

// Morris's and the dummy walls take their pressure from their own summed density, not from the
// fluid's: they hold the column (their rows as deep as the support), but the pressure next to them
// departs from the line by 5.6e-2 rho0 g H (measured, both; 19 times Adami's) and the slope from
// the balance by 1.2%. The bounds, twice those: a sign or factor error in the walls' part of the
// pressure force moves them by more.
TEST(WallModels, MorrisAndDummyWallsHoldTheColumnLessEvenly) {
  const double kappa = wendland_gradient_lattice_constant();
  for (sph::WallModel wall : {sph::WallModel::morris, sph::WallModel::dummy}) {
    const Column c = hydrostatic_column(wall);
    EXPECT_LT(c.profile_error, 0.11) << sph::to_string(wall);
    const double balance = -c.mean_density * c.mean_density * gravity / (rest_density * kappa);
    EXPECT_NEAR(c.slope / balance, 1.0, 2.4e-2) << sph::to_string(wall);
    EXPECT_LT(c.largest_speed, 1.3e-6) << sph::to_string(wall);
  }
}

}  // namespace
