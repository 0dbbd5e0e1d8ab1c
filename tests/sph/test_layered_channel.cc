// Two fluids in layers between the walls of a channel, driven by one pressure gradient G: the
// multi-phase terms (Hu & Adams 2006; docs/physics.md section 1) against the exact steady profile.
// The shear stress tau = tau0 - G y is continuous across the interface y = a and du/dy = tau / mu
// in each layer; u(0) = u(l) = 0 gives tau0 = G (a^2 / mu1 + (l^2 - a^2) / mu2) / (2 (a / mu1 +
// (l - a) / mu2)).
#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "sph/channel_fill.h"
#include "sph/simulation.h"

namespace {

constexpr double width = 1.0, drive = 1.0;  // l, and G: the force per unit volume rho0 F

struct Layers {
  double density_1, viscosity_1, density_2, viscosity_2;  // the lower layer (y < l/2), the upper
};

double exact_velocity(double y, const Layers& f) {
  const double a = 0.5 * width, l = width, mu1 = f.viscosity_1, mu2 = f.viscosity_2, g = drive;
  const double tau0 = g * (a * a / mu1 + (l * l - a * a) / mu2) / (2.0 * (a / mu1 + (l - a) / mu2));
  if (y <= a) return (tau0 * y - 0.5 * g * y * y) / mu1;
  const double ua = (tau0 * a - 0.5 * g * a * a) / mu1;
  return ua + (tau0 * (y - a) - 0.5 * g * (y * y - a * a)) / mu2;
}

// `across` particles across, the cell scenes' numerics: quintic at h = dx, Adami walls, the
// relative equation of state, number-density masses, Crank-Nicolson viscosity (whose steady state
// is the explicit step's: the same errors to three digits, measured); each layer's walls with its
// own viscosity; to t = l^2 / nu_min, when the start-up's slowest mode, e^(-pi^2 nu t / l^2), is
// below 1e-4. L2 over the fluid particles relative to the exact maximum.
double layered_error(const Layers& f, sph::DensityForm form, sph::InterfaceViscosity interface, int across = 20) {
  const double dx = width / across;
  sph::Physics physics;
  physics.kernel = sph::KernelType::quintic_spline;
  physics.smoothing_length = dx;
  physics.wall_model = sph::WallModel::adami;
  physics.equation_of_state = sph::EquationOfState::relative;
  physics.density = form;
  physics.interface_viscosity = interface;
  physics.viscous_integration = sph::ViscousIntegration::crank_nicolson;
  physics.reference_density = f.density_1;
  physics.body_force.x = drive / f.density_1;
  physics.body_force.per_unit_volume = true;
  double u_max = 0.0;
  for (int k = 0; k <= 1000; ++k) u_max = std::max(u_max, exact_velocity(width * k / 1000.0, f));
  physics.sound_speed = 10.0 * u_max;
  physics.speed_limit = 10.0 * u_max;
  sph::StraightChannel channel;
  channel.period = width;
  channel.upper_wall_y = width;
  const int rows = sph::wall_rows_for_support(sph::support_factor(physics.kernel) * dx, dx);
  sph::ChannelParticles fill = sph::fill_straight_channel(channel, across, rows, {f.density_1, f.viscosity_1});
  sph::Particles& p = fill.particles;
  for (std::size_t i = 0; i < p.size(); ++i)
    if (p.y[i] > 0.5 * width) {
      p.mu[i] = f.viscosity_2;
      if (p.kind[i] == sph::Kind::fluid) {
        p.rho0[i] = p.rho[i] = f.density_2;
        p.m[i] = f.density_2 * dx * dx;
      }
    }
  sph::set_masses_from_number_density(p, fill.domain, physics.kernel, physics.smoothing_length);
  sph::Simulation simulation(p, physics, fill.domain);
  const double nu_min = std::min(f.viscosity_1 / f.density_1, f.viscosity_2 / f.density_2);
  simulation.advance_to(width * width / nu_min);
  const sph::Particles& q = simulation.particles();
  double sum = 0.0;
  int n = 0;
  for (std::size_t i = 0; i < q.size(); ++i) {
    if (q.kind[i] != sph::Kind::fluid) continue;
    const double e = q.vx[i] - exact_velocity(q.y[i], f);
    sum += e * e;
    ++n;
  }
  return std::sqrt(sum / n) / u_max;
}

// The plasma/cytoplasm pair of the physiological set: a viscosity five times the other's.
constexpr Layers viscosity_jump{1.0, 1.0, 1.0, 5.0};
constexpr Layers density_and_viscosity_jump{1.0, 1.0, 5.0, 5.0};

// The harmonic pair viscosity 2 mu_i mu_j / (mu_i + mu_j) carries the shear stress across the
// jump as layers in series do: measured L2 5.48e-3 at 20 across, 1.28e-3 at 40 (order 2.1), as
// in one fluid. The bounds twice those, and second order.
TEST(LayeredChannel, HarmonicPairViscosityIsSecondOrderAcrossAViscosityJump) {
  const double e20 = layered_error(viscosity_jump, sph::DensityForm::number_density, sph::InterfaceViscosity::harmonic, 20);
  const double e40 = layered_error(viscosity_jump, sph::DensityForm::number_density, sph::InterfaceViscosity::harmonic, 40);
  EXPECT_LT(e20, 2.0 * 5.475e-3);
  EXPECT_LT(e40, 2.0 * 1.284e-3);
  EXPECT_GE(std::log2(e20 / e40), 1.5) << e20 << " -> " << e40;
}

// The arithmetic mean overstates the stress the interface carries: first order, measured 1.30e-2
// and 7.73e-3 (order 0.75), six times the harmonic mean's error at 40 across. The bounds twice
// the measured errors, and at 40 across at least three times the harmonic mean's.
TEST(LayeredChannel, ArithmeticPairViscosityIsFirstOrderAcrossAViscosityJump) {
  const double e20 = layered_error(viscosity_jump, sph::DensityForm::number_density, sph::InterfaceViscosity::arithmetic, 20);
  const double e40 = layered_error(viscosity_jump, sph::DensityForm::number_density, sph::InterfaceViscosity::arithmetic, 40);
  EXPECT_LT(e20, 2.0 * 1.301e-2);
  EXPECT_LT(e40, 2.0 * 7.732e-3);
  EXPECT_GT(e40, 3.0 * layered_error(viscosity_jump, sph::DensityForm::number_density, sph::InterfaceViscosity::harmonic, 40));
}

// The number density (Hu & Adams 2006) starts and keeps each phase at its own rest density across
// a density jump of five, by summation or by its rate: measured 5.44e-3 and 1.25e-3 (order 2.1),
// both forms. The bounds twice those, and second order.
TEST(LayeredChannel, NumberDensityFormsCarryADensityJump) {
  for (sph::DensityForm form : {sph::DensityForm::number_density, sph::DensityForm::number_density_continuity}) {
    const double e20 = layered_error(density_and_viscosity_jump, form, sph::InterfaceViscosity::harmonic, 20);
    const double e40 = layered_error(density_and_viscosity_jump, form, sph::InterfaceViscosity::harmonic, 40);
    EXPECT_LT(e20, 2.0 * 5.437e-3) << sph::to_string(form);
    EXPECT_LT(e40, 2.0 * 1.246e-3) << sph::to_string(form);
    EXPECT_GE(std::log2(e20 / e40), 1.5) << sph::to_string(form) << ": " << e20 << " -> " << e40;
  }
}

// The mass summation smears the density across the jump (a particle next to it sums its
// neighbours' heavier masses): the density check stops the run in its first step.
TEST(LayeredChannel, MassSummationCannotHoldADensityJump) {
  try {
    layered_error(density_and_viscosity_jump, sph::DensityForm::summation, sph::InterfaceViscosity::harmonic, 20);
    ADD_FAILURE() << "the summation density held a density jump of five";
  } catch (const sph::InstabilityError& e) {
    EXPECT_NE(std::string(e.what()).find("density"), std::string::npos) << e.what();
  }
}

}  // namespace
