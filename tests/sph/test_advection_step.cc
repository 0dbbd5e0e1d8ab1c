// What the core evaluates once per advection step (sph/simulation.h, Physics::time_stepping,
// kernel_correction, shifting_coefficient): the kernel-gradient correction makes the Morris
// Laplacian of a shear wave exact on a lattice where the plain sum misses by the lattice constant;
// shifting leaves a lattice alone, evens out a jittered one and moves each particle with the
// velocity of where it lands; dual time stepping conserves
// momentum, gives the single-step Poiseuille start-up, and is refused where it does not apply; the
// Riemann solver's dissipation keeps it stable where its sub-steps would pump sound waves; XSPH
// moves a shear wave with the kernel's smoothed velocity.
#include <gtest/gtest.h>

#include <cmath>

#include "periodic_box.h"
#include "sph/channel_fill.h"
#include "sph/simulation.h"

namespace {

using sph_test::Box;

// The Laplacian's projection on a shear wave u = U sin(k y) in a doubly periodic lattice of 48 x 48
// (Wendland C2, h = 1.3 dx, masses m = rho0 / sum_j W_ij so that the lattice is at rest density),
// over the exact -k^2 nu U: 1 for an exact operator.
double laplacian_of_shear_wave(bool kernel_correction) {
  const int n = 48;
  const double dx = 1e-5, speed = 1e-3, nu = 1e-6;
  Box b = sph_test::jittered_periodic_box(n, dx, 0.0, 0.0, 1);
  b.physics.kernel = sph::KernelType::wendland_c2;
  b.physics.smoothing_length = 1.3 * dx;
  b.physics.sound_speed = 1e-1;
  b.physics.equation_of_state = sph::EquationOfState::relative;
  b.physics.kernel_correction = kernel_correction;
  sph::set_masses_from_number_density(b.particles, b.domain, b.physics.kernel, b.physics.smoothing_length);
  const double k = 2.0 * M_PI / (n * dx);
  for (std::size_t i = 0; i < b.particles.size(); ++i) b.particles.vx[i] = speed * std::sin(k * b.particles.y[i]);
  const sph::Simulation simulation(std::move(b.particles), b.physics, b.domain);
  const sph::Particles& p = simulation.particles();
  double projection = 0.0, norm = 0.0;
  for (std::size_t i = 0; i < p.size(); ++i) {
    const double exact = -k * k * nu * speed * std::sin(k * p.y[i]);
    projection += p.ax[i] * exact;
    norm += exact * exact;
  }
  return projection / norm;
}

TEST(KernelCorrection, MakesTheMorrisLaplacianExactOnALattice) {
  // The plain Morris sum on this lattice is 3.6% short: its second moment sum_j y_j^2 W'(r_j) / r_j
  // is 0.974 of the integral's and the volumes V_j = 1 / sum_k W_jk are dx^2 / 1.0105. Corrected,
  // what is left is the wave's own O((k h)^2) = 2.9%-times-a-small-constant, 0.22% measured.
  const double plain = laplacian_of_shear_wave(false), corrected = laplacian_of_shear_wave(true);
  EXPECT_NEAR(plain, 0.964 * 0.9978, 1e-3) << plain;
  EXPECT_NEAR(corrected, 1.0, 3e-3) << corrected;
  EXPECT_LT(std::abs(corrected - 1.0), 0.1 * std::abs(plain - 1.0));
}

TEST(KernelCorrection, NeedsTheMorrisViscousTerm) {
  Box b = sph_test::jittered_periodic_box(16, 1e-5, 0.0, 0.0, 1);
  b.physics.kernel = sph::KernelType::quintic_spline;
  b.physics.smoothing_length = 1e-5;
  b.physics.sound_speed = 1e-2;
  b.physics.viscosity = sph::ViscosityForm::strain_rate;
  b.physics.kernel_correction = true;
  EXPECT_THROW(sph::Simulation(b.particles, b.physics, b.domain), std::invalid_argument);
}

// The rms of h sum_j V_j grad_i W_ij over the particles: zero on a lattice, what shifting drives
// down where the particles are uneven.
double unevenness(const sph::Particles& p, const sph::Domain& domain, double h) {
  const sph::QuinticSpline kernel(h);
  double sum = 0.0;
  for (std::size_t i = 0; i < p.size(); ++i) {
    double gx = 0.0, gy = 0.0;
    for (std::size_t j = 0; j < p.size(); ++j) {
      const double dx = domain.minimum_image_dx(p.x[i] - p.x[j]), dy = domain.minimum_image_dy(p.y[i] - p.y[j]);
      const double r = std::hypot(dx, dy);
      if (j == i || r >= kernel.radius()) continue;
      const double f = p.m[j] / p.rho[j] * kernel.derivative(r) / r;
      gx += f * dx;
      gy += f * dy;
    }
    sum += h * h * (gx * gx + gy * gy);
  }
  return std::sqrt(sum / double(p.size()));
}

// values[i] of particle i, indexed by its id (the particles may be reordered in a run).
std::vector<double> by_id(const sph::Particles& p, const std::vector<double>& values) {
  std::vector<double> out(p.size());
  for (std::size_t i = 0; i < p.size(); ++i) out[std::size_t(p.id[i])] = values[i];
  return out;
}

// The box after one step of a millionth of its stability bound: what the step's own moves do
// (a shift, XSPH), with the forces' change of the velocities negligible beside it.
sph::Simulation after_one_negligible_step(Box b) {
  b.physics.forced_time_step = 1e-6 * sph::Simulation(b.particles, b.physics, b.domain).next_time_step();
  sph::Simulation simulation(b.particles, b.physics, b.domain);
  simulation.advance_to(b.physics.forced_time_step);
  return simulation;
}

Box box_at_rest(double jitter, int n = 20) {
  Box b = sph_test::jittered_periodic_box(n, 1e-5, jitter, 0.0, 5);
  b.physics.kernel = sph::KernelType::quintic_spline;
  b.physics.smoothing_length = 1e-5;
  b.physics.sound_speed = 1e-2;
  b.physics.equation_of_state = sph::EquationOfState::relative;
  return b;
}

TEST(Shifting, LeavesALatticeAtRestAlone) {
  Box b = box_at_rest(0.0);
  b.physics.shifting_coefficient = 0.2;
  sph::Simulation simulation(b.particles, b.physics, b.domain);
  simulation.advance_to(200 * simulation.next_time_step());
  ASSERT_GT(simulation.advection_steps(), 10u);
  double moved = 0.0;
  const std::vector<double> x0 = by_id(b.particles, b.particles.x), y0 = by_id(b.particles, b.particles.y);
  const sph::Particles& p = simulation.particles();
  for (std::size_t i = 0; i < p.size(); ++i) {
    const std::size_t id = std::size_t(p.id[i]);
    moved = std::max(moved, std::hypot(b.domain.minimum_image_dx(p.x[i] - x0[id]), p.y[i] - y0[id]));
  }
  EXPECT_LT(moved, 1e-9 * 1e-5);
}

TEST(Shifting, EvensOutAJitteredBox) {
  // 8% jitter, fluid at rest: the pressure alone evens the particles out slowly; with shifting
  // over the same time they end up more even.
  Box plain = box_at_rest(0.08), shifted = box_at_rest(0.08);
  shifted.physics.shifting_coefficient = 0.2;
  const double h = plain.physics.smoothing_length;
  const double before = unevenness(plain.particles, plain.domain, h);
  sph::Simulation a(plain.particles, plain.physics, plain.domain), b(shifted.particles, shifted.physics, shifted.domain);
  const double t = 100 * a.next_time_step();
  try {
    a.advance_to(t);
    b.advance_to(t);
  } catch (const std::exception& e) {
    FAIL() << e.what();
  }
  const double without = unevenness(a.particles(), a.domain(), h), with = unevenness(b.particles(), b.domain(), h);
  EXPECT_LT(with, 0.5 * without) << "before " << before << ", without shifting " << without << ", with " << with;
  EXPECT_LT(with, 0.5 * before);
}

// A shear wave u = U sin(k y) over a jittered box (8%, 20 x 20, one wave over the box), one step of
// a millionth of the stability bound, so that the forces change the velocities by a negligible
// 1e-5 of what the shift does: each shifted particle must carry the wave's velocity at the place it
// lands. Left uncorrected, the mismatch would be U k dy, all of it; with the Taylor correction what
// is left is the corrected gradient's error on this wave over the quintic's support of 3 dx,
// O((3 k h)^2) = 0.9 times a small constant: measured 2.5% of the uncorrected mismatch. The bound is
// twice that; a gradient of the wrong sign or scale leaves 100% or more.
TEST(Shifting, CarriesTheVelocityOfWhereTheParticleLands) {
  Box b = box_at_rest(0.08);
  b.physics.shifting_coefficient = 0.2;
  const double speed = 1e-3, k = 2.0 * M_PI / (b.domain.y_max - b.domain.y_min);
  for (std::size_t i = 0; i < b.particles.size(); ++i) b.particles.vx[i] = speed * std::sin(k * b.particles.y[i]);
  const sph::Simulation simulation = after_one_negligible_step(b);
  const std::vector<double> y0 = by_id(b.particles, b.particles.y);
  const sph::Particles& p = simulation.particles();
  double uncorrected = 0.0, left = 0.0;
  for (std::size_t i = 0; i < p.size(); ++i) {
    const double there = speed * std::sin(k * p.y[i]);
    uncorrected += std::abs(there - speed * std::sin(k * y0[std::size_t(p.id[i])]));
    left += std::abs(p.vx[i] - there);
  }
  ASSERT_GT(uncorrected, 1e-4 * speed * double(p.size())) << "the shift moved the particles across the wave";
  EXPECT_LT(left, 0.05 * uncorrected) << "left " << left << " of " << uncorrected;
}

// XSPH (thesis eq. 3.52) moves a particle with v_i + eps sum_j V_j (v_j - v_i) W_ij. On a shear wave
// u = U sin(k y), an eigenfunction of the kernel's convolution, that is u (1 + eps (W^(k) - 1)) with
// W^(k) = 2 pi int_0^R W(r) J0(k r) r dr the kernel's Fourier transform, a quadrature here that
// the SPH sums do not enter. The wave has 4 periods over a lattice of 40 x 40 (k h = 0.63, W^(k) =
// 0.909), the step a millionth of the stability bound (the forces change nothing measurable). What
// the lattice sum leaves against the integral for the quintic at h = dx is 1.8e-4 of the
// correction, measured; the bound is 5e-4, and an error of eps or of the sign shows in full.
double kernel_fourier_transform(const sph::QuinticSpline& kernel, double k) {
  const int n = 4000;  // Simpson's rule on [0, R]: the kernel's pieces are smooth to their knots' 4th derivative
  const double radius = kernel.radius(), dr = radius / n;
  double sum = 0.0;
  for (int i = 0; i <= n; ++i) {
    const double r = i * dr, weight = (i == 0 || i == n) ? 1.0 : (i % 2 ? 4.0 : 2.0);
    sum += weight * kernel.value(r) * std::cyl_bessel_j(0.0, k * r) * r;
  }
  return 2.0 * M_PI * sum * dr / 3.0;
}

TEST(Xsph, MovesAShearWaveWithTheKernelsSmoothedVelocity) {
  Box b = box_at_rest(0.0, 40);
  b.physics.xsph_epsilon = 0.5;
  const double speed = 1e-3, k = 4 * 2.0 * M_PI / (b.domain.y_max - b.domain.y_min);
  for (std::size_t i = 0; i < b.particles.size(); ++i) b.particles.vx[i] = speed * std::sin(k * b.particles.y[i]);
  const sph::Simulation simulation = after_one_negligible_step(b);
  const double dt = simulation.time();
  const std::vector<double> x0 = by_id(b.particles, b.particles.x), u0 = by_id(b.particles, b.particles.vx);
  const double transform = kernel_fourier_transform(sph::QuinticSpline(b.physics.smoothing_length), k);
  ASSERT_LT(transform, 0.95) << "the wave must be short enough for the smoothing to show";
  const sph::Particles& p = simulation.particles();
  double measured = 0.0, expected = 0.0;  // projections of the XSPH drift on the wave
  for (std::size_t i = 0; i < p.size(); ++i) {
    const std::size_t id = std::size_t(p.id[i]);
    const double drift = b.domain.minimum_image_dx(p.x[i] - x0[id]) / dt - u0[id];
    measured += drift * u0[id];
    expected += b.physics.xsph_epsilon * (transform - 1.0) * u0[id] * u0[id];
  }
  EXPECT_NEAR(measured / expected, 1.0, 5e-4) << "W^(k) = " << transform;
}

// Shifting by speed: each shift is the uniform one times s = 4 |v| tau / h. A jittered box moving
// as a whole at V along x, C small enough that no shift reaches the 0.1 h cap: at V = 1 m/s the
// advection bound sets tau = h / (4 V) and s = 1; at V = 1 cm/s the viscous bound sets tau =
// h^2 / (4 nu) and s = V h / nu = 0.1. Compared in the first step's y displacements, which only
// the shift makes.
TEST(Shifting, BySpeedScalesEachShiftByTheDistanceItsParticleTravels) {
  for (const double speed : {1.0, 1e-2}) {
    const double s = std::min(1.0, speed * 1e-5 / 1e-6);  // V h / nu, at most 1
    std::vector<double> moved[2];
    for (const sph::ShiftingScale scale : {sph::ShiftingScale::uniform, sph::ShiftingScale::speed}) {
      Box b = box_at_rest(0.08);
      b.physics.sound_speed = 10.0;
      b.physics.shifting_coefficient = 0.05;
      b.physics.shifting_scale = scale;
      for (double& v : b.particles.vx) v = speed;
      const std::vector<double> y0 = by_id(b.particles, b.particles.y);
      const sph::Simulation simulation = after_one_negligible_step(b);
      const sph::Particles& p = simulation.particles();
      std::vector<double>& dy = moved[scale == sph::ShiftingScale::speed];
      dy.resize(p.size());
      for (std::size_t i = 0; i < p.size(); ++i) dy[std::size_t(p.id[i])] = p.y[i] - y0[std::size_t(p.id[i])];
    }
    double largest = 0.0, mismatch = 0.0;
    for (std::size_t i = 0; i < moved[0].size(); ++i) {
      largest = std::max(largest, std::abs(moved[0][i]));
      mismatch = std::max(mismatch, std::abs(moved[1][i] - s * moved[0][i]));
    }
    ASSERT_GT(largest, 1e-4 * 1e-5) << "the uniform shift moved the particles";
    EXPECT_LT(largest, 0.1 * 1e-5) << "below the cap";
    EXPECT_LT(mismatch, 1e-6 * largest) << "V = " << speed;
  }
}

TEST(Shifting, IsRefusedOutOfRange) {
  Box b = box_at_rest(0.0);
  b.physics.shifting_coefficient = -0.1;
  EXPECT_THROW(sph::Simulation(b.particles, b.physics, b.domain), std::invalid_argument);
  b.physics.shifting_coefficient = 2.5;
  EXPECT_THROW(sph::Simulation(b.particles, b.physics, b.domain), std::invalid_argument);
}

// Random velocities (Mach 5e-3) in a jittered periodic box, dual time stepping with the kernel
// correction, dynamic viscosity mu: an advection step (0.25 h^2 / nu) of c h rho0 / mu
// acoustic sub-steps, four at mu = 3e-4 Pa s, twelve at 1e-4 (cell Reynolds number c h / nu = 12).
sph_test::Box dual_box(double mu, sph::RiemannDissipation riemann_dissipation = sph::RiemannDissipation::none) {
  Box b = sph_test::jittered_periodic_box(24, 1e-5, 0.03, 5e-4, 11, 1e3, mu);
  b.physics.kernel = sph::KernelType::cubic_spline;
  b.physics.smoothing_length = 1.2e-5;
  b.physics.sound_speed = 1e-1;
  b.physics.equation_of_state = sph::EquationOfState::relative;
  b.physics.time_stepping = sph::TimeStepping::dual;
  b.physics.kernel_correction = true;
  b.physics.riemann_dissipation = riemann_dissipation;
  return b;
}

TEST(DualTimeStepping, ConservesMomentumToRoundOff) {
  // Four sub-steps per advection step. (At twelve the plain sub-steps let the held viscous force
  // pump the box's acoustic modes: RiemannDissipation below.)
  Box b = dual_box(3e-4);
  const sph_test::Momentum before = sph_test::total_momentum(b.particles);
  sph::Simulation simulation(std::move(b.particles), b.physics, b.domain);
  simulation.advance_to(1000 * simulation.next_time_step());
  EXPECT_GT(simulation.advection_steps(), 50u);
  EXPECT_GT(simulation.steps(), 3 * simulation.advection_steps()) << "several sub-steps per advection step";
  const sph_test::Momentum after = sph_test::total_momentum(simulation.particles());
  EXPECT_NEAR(after.x, before.x, 1e-12 * before.scale);
  EXPECT_NEAR(after.y, before.y, 1e-12 * before.scale);
  EXPECT_LT(after.kinetic_energy, before.kinetic_energy);  // the viscosity did act
}

TEST(RiemannDissipation, DampsTheSoundThatHeldViscosityPumps) {
  // Without it the box breaks (by its density) at sub-step 99; with the Riemann solver's acoustic
  // diffusion in the continuity density it runs 2000 (and 20 000), conserves momentum to round-off
  // and loses kinetic energy. (The solver's dissipative pressure alone only delays the break, to
  // sub-step 747.)
  {
    Box b = dual_box(1e-4);
    sph::Simulation simulation(std::move(b.particles), b.physics, b.domain);
    EXPECT_THROW(simulation.advance_to(2000 * simulation.next_time_step()), sph::InstabilityError);
  }
  Box b = dual_box(1e-4, sph::RiemannDissipation::density);
  const sph_test::Momentum before = sph_test::total_momentum(b.particles);
  sph::Simulation simulation(std::move(b.particles), b.physics, b.domain);
  const double end = 2000 * simulation.next_time_step();
  ASSERT_NO_THROW(simulation.advance_to(end));
  EXPECT_GT(simulation.steps(), 10 * simulation.advection_steps()) << "many sub-steps per advection step";
  const sph_test::Momentum after = sph_test::total_momentum(simulation.particles());
  EXPECT_NEAR(after.x, before.x, 1e-12 * before.scale);
  EXPECT_NEAR(after.y, before.y, 1e-12 * before.scale);
  EXPECT_LT(after.kinetic_energy, 0.5 * before.kinetic_energy);
}

// A Poiseuille start-up between plates 16 dx apart (Adami walls, U about 1e-2 m/s) to a tenth of
// the viscous time, at a sound speed that gives about eight sub-steps per advection step.
sph::Simulation poiseuille(sph::TimeStepping stepping,
                           sph::RiemannDissipation riemann_dissipation = sph::RiemannDissipation::none) {
  const double dx = 1e-5, l = 16 * dx;
  auto fill = sph::fill_straight_channel({24 * dx, 0.0, l, 0.0, 0.0}, 16, 4, {1e3, 1e-3});
  sph::Physics physics;
  physics.kernel = sph::KernelType::quintic_spline;
  physics.smoothing_length = dx;
  physics.sound_speed = 0.5;
  physics.reference_density = 1e3;
  physics.wall_model = sph::WallModel::adami;
  physics.equation_of_state = sph::EquationOfState::relative;
  physics.body_force.x = 8.0 * 1e-2 * 1e-6 / (l * l);
  physics.time_stepping = stepping;
  physics.riemann_dissipation = riemann_dissipation;
  sph::Simulation simulation(std::move(fill.particles), physics, fill.domain);
  simulation.advance_to(0.1 * l * l / 1e-6);
  return simulation;
}

// The start-up's L2 error over U_max against the series u = F/(2 nu) y (l - y) - sum_n odd
// 4 F l^2 / (nu pi^3 n^3) sin(n pi y / l) exp(-n^2 pi^2 nu t / l^2).
double startup_error(const sph::Simulation& s) {
  const double dx = 1e-5, l = 16 * dx, nu = 1e-6, f = s.physics().body_force.x, t = s.time();
  double sum = 0.0, count = 0.0;
  const sph::Particles& p = s.particles();
  for (std::size_t i = 0; i < p.size(); ++i) {
    if (p.kind[i] != sph::Kind::fluid) continue;
    const double y = p.y[i];
    double u = f / (2.0 * nu) * y * (l - y);
    for (int n = 1; n < 200; n += 2)
      u -= 4.0 * f * l * l / (nu * std::pow(M_PI * n, 3)) * std::sin(n * M_PI * y / l) *
           std::exp(-n * n * M_PI * M_PI * nu * t / (l * l));
    sum += (p.vx[i] - u) * (p.vx[i] - u);
    count += 1.0;
  }
  return std::sqrt(sum / count) / (f * l * l / (8.0 * nu));
}

TEST(DualTimeStepping, GivesTheSingleStepPoiseuilleStartUp) {
  const sph::Simulation single = poiseuille(sph::TimeStepping::single), dual = poiseuille(sph::TimeStepping::dual);
  EXPECT_GT(dual.steps(), 4 * dual.advection_steps());
  // Same particles by id; the largest difference of u against the largest u.
  std::vector<double> u(single.particles().size());
  double largest = 0.0, difference = 0.0;
  for (std::size_t i = 0; i < single.particles().size(); ++i) {
    u[std::size_t(single.particles().id[i])] = single.particles().vx[i];
    largest = std::max(largest, std::abs(single.particles().vx[i]));
  }
  for (std::size_t i = 0; i < dual.particles().size(); ++i)
    difference = std::max(difference, std::abs(dual.particles().vx[i] - u[std::size_t(dual.particles().id[i])]));
  EXPECT_GT(largest, 1e-3);
  // The viscous force held over an advection step is first order in it: the dual run's error
  // against the series is 0.39% of U_max, the single step's 0.32%; they differ by 0.24% of U_max.
  const double e_single = startup_error(single), e_dual = startup_error(dual);
  EXPECT_LT(e_single, 4e-3);
  EXPECT_LT(e_dual, 1.3 * e_single) << e_dual << " against " << e_single;
  EXPECT_LT(difference, 3e-3 * largest) << difference / largest;
}

TEST(RiemannDissipation, LeavesASmoothStartUpAlone) {
  // The acoustic diffusion acts on pressure differences, which a shear flow started smoothly
  // hardly has.
  const sph::Simulation plain = poiseuille(sph::TimeStepping::dual),
                        riemann = poiseuille(sph::TimeStepping::dual, sph::RiemannDissipation::density);
  const double e_plain = startup_error(plain), e_riemann = startup_error(riemann);
  EXPECT_LT(e_riemann, 1.05 * e_plain) << e_riemann << " against " << e_plain;
}

TEST(DualTimeStepping, NeedsExplicitViscosity) {
  Box b = box_at_rest(0.0);
  b.physics.time_stepping = sph::TimeStepping::dual;
  b.physics.viscous_integration = sph::ViscousIntegration::crank_nicolson;
  EXPECT_THROW(sph::Simulation(b.particles, b.physics, b.domain), std::invalid_argument);
}

}  // namespace
