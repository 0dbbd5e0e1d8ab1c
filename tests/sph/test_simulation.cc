// The step loop: total momentum of a periodic box with no walls and no body force is conserved
// to round-off over 1000 steps, for every viscosity and density form; the Morris wall model
// extrapolates a linear shear exactly through the wall; a forced time step above the bound and
// inconsistent physics are refused; the number density's continuity follows the summed number
// density across phases.
#include <gtest/gtest.h>

#include <omp.h>

#include <cmath>
#include <random>

#include "periodic_box.h"
#include "sph/channel_fill.h"
#include "sph/simulation.h"

namespace {

using sph_test::Box;
using sph_test::Momentum;
using sph_test::total_momentum;

// A doubly periodic box of 24 x 24 particles, lattice positions jittered by 3% of the spacing,
// random velocities of Mach number about 0.05.
Box periodic_box(sph::ViscosityForm viscosity, sph::DensityForm density) {
  const double dx = 1e-5;
  Box b = sph_test::jittered_periodic_box(24, dx, 0.03, 5e-4, 11);
  b.physics.kernel = sph::KernelType::cubic_spline;
  b.physics.smoothing_length = 1.2 * dx;
  b.physics.viscosity = viscosity;
  b.physics.density = density;
  b.physics.sound_speed = 1e-2;
  return b;
}

class MomentumConservation
    : public ::testing::TestWithParam<std::tuple<sph::ViscosityForm, sph::DensityForm>> {};

TEST_P(MomentumConservation, PeriodicBoxConservesMomentumToRoundOffOver1000Steps) {
  Box b = periodic_box(std::get<0>(GetParam()), std::get<1>(GetParam()));
  const Momentum before = total_momentum(b.particles);
  sph::Simulation simulation(std::move(b.particles), b.physics, b.domain);
  const double dt = simulation.next_time_step();
  simulation.advance_to(1000 * dt * (1.0 - 1e-9));
  EXPECT_GE(simulation.steps(), 999u);
  const Momentum after = total_momentum(simulation.particles());
  // The velocities did change (the flow is not trivial) ...
  double change = 0.0;
  for (std::size_t i = 0; i < simulation.particles().size(); ++i) change += std::abs(simulation.particles().ax[i]);
  EXPECT_GT(change, 0.0);
  // ... but the total momentum only by round-off.
  EXPECT_NEAR(after.x, before.x, 1e-12 * before.scale);
  EXPECT_NEAR(after.y, before.y, 1e-12 * before.scale);
}

INSTANTIATE_TEST_SUITE_P(
    EveryForm, MomentumConservation,
    ::testing::Combine(::testing::Values(sph::ViscosityForm::morris, sph::ViscosityForm::strain_rate),
                       ::testing::Values(sph::DensityForm::summation, sph::DensityForm::number_density,
                                         sph::DensityForm::continuity,
                                         sph::DensityForm::number_density_continuity)));

// The number density's continuity integrates m_i sum_j v_ij . grad_i W_ij, the rate of Hu & Adams'
// number density m_i sum_j W_ij: in a box of two phases (every other column at half the rest
// density and half the mass, so that phase interfaces are everywhere) it stays with the number
// density summed at the particles' positions over 100 steps in which they move 1.5 spacings, up to
// the time integration's error; the mass continuity sum_j m_j v_ij . grad_i W_ij, which sees the
// density jump as a rate, drifts away from it.
double largest_departure_from_the_number_density(sph::DensityForm form) {
  Box b = periodic_box(sph::ViscosityForm::morris, sph::DensityForm::number_density);
  for (std::size_t i = 0; i < b.particles.size(); ++i)
    if (i % 2 == 0) {
      b.particles.rho0[i] *= 0.5;
      b.particles.m[i] *= 0.5;
      b.particles.rho[i] *= 0.5;
    }
  // Start both from the number density at the initial positions.
  const sph::Simulation summed(b.particles, b.physics, b.domain);
  sph::Physics physics = b.physics;
  physics.density = form;
  sph::Simulation simulation(summed.particles(), physics, b.domain);
  simulation.advance_to(100 * simulation.next_time_step() * (1.0 + 1e-9));
  EXPECT_GE(simulation.steps(), 100u);
  const sph::Particles& p = simulation.particles();
  const sph::Simulation reference(p, b.physics, b.domain);  // the number density at the end positions
  const sph::Particles& q = reference.particles();
  std::vector<double> rho_at_end(p.size());
  for (std::size_t k = 0; k < q.size(); ++k) rho_at_end[static_cast<std::size_t>(q.id[k])] = q.rho[k];
  double largest = 0.0, largest_change = 0.0;
  for (std::size_t k = 0; k < p.size(); ++k) {
    const double expected = rho_at_end[static_cast<std::size_t>(p.id[k])];
    largest = std::max(largest, std::abs(p.rho[k] - expected) / p.rho0[k]);
    largest_change = std::max(largest_change, std::abs(expected / p.rho0[k] - 1.0));
  }
  EXPECT_GT(largest_change, 1e-2);  // the densities did change
  return largest;
}

TEST(DensityForms, NumberDensityContinuityFollowsTheSummedNumberDensityAcrossPhases) {
  const double number_density_rate = largest_departure_from_the_number_density(
      sph::DensityForm::number_density_continuity);
  const double mass_rate = largest_departure_from_the_number_density(sph::DensityForm::continuity);
  // Measured: 7.3e-7 of the rest density against 2.6e-3.
  EXPECT_LT(number_density_rate, 1e-5) << number_density_rate;
  EXPECT_GT(mass_rate, 100.0 * number_density_rate) << mass_rate;
}

TEST(MorrisWalls, LinearShearHasNoViscousAccelerationAtTheWalls) {
  // Couette's steady state u = v0 y / l: with the Morris extrapolation (beta up to the deepest
  // wall row) the SPH Laplacian of the linear profile nearly vanishes next to the walls as in the
  // bulk; what is left comes from the deepest wall row's lower summation density (its support is
  // cut off), measured at 2.7e-5 of nu v0 / dx^2.
  const double l = 1e-3, v0 = 2.5e-5;
  const int across = 20;
  sph::StraightChannel channel{0.6e-3, 0.0, l, 0.0, v0};
  sph::Physics physics;
  physics.kernel = sph::KernelType::quintic_spline;
  physics.smoothing_length = l / across;
  physics.sound_speed = 2.5e-4;
  physics.reference_density = 1e3;
  physics.wall_model = sph::WallModel::morris;
  physics.equation_of_state = sph::EquationOfState::relative;
  auto fill = sph::fill_straight_channel(channel, across, 3, {1e3, 1e-3});
  for (std::size_t i = 0; i < fill.particles.size(); ++i)
    if (fill.particles.kind[i] == sph::Kind::fluid) fill.particles.vx[i] = v0 * fill.particles.y[i] / l;
  const sph::Simulation simulation(std::move(fill.particles), physics, fill.domain);
  const double scale = 1e-3 / 1e3 * v0 / (l / across * l / across);  // nu v0 / dx^2
  double largest = 0.0;
  for (std::size_t i = 0; i < simulation.particles().size(); ++i)
    if (simulation.particles().kind[i] == sph::Kind::fluid)
      largest = std::max(largest, std::abs(simulation.particles().ax[i]));
  EXPECT_LT(largest, 5e-5 * scale);

  // With Morris 1997's bound beta <= 1.5 the extrapolation falls short and the wall drags.
  physics.morris_beta_max = 1.5;
  auto capped = sph::fill_straight_channel(channel, across, 3, {1e3, 1e-3});
  for (std::size_t i = 0; i < capped.particles.size(); ++i)
    if (capped.particles.kind[i] == sph::Kind::fluid) capped.particles.vx[i] = v0 * capped.particles.y[i] / l;
  const sph::Simulation capped_simulation(std::move(capped.particles), physics, capped.domain);
  double capped_largest = 0.0;
  for (std::size_t i = 0; i < capped_simulation.particles().size(); ++i)
    if (capped_simulation.particles().kind[i] == sph::Kind::fluid)
      capped_largest = std::max(capped_largest, std::abs(capped_simulation.particles().ax[i]));
  EXPECT_GT(capped_largest, 100.0 * largest) << capped_largest / scale;
}

TEST(Simulation, RefusesAForcedTimeStepAboveTheBound) {
  Box b = periodic_box(sph::ViscosityForm::morris, sph::DensityForm::summation);
  sph::Simulation probe(b.particles, b.physics, b.domain);
  b.physics.forced_time_step = 1.5 * probe.next_time_step();
  EXPECT_THROW(sph::Simulation(b.particles, b.physics, b.domain), std::invalid_argument);
  b.physics.forced_time_step = 0.5 * probe.next_time_step();
  EXPECT_NO_THROW(sph::Simulation(b.particles, b.physics, b.domain));
}

TEST(Simulation, RefusesNonPositiveSoundSpeedAndSmoothingLength) {
  Box b = periodic_box(sph::ViscosityForm::morris, sph::DensityForm::summation);
  b.physics.sound_speed = 0.0;
  EXPECT_THROW(sph::Simulation(b.particles, b.physics, b.domain), std::invalid_argument);
  b.physics.sound_speed = 1e-2;
  b.physics.smoothing_length = -1.0;
  EXPECT_THROW(sph::Simulation(b.particles, b.physics, b.domain), std::invalid_argument);
}

TEST(Simulation, StopsWithAnInstabilityErrorWhenTheTimeStepIsFarTooLarge) {
  // Ten times the viscous bound: explicit viscosity blows up, and a check must say so.
  Box b = periodic_box(sph::ViscosityForm::morris, sph::DensityForm::summation);
  b.physics.time_step_factor = 10.0;
  b.physics.sound_speed = 1e-3;
  sph::Simulation simulation(std::move(b.particles), b.physics, b.domain);
  EXPECT_THROW(simulation.advance_to(1e6 * simulation.next_time_step()), sph::InstabilityError);
}

// Which thread computes a particle does not change what is computed: 300 steps on two threads
// split by their measured speeds (work_partition.h), on two split equally and on one give the
// same bits, with explicit viscosity (strain-rate form, continuity density) and with Crank-
// Nicolson viscosity (whose conjugate gradients sum their dot products block by block, in order).
TEST(Simulation, GivesTheSameBitsWhateverTheThreadSplit) {
  for (const bool implicit : {false, true}) {
    Box b = implicit ? periodic_box(sph::ViscosityForm::morris, sph::DensityForm::summation)
                     : periodic_box(sph::ViscosityForm::strain_rate, sph::DensityForm::continuity);
    if (implicit) b.physics.viscous_integration = sph::ViscousIntegration::crank_nicolson;
    auto run = [&](bool measured, int threads) {
      const int before = omp_get_max_threads();
      omp_set_num_threads(threads);
      sph::Physics physics = b.physics;
      physics.measured_thread_split = measured;
      sph::Simulation simulation(b.particles, physics, b.domain);
      const double dt = simulation.next_time_step();
      simulation.advance_to(300 * dt * (1.0 - 1e-9));
      omp_set_num_threads(before);
      EXPECT_EQ(simulation.viscous_solves() > 0, implicit);
      return simulation.particles();
    };
    const sph::Particles measured = run(true, 2), equal = run(false, 2), one = run(true, 1);
    for (const sph::Particles* other : {&equal, &one}) {
      EXPECT_EQ(measured.x, other->x) << implicit;
      EXPECT_EQ(measured.y, other->y) << implicit;
      EXPECT_EQ(measured.vx, other->vx) << implicit;
      EXPECT_EQ(measured.vy, other->vy) << implicit;
      EXPECT_EQ(measured.rho, other->rho) << implicit;
    }
    EXPECT_NE(measured.x, b.particles.x);  // the particles did move
  }
}

TEST(TimeStepBounds, AreMorrisBounds) {
  const auto b = sph::time_step_bounds(2.0, 4.0, 0.5, 8.0);
  EXPECT_DOUBLE_EQ(b.acoustic, 0.25 * 2.0 / 4.0);
  EXPECT_DOUBLE_EQ(b.viscous, 0.125 * 4.0 / 0.5);
  EXPECT_DOUBLE_EQ(b.acceleration, 0.25 * std::sqrt(2.0 / 8.0));
  EXPECT_DOUBLE_EQ(b.smallest(), 0.125);
}

}  // namespace

namespace {

// A phase lighter than the reference density has a faster sound speed, c_i^2 = c^2 rho0 / rho0_i,
// and the acoustic bound follows it; a single phase keeps 0.25 h / c exactly.
TEST(TimeStepBounds, AcousticBoundFollowsTheLightestPhase) {
  Box b = periodic_box(sph::ViscosityForm::morris, sph::DensityForm::number_density);
  const double h = b.physics.smoothing_length, c = b.physics.sound_speed;
  EXPECT_DOUBLE_EQ(sph::Simulation(b.particles, b.physics, b.domain).time_step_bounds_now().acoustic, 0.25 * h / c);
  for (std::size_t i = 0; i < b.particles.size(); i += 2) {
    b.particles.rho0[i] = 0.5 * b.physics.reference_density;
    b.particles.m[i] *= 0.5;
    b.particles.rho[i] *= 0.5;
  }
  EXPECT_DOUBLE_EQ(sph::Simulation(b.particles, b.physics, b.domain).time_step_bounds_now().acoustic,
                   0.25 * h / (c * std::sqrt(2.0)));
}

}  // namespace
