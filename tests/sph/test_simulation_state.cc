// Checkpoint and restart at the core: a simulation restored from another's state
// (Simulation::state/restore) continues bit for bit as the one it was taken from, through
// neighbour rebuilds and reorders, for every density form, both viscosity forms, implicit
// viscosity, dual time stepping with the kernel correction and shifting (saved inside an
// advection step) and the wall models; a state of another scene is refused.
#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "periodic_box.h"
#include "sph/channel_fill.h"
#include "sph/simulation.h"

namespace {

struct Case {
  std::string name;
  sph::DensityForm density;
  sph::ViscosityForm viscosity;
  sph::ViscousIntegration integration;
  bool channel;  // walls (Adami's model) and a body force; otherwise a periodic box
  bool dual = false;  // dual time stepping with the kernel correction and particle shifting
};

void PrintTo(const Case& c, std::ostream* out) { *out << c.name; }

struct Scene {
  sph::Particles particles;
  sph::Domain domain;
  sph::Physics physics;
};

Scene make_scene(const Case& c) {
  Scene s;
  const double dx = 1e-5;
  if (c.channel) {
    // Poiseuille flow of U about 1e-2 m/s between plates 16 dx apart: particles move a kernel
    // skin in a few hundred steps.
    const int across = 16;
    const double l = across * dx;
    auto fill = sph::fill_straight_channel({24 * dx, 0.0, l, 0.0, 0.0}, across, 4, {1e3, 1e-3});
    s.particles = std::move(fill.particles);
    s.domain = fill.domain;
    s.physics.wall_model = sph::WallModel::adami;
    s.physics.body_force.x = 8.0 * 1e-2 * 1e-6 / (l * l);
    s.physics.reference_density = 1e3;
  } else {
    sph_test::Box b = sph_test::jittered_periodic_box(20, dx, 0.03, 5e-3, 7, 1e3, 1e-5);
    s.particles = std::move(b.particles);
    s.domain = b.domain;
    s.physics = b.physics;
  }
  s.physics.kernel = sph::KernelType::quintic_spline;
  s.physics.smoothing_length = 1.2 * dx;
  s.physics.sound_speed = 1e-1;
  s.physics.density = c.density;
  s.physics.viscosity = c.viscosity;
  s.physics.viscous_integration = c.integration;
  s.physics.reorder_interval = 2;  // reorders often, so that the continuation meets them
  if (c.dual) {
    s.physics.time_stepping = sph::TimeStepping::dual;
    s.physics.kernel_correction = true;
    s.physics.shifting_coefficient = 0.2;
    s.physics.sound_speed = 1.0;  // acoustic sub-steps a tenth of the advection step
  }
  return s;
}

void expect_bitwise_equal(const std::vector<double>& a, const std::vector<double>& b, const char* name) {
  ASSERT_EQ(a.size(), b.size()) << name;
  std::size_t differing = 0;
  for (std::size_t i = 0; i < a.size(); ++i) differing += a[i] != b[i];
  EXPECT_EQ(differing, 0u) << name << ": " << differing << " of " << a.size() << " values differ";
}

class ContinuationFromState : public ::testing::TestWithParam<Case> {};

TEST_P(ContinuationFromState, IsBitwiseTheUninterruptedRun) {
  Scene scene = make_scene(GetParam());
  sph::Simulation uninterrupted(scene.particles, scene.physics, scene.domain);
  const double dt = uninterrupted.next_time_step();
  const double steps = GetParam().dual ? 10.0 : 1.0;  // the dual scene's sub-steps are ten times shorter
  sph::SimulationState saved;
  if (GetParam().dual) {
    // The end of advance_to ends an advection step; save after a sub-step inside one instead.
    uninterrupted.advance_to(155 * steps * dt, [&](const sph::Simulation& s) {
      if (s.steps() == 1234) saved = s.state();
    });
    EXPECT_GT(saved.advection_elapsed, 0.0) << "saved inside an advection step";
  } else {
    uninterrupted.advance_to(155 * steps * dt);
    saved = uninterrupted.state();
  }
  uninterrupted.advance_to(400 * steps * dt);

  sph::Simulation restarted(scene.particles, scene.physics, scene.domain);
  restarted.restore(saved);
  if (GetParam().dual) restarted.advance_to(155 * steps * dt);  // the end of that call, as above
  restarted.advance_to(400 * steps * dt);

  const sph::SimulationState a = uninterrupted.state(), b = restarted.state();
  ASSERT_GT(a.neighbour_builds, saved.neighbour_builds + 2) << "the continuation must rebuild the lists";
  EXPECT_EQ(a.steps, b.steps);
  EXPECT_EQ(a.time, b.time);
  EXPECT_EQ(a.pair_interactions, b.pair_interactions);
  EXPECT_EQ(a.neighbour_builds, b.neighbour_builds);
  EXPECT_EQ(a.advection_steps, b.advection_steps);
  EXPECT_EQ(a.advection_elapsed, b.advection_elapsed);
  EXPECT_EQ(a.particles.id, b.particles.id);
  expect_bitwise_equal(a.particles.x, b.particles.x, "x");
  expect_bitwise_equal(a.particles.y, b.particles.y, "y");
  expect_bitwise_equal(a.particles.vx, b.particles.vx, "vx");
  expect_bitwise_equal(a.particles.vy, b.particles.vy, "vy");
  expect_bitwise_equal(a.particles.ax, b.particles.ax, "ax");
  expect_bitwise_equal(a.particles.rho, b.particles.rho, "rho");
  expect_bitwise_equal(a.particles.p, b.particles.p, "p");
  expect_bitwise_equal(a.particles.prior_ax, b.particles.prior_ax, "prior_ax");
  expect_bitwise_equal(a.particles.correction_xx, b.particles.correction_xx, "correction_xx");
  EXPECT_EQ(a.implicit_viscosity.solves, b.implicit_viscosity.solves);
  EXPECT_EQ(a.implicit_viscosity.iterations, b.implicit_viscosity.iterations);
  // Something happened: the flow moved on from the saved state.
  EXPECT_NE(a.particles.x, saved.particles.x);
}

INSTANTIATE_TEST_SUITE_P(
    DensityViscosityAndWalls, ContinuationFromState,
    ::testing::Values(
        Case{"box_summation_morris", sph::DensityForm::summation, sph::ViscosityForm::morris,
             sph::ViscousIntegration::explicit_step, false},
        Case{"box_continuity_strain_rate", sph::DensityForm::continuity, sph::ViscosityForm::strain_rate,
             sph::ViscousIntegration::explicit_step, false},
        Case{"box_number_density_crank_nicolson", sph::DensityForm::number_density, sph::ViscosityForm::morris,
             sph::ViscousIntegration::crank_nicolson, false},
        Case{"channel_adami_summation_morris", sph::DensityForm::summation, sph::ViscosityForm::morris,
             sph::ViscousIntegration::explicit_step, true},
        Case{"channel_adami_continuity_strain_rate", sph::DensityForm::continuity, sph::ViscosityForm::strain_rate,
             sph::ViscousIntegration::explicit_step, true},
        Case{"channel_adami_backward_euler", sph::DensityForm::summation, sph::ViscosityForm::morris,
             sph::ViscousIntegration::backward_euler, true},
        Case{"channel_adami_dual_corrected_shifted", sph::DensityForm::summation, sph::ViscosityForm::morris,
             sph::ViscousIntegration::explicit_step, true, true}),
    [](const ::testing::TestParamInfo<Case>& info) { return info.param.name; });

TEST(SimulationState, OfAnotherSceneIsRefused) {
  Scene scene = make_scene({"box", sph::DensityForm::summation, sph::ViscosityForm::morris,
                            sph::ViscousIntegration::explicit_step, false});
  sph::Simulation simulation(scene.particles, scene.physics, scene.domain);
  sph::SimulationState state = simulation.state();
  state.particles.x.pop_back();  // arrays of different lengths
  EXPECT_THROW(simulation.restore(state), std::invalid_argument);

  Scene channel = make_scene({"channel", sph::DensityForm::summation, sph::ViscosityForm::morris,
                              sph::ViscousIntegration::explicit_step, true});
  const sph::Simulation other(channel.particles, channel.physics, channel.domain);
  try {
    simulation.restore(other.state());  // another particle count
    ADD_FAILURE() << "a state of another scene was taken";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("not of this scene"), std::string::npos) << e.what();
  }

  sph::SimulationState swapped = simulation.state();
  swapped.particles.kind[3] = sph::Kind::wall;  // a fluid particle of the scene saved as a wall
  EXPECT_THROW(simulation.restore(swapped), std::invalid_argument);
}

}  // namespace
