// The scenes as the studies build them: the thesis' particle count, a coarse Poiseuille run whose
// error against the series stays under a bound and falls at second order, and Couette at t = 1 s.
#include <gtest/gtest.h>

#include <string>
#include <utility>
#include <vector>

#include "coupling/error_norms.h"
#include "sph/simulation.h"
#include "studies/harness/input_error.h"
#include "studies/scenes/startup_scene.h"

namespace {

studies::ParameterSet scene_parameters(studies::StartupFlowKind kind) {
  studies::ParameterSet p;
  studies::declare_startup_scene_parameters(p, kind);
  return p;
}

TEST(StartupScene, HasTheThesisParticleCountOnTheThesisDomain) {
  // Thesis section 4.1: 20 x 40 fluid particles and 60 wall particles on each side, 920 in all.
  auto p = scene_parameters(studies::StartupFlowKind::couette);
  p.set("channel_length", "0.5e-3");
  p.set("smoothing_ratio", "1");  // the thesis' h = dx: three wall rows (the study's default is 1.5 dx)
  const auto scene = studies::make_startup_scene(studies::StartupFlowKind::couette, 40, p);
  EXPECT_EQ(scene.fill.particles.count(sph::Kind::fluid), 800u);
  EXPECT_EQ(scene.fill.particles.count(sph::Kind::wall), 120u);
  EXPECT_DOUBLE_EQ(scene.exact->reference_velocity(), 2.5e-5);
}

TEST(StartupScene, RefusesAPeriodShorterThanTwoSupportsNamingIt) {
  auto p = scene_parameters(studies::StartupFlowKind::poiseuille);
  p.set("channel_length", "0.5e-3");
  try {
    studies::make_startup_scene(studies::StartupFlowKind::poiseuille, 10, p);
    FAIL() << "not refused";
  } catch (const studies::InputError& e) {
    EXPECT_NE(std::string(e.what()).find("'channel_length'"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("0.0006"), std::string::npos) << e.what();
  }
}

// L2 error of a Poiseuille run at `across` particles, at t = 0.225 s (a quarter of the viscous time),
// with the scene's parameters changed by `changes`; and the steps it took.
struct PoiseuilleRun {
  double l2 = 0.0;
  std::uint64_t steps = 0;
};
PoiseuilleRun poiseuille_run(int across, const std::vector<std::pair<std::string, std::string>>& changes = {}) {
  auto p = scene_parameters(studies::StartupFlowKind::poiseuille);
  for (const auto& [name, value] : changes) p.set(name, value);
  auto scene = studies::make_startup_scene(studies::StartupFlowKind::poiseuille, across, p);
  sph::Simulation simulation(std::move(scene.fill.particles), scene.physics, scene.fill.domain);
  simulation.advance_to(0.225);
  return {studies::compare_with_series(simulation, scene).errors.l2, simulation.steps()};
}
double poiseuille_error(int across) { return poiseuille_run(across).l2; }

TEST(StartupScene, CoarsePoiseuilleRunIsUnderItsErrorBoundAndConvergesAtSecondOrder) {
  // Measured: 1.04e-2 at 10 across and 2.44e-3 at 20 across (docs/verification/startup-flows.md).
  const double coarse = poiseuille_error(10), fine = poiseuille_error(20);
  EXPECT_LT(coarse, 1.2e-2);
  EXPECT_LT(fine, 3.0e-3);
  EXPECT_GT(coupling::observed_order(coarse, fine, 10, 20), 1.8);
}

TEST(StartupScene, CrankNicolsonViscosityReachesTheExplicitErrorInAQuarterOfTheSteps) {
  // At 20 across the explicit step is the viscous bound, 1/40 of the acoustic one; implicit
  // viscosity at a tenth of the acoustic bound takes 4x longer steps. Measured at 40 across
  // (docs/verification/cost-and-performance.md): 3.9e-4 against the explicit 4.4e-4 at 32x longer steps.
  const PoiseuilleRun explicit_run = poiseuille_run(20);
  for (const char* integration : {"crank_nicolson", "backward_euler"}) {
    const PoiseuilleRun implicit_run =
        poiseuille_run(20, {{"viscous_integration", integration}, {"time_step_factor", "0.1"}});
    EXPECT_LE(4 * implicit_run.steps, explicit_run.steps + 4) << integration;
    if (std::string(integration) == "crank_nicolson")
      EXPECT_LT(implicit_run.l2, 1.1 * explicit_run.l2) << implicit_run.l2 << " vs " << explicit_run.l2;
    else  // first order in time: the same bound as the explicit run, not its error
      EXPECT_LT(implicit_run.l2, 3.0e-3) << implicit_run.l2;
  }
}

// L2 error of a Couette run at `across` particles at t = 1 s (the viscous time l^2 / nu), when
// the slowest transient mode is down to 3.3e-5 of v0 and whatever the scheme leaves shows.
double couette_error_at_one_second(int across, const std::vector<std::pair<std::string, std::string>>& changes = {}) {
  auto p = scene_parameters(studies::StartupFlowKind::couette);
  for (const auto& [name, value] : changes) p.set(name, value);
  auto scene = studies::make_startup_scene(studies::StartupFlowKind::couette, across, p);
  sph::Simulation simulation(std::move(scene.fill.particles), scene.physics, scene.fill.domain);
  simulation.advance_to(1.0);
  return studies::compare_with_series(simulation, scene).errors.l2;
}

TEST(StartupScene, CouetteAtTheViscousTimeConvergesAtSecondOrder) {
  // Measured (docs/verification/startup-flows.md): 3.26e-6 at 10 and 7.89e-7 at 20 across, order 2.05.
  const double coarse = couette_error_at_one_second(10), fine = couette_error_at_one_second(20);
  EXPECT_LT(coarse, 4e-6);
  EXPECT_LT(fine, 1e-6);
  EXPECT_GT(coupling::observed_order(coarse, fine, 10, 20), 1.8);
}

// equation_of_state = auto by the lattice number Lambda = U_ref l^2 / (nu dx): the thesis case at
// 80 across (U_max = 2.5e-5 m/s, l = 1 mm, nu = 1e-6 m^2/s, dx = 12.5 um) is Lambda = 2; a force
// 100 times larger (Re 2.5) makes it 200, where the relative equation of state comes with
// shifting by speed. A value set by hand is kept.
TEST(StartupScene, ChoosesTheEquationOfStateByTheLatticeNumber) {
  auto p = scene_parameters(studies::StartupFlowKind::poiseuille);
  const auto thesis = studies::make_startup_scene(studies::StartupFlowKind::poiseuille, 80, p);
  EXPECT_NEAR(thesis.lattice_number, 2.0, 1e-12);
  EXPECT_EQ(thesis.physics.equation_of_state, sph::EquationOfState::absolute);
  p.set("body_force", "2e-2");
  const auto inertial = studies::make_startup_scene(studies::StartupFlowKind::poiseuille, 80, p);
  EXPECT_NEAR(inertial.lattice_number, 200.0, 1e-9);
  EXPECT_EQ(inertial.physics.equation_of_state, sph::EquationOfState::relative);
  EXPECT_EQ(inertial.physics.shifting_coefficient, 1.0);
  EXPECT_EQ(inertial.physics.shifting_scale, sph::ShiftingScale::speed);
  EXPECT_EQ(thesis.physics.shifting_coefficient, 0.0);
  p.set("equation_of_state", "absolute");
  EXPECT_EQ(studies::make_startup_scene(studies::StartupFlowKind::poiseuille, 80, p).physics.equation_of_state,
            sph::EquationOfState::absolute);
}

TEST(StartupScene, RefusesImplicitViscosityWithTheStrainRateFormNamingBoth) {
  auto p = scene_parameters(studies::StartupFlowKind::poiseuille);
  p.set("viscous_integration", "crank_nicolson");
  p.set("viscosity_form", "strain_rate");
  try {
    studies::make_startup_scene(studies::StartupFlowKind::poiseuille, 20, p);
    FAIL() << "not refused";
  } catch (const studies::InputError& e) {
    EXPECT_NE(std::string(e.what()).find("'viscous_integration'"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("strain_rate"), std::string::npos) << e.what();
  }
}

}  // namespace
