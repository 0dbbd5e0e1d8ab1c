// The scheme choices that act away from walls, on two doubly periodic exact solutions of the
// Navier-Stokes equations, k = 2 pi / L:
// - the Taylor-Green vortex (Taylor & Green 1937), pure normal strain along x and y,
//     u = -U cos(k x) sin(k y) e^(-2 nu k^2 t),  v = U sin(k x) cos(k y) e^(-2 nu k^2 t),
//   whose pressure -rho U^2 / 4 (cos 2kx + cos 2ky) e^(-4 nu k^2 t) balances the convective term;
// - the decaying shear wave, pure shear strain, u = U sin(k y) e^(-nu k^2 t), v = 0, p = 0.
// In both the velocity decays by viscosity alone.
#include <gtest/gtest.h>

#include <cmath>
#include <ostream>
#include <string>

#include "sph/simulation.h"
#include "periodic_box.h"

namespace {

constexpr double box = 1.0, top_speed = 1.0, rest_density = 1.0;
constexpr double reynolds_number = 0.1;

enum class Flow { taylor_green, shear_wave };

// n x n particles on the lattice, c = 10 U, from the exact velocity and (through the equation of
// state) pressure to t = one e-fold of the decay: sqrt(mean |v - v_exact|^2) / (U e^(-rate t))
// over the particles at their positions.
double decaying_flow(Flow flow, int n, const sph::Physics& numerics) {
  const double dx = box / n, nu = top_speed * box / reynolds_number, k = 2.0 * M_PI / box;
  const double rate = (flow == Flow::taylor_green ? 2.0 : 1.0) * nu * k * k;
  auto exact = [&](double x, double y, double decay, double& u, double& v) {
    if (flow == Flow::taylor_green) {
      u = -top_speed * std::cos(k * x) * std::sin(k * y) * decay;
      v = top_speed * std::sin(k * x) * std::cos(k * y) * decay;
    } else {
      u = top_speed * std::sin(k * y) * decay;
      v = 0.0;
    }
  };
  sph_test::Box b = sph_test::jittered_periodic_box(n, dx, 0.0, 0.0, 1, rest_density, nu * rest_density);
  sph::Physics physics = numerics;
  physics.smoothing_length *= dx;  // given over dx
  physics.sound_speed = 10.0 * top_speed;
  physics.reference_density = rest_density;
  for (std::size_t i = 0; i < b.particles.size(); ++i) {
    const double x = b.particles.x[i], y = b.particles.y[i];
    exact(x, y, 1.0, b.particles.vx[i], b.particles.vy[i]);
    if (flow == Flow::taylor_green) {
      const double p = -rest_density * top_speed * top_speed / 4.0 * (std::cos(2 * k * x) + std::cos(2 * k * y));
      b.particles.rho[i] = rest_density + p / (physics.sound_speed * physics.sound_speed);
    }
  }
  sph::Simulation simulation(std::move(b.particles), physics, b.domain);
  simulation.advance_to(1.0 / rate);
  const sph::Particles& p = simulation.particles();
  const double decay = std::exp(-rate * simulation.time());
  double sum = 0.0;
  for (std::size_t i = 0; i < p.size(); ++i) {
    double u, v;
    exact(p.x[i], p.y[i], decay, u, v);
    sum += (p.vx[i] - u) * (p.vx[i] - u) + (p.vy[i] - v) * (p.vy[i] - v);
  }
  return std::sqrt(sum / double(p.size())) / (top_speed * decay);
}

double taylor_green(int n, const sph::Physics& numerics) { return decaying_flow(Flow::taylor_green, n, numerics); }

// The start-up studies' numerics without walls: the quintic spline at h = dx, summation density,
// Morris viscosity, explicit kick-drift-kick at the viscous bound, the equation of state without a
// background pressure; each case changes one choice.
sph::Physics base_numerics() {
  sph::Physics p;
  p.kernel = sph::KernelType::quintic_spline;
  p.smoothing_length = 1.0;  // over dx
  p.equation_of_state = sph::EquationOfState::relative;
  return p;
}

struct Choice {
  const char* name;
  void (*set)(sph::Physics&);
  double measured_20, measured_40;  // L2 at 20 and 40 across
  bool second_order;                // the observed order 20 -> 40 is at least 1.5
};

// At Re = U L / nu = 0.1 the vortex decays by viscosity in 1.3e-3 s L^2 / (U L), before the
// particles move: the test of each choice's viscous and pressure operators and of the time
// integration, against the exact decay. The bounds are twice the measured errors at both
// resolutions; a wrong sign or a factor off by 10% in a term moves the error at one e-fold to
// several per cent. Measured beside them: the time error and the space error partly cancel at the
// viscous bound (at half the step the default's error is 1.2e-2 at 20 across, not 8.1e-3).
const Choice choices[] = {
    {"default", [](sph::Physics&) {}, 8.116e-3, 2.192e-3, true},
    {"cubic_spline_at_1_5_dx",
     [](sph::Physics& p) {
       p.kernel = sph::KernelType::cubic_spline;
       p.smoothing_length = 1.5;
     },
     6.758e-3, 2.250e-3, true},
    // Wendland C2 at h = 1.3 dx misses the Laplacian by its lattice constant, 3.6%, at every
    // resolution; the kernel correction (Bonet & Lok 1999) removes most of it.
    {"wendland_c2_at_1_3_dx",
     [](sph::Physics& p) {
       p.kernel = sph::KernelType::wendland_c2;
       p.smoothing_length = 1.3;
     },
     3.653e-2, 3.416e-2, false},
    {"wendland_c2_with_kernel_correction",
     [](sph::Physics& p) {
       p.kernel = sph::KernelType::wendland_c2;
       p.smoothing_length = 1.3;
       p.kernel_correction = true;
     },
     1.006e-2, 8.088e-3, false},
    {"continuity", [](sph::Physics& p) { p.density = sph::DensityForm::continuity; }, 8.488e-3, 3.697e-3, false},
    {"normalised_summation", [](sph::Physics& p) { p.density = sph::DensityForm::normalised_summation; }, 7.934e-3,
     1.751e-3, true},
    {"number_density", [](sph::Physics& p) { p.density = sph::DensityForm::number_density; }, 8.116e-3, 2.192e-3,
     true},
    {"number_density_continuity", [](sph::Physics& p) { p.density = sph::DensityForm::number_density_continuity; },
     8.488e-3, 3.697e-3, false},
    {"strain_rate_viscosity", [](sph::Physics& p) { p.viscosity = sph::ViscosityForm::strain_rate; }, 5.874e-2,
     1.386e-2, true},
    {"riemann_dissipation_density",
     [](sph::Physics& p) {
       p.density = sph::DensityForm::continuity;
       p.riemann_dissipation = sph::RiemannDissipation::density;
     },
     8.420e-3, 3.604e-3, false},
    {"riemann_dissipation_full", [](sph::Physics& p) { p.riemann_dissipation = sph::RiemannDissipation::full; },
     7.922e-3, 2.142e-3, true},
    {"absolute_equation_of_state", [](sph::Physics& p) { p.equation_of_state = sph::EquationOfState::absolute; },
     8.111e-3, 2.189e-3, true},
    // Implicit viscosity at a twentieth of the acoustic bound (the decay takes one acoustic step).
    {"crank_nicolson",
     [](sph::Physics& p) {
       p.viscous_integration = sph::ViscousIntegration::crank_nicolson;
       p.time_step_factor = 0.05;
     },
     1.727e-2, 4.258e-3, true},
    {"backward_euler",
     [](sph::Physics& p) {
       p.viscous_integration = sph::ViscousIntegration::backward_euler;
       p.time_step_factor = 0.05;
     },
     2.469e-2, 8.206e-3, false},
    {"dual_time_stepping", [](sph::Physics& p) { p.time_stepping = sph::TimeStepping::dual; }, 1.468e-3, 1.537e-3,
     false},
};

void PrintTo(const Choice& c, std::ostream* os) { *os << c.name; }

class TaylorGreenChoice : public ::testing::TestWithParam<Choice> {};

TEST_P(TaylorGreenChoice, DecaysAsTheExactVortexAtReynolds0_1) {
  const Choice& c = GetParam();
  sph::Physics physics = base_numerics();
  c.set(physics);
  const double e20 = taylor_green(20, physics), e40 = taylor_green(40, physics);
  EXPECT_LT(e20, 2.0 * c.measured_20) << c.name;
  EXPECT_LT(e40, 2.0 * c.measured_40) << c.name;
  if (c.second_order) {
    EXPECT_GE(std::log2(e20 / e40), 1.5) << c.name << ": " << e20 << " -> " << e40;
  }
}

INSTANTIATE_TEST_SUITE_P(EveryChoice, TaylorGreenChoice, ::testing::ValuesIn(choices),
                         [](const ::testing::TestParamInfo<Choice>& info) { return std::string(info.param.name); });

// The kernel correction removes the Wendland kernel's lattice constant: the error falls by more
// than a third at 40 across (measured: 3.4e-2 to 8.1e-3).
TEST(TaylorGreen, KernelCorrectionRemovesTheWendlandLatticeConstant) {
  sph::Physics plain = base_numerics();
  plain.kernel = sph::KernelType::wendland_c2;
  plain.smoothing_length = 1.3;
  sph::Physics corrected = plain;
  corrected.kernel_correction = true;
  EXPECT_LT(taylor_green(40, corrected), taylor_green(40, plain) / 3.0);
}

// The shear wave's strain is all in the off-diagonal component, which the Taylor-Green vortex
// does not have: the viscosity forms there. Measured at 20 / 40 across: Morris 3.71e-3 / 5.98e-4
// (order 2.6), the strain-rate form 2.86e-2 / 6.37e-3 (order 2.2); the bounds twice those, and
// second order.
TEST(ShearWave, DecaysAsTheExactWaveWithEitherViscosityForm) {
  struct Form {
    sph::ViscosityForm form;
    double measured_20, measured_40;
  };
  for (const Form& f : {Form{sph::ViscosityForm::morris, 3.710e-3, 5.977e-4},
                        Form{sph::ViscosityForm::strain_rate, 2.863e-2, 6.368e-3}}) {
    sph::Physics p = base_numerics();
    p.viscosity = f.form;
    const double e20 = decaying_flow(Flow::shear_wave, 20, p), e40 = decaying_flow(Flow::shear_wave, 40, p);
    EXPECT_LT(e20, 2.0 * f.measured_20) << sph::to_string(f.form);
    EXPECT_LT(e40, 2.0 * f.measured_40) << sph::to_string(f.form);
    EXPECT_GE(std::log2(e20 / e40), 1.5) << sph::to_string(f.form) << ": " << e20 << " -> " << e40;
  }
}

}  // namespace
