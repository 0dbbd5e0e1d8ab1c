// The run-time checks, each triggered: a non-finite value, a speed above the limit, a density off
// its rest density by more than the limit, a particle out of the domain (beyond the walls' rows) or
// behind a wall line, a membrane crossing itself, a particle leaked through the membrane. Each
// stops the run with sph::InstabilityError saying which check, when and where; through rbc-study
// that is exit code 3 with the message, and the snapshots written before it kept.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <limits>
#include <string>

#include "tests/studies/harness/rbc_study_command.h"
#include "studies/scenes/cell_scene.h"

namespace {

using namespace studies;

// The quick parachute scene of the thesis's set (linear springs) with the membrane checked after
// every step; `change` alters its particles or physics before the run starts.
std::string instability_message(const std::function<void(CellScene&)>& change, int steps = 3,
                                const std::vector<std::string>& assignments = {}) {
  ParameterSet p;
  declare_cell_scene_parameters(p, CellSceneKind::parachute, true);
  p.set("membrane_check_interval", "1");
  for (const std::string& a : assignments) p.set_assignment(a);
  CellScene s = make_cell_scene(CellSceneKind::parachute, "thesis", p);
  change(s);
  sph::Simulation simulation(std::move(s.fill.particles), s.physics, s.fill.domain, s.membrane);
  try {
    simulation.advance_to(steps * simulation.next_time_step());
  } catch (const sph::InstabilityError& e) {
    return e.what();
  }
  return "";
}

// A plasma particle well away from the cell and the walls, and the ring's particle indices.
std::size_t plasma_particle(const CellScene& s) {
  const sph::Particles& p = s.fill.particles;
  for (std::size_t i = 0; i < p.size(); ++i)
    if (p.kind[i] == sph::Kind::fluid && std::abs(p.y[i] - s.initial_centroid_y) < 1e-6 &&
        std::abs(p.x[i] - s.initial_centroid_x) > 8e-6)
      return i;
  ADD_FAILURE() << "no plasma particle on the axis away from the cell";
  return 0;
}

std::size_t ring_particle(const CellScene& s, int position) {
  const sph::Particles& p = s.fill.particles;
  for (std::size_t i = 0; i < p.size(); ++i)
    if (p.ring[i] == position) return i;
  ADD_FAILURE() << "no ring position " << position;
  return 0;
}

void expect_contains(const std::string& message, const std::string& part) {
  EXPECT_NE(message.find(part), std::string::npos) << "message: '" << message << "' lacks '" << part << "'";
}

TEST(RunTimeChecks, TheUndisturbedSceneRunsThrough) {
  EXPECT_EQ(instability_message([](CellScene&) {}), "");
}

TEST(RunTimeChecks, NonFiniteValue) {
  const std::string m = instability_message([](CellScene& s) {
    s.fill.particles.vx[plasma_particle(s)] = std::numeric_limits<double>::quiet_NaN();
  });
  expect_contains(m, "unstable: non-finite value");
  expect_contains(m, "at t = ");
  expect_contains(m, "particle id ");
}

TEST(RunTimeChecks, NonFiniteValueWithImplicitViscosityNamesTheParticle) {
  // The implicit kick's system takes the non-finite velocity first: its conjugate gradients fail,
  // and the message names the particle.
  std::int64_t id = -1;
  const std::string m = instability_message(
      [&](CellScene& s) {
        const std::size_t i = plasma_particle(s);
        id = s.fill.particles.id[i];
        s.fill.particles.vx[i] = std::numeric_limits<double>::quiet_NaN();
      },
      3, {"viscous_integration=crank_nicolson"});
  expect_contains(m, "implicit viscosity: the conjugate gradients did not reach the tolerance");
  expect_contains(m, "(relative residual nan)");
  expect_contains(m, "the velocity or acceleration of particle id " + std::to_string(id) + " at (x, y) = (");
}

TEST(RunTimeChecks, SpeedAboveTheLimit) {
  const std::string m = instability_message([](CellScene& s) {
    s.fill.particles.vx[plasma_particle(s)] = 2.0 * s.physics.speed_limit;
  });
  expect_contains(m, "above the limit");
  expect_contains(m, "(step 1)");
}

TEST(RunTimeChecks, DensityOffItsRestDensity) {
  const std::string m = instability_message([](CellScene& s) {
    s.physics.density_deviation_limit = 0.05;
    // A second particle almost on top of another: the summation density there is far above rho0.
    const std::size_t i = plasma_particle(s);
    sph::Particles& p = s.fill.particles;
    const std::size_t k = p.add(sph::Kind::fluid, p.x[i] + 1e-8, p.y[i], p.m[i], p.rho0[i], p.mu[i]);
    p.id[k] = static_cast<std::int64_t>(k);
  }, 3, {"repulsion_strength=0"});  // the repulsion would fling them apart first
  expect_contains(m, "deviates from its phase's rest density");
  expect_contains(m, "by more than 5%");
}

TEST(RunTimeChecks, ParticleOutOfTheDomain) {
  const std::string m = instability_message([](CellScene& s) {
    const std::size_t i = plasma_particle(s);
    s.fill.particles.y[i] = s.fill.domain.y_max + 1e-7;  // beyond the upper wall's rows
  });
  expect_contains(m, "particle outside the domain (through a wall)");
}

TEST(RunTimeChecks, ParticleThroughAWall) {
  const std::string m = instability_message([](CellScene& s) {
    // Three quarters of a spacing behind the lower wall line, between its first two rows and
    // midway between two particles of each: inside the domain.
    const std::size_t i = plasma_particle(s);
    sph::Particles& p = s.fill.particles;
    p.x[i] += 0.5 * s.fill.spacing_x;
    p.y[i] = s.fill.domain.walls.lower(p.x[i]) - 0.75 * s.fill.spacing_y;
  });
  expect_contains(m, "particle through a wall: ");
  expect_contains(m, " m behind the wall line (allowed: ");
}

TEST(RunTimeChecks, MembraneCrossingItself) {
  const std::string m = instability_message(
      [](CellScene& s) {
        // Two ring particles a quarter of the ring apart trade places: the ring is a figure eight
        // (with their masses, so the densities stay; membrane laws and repulsion all but off, so
        // that no spring flings them apart first).
        sph::Particles& p = s.fill.particles;
        const int n = static_cast<int>(s.membrane.size());
        const std::size_t a = ring_particle(s, 1), b = ring_particle(s, 1 + n / 4);
        std::swap(p.x[a], p.x[b]);
        std::swap(p.y[a], p.y[b]);
        std::swap(p.m[a], p.m[b]);  // each place keeps its mass (Hu & Adams masses differ by place)
      },
      1, {"thesis.membrane_modulus=1e-12", "thesis.area_modulus=0", "thesis.bending_modulus=0", "repulsion_strength=0"});
  expect_contains(m, "the membrane crosses itself");
  expect_contains(m, "ring positions");
}

TEST(RunTimeChecks, ParticleLeakedThroughTheMembrane) {
  const std::string m = instability_message([](CellScene& s) {
    // A plasma particle and a cytoplasm particle trade places (the thesis's set: the same density
    // and viscosity inside and out, so nothing but the leak check can tell).
    const std::size_t i = plasma_particle(s);
    sph::Particles& p = s.fill.particles;
    std::size_t j = 0;
    while (p.kind[j] != sph::Kind::cytoplasm) ++j;
    std::swap(p.x[i], p.x[j]);
    std::swap(p.y[i], p.y[j]);
  }, 1);
  expect_contains(m, "leaked through the membrane");
  expect_contains(m, "2 particle(s) leaked through the membrane");
  expect_contains(m, "the first id ");
}

TEST(RunTimeChecks, ThroughRbcStudyExitWithCode3SayingWhichCheckAndKeepTheSnapshotsBefore) {
  const std::string folder = rbc_study_test::fresh_folder("run_time_check");
  // Eight times the acoustic bound: the start-up flow blows up within a few dozen steps.
  const rbc_study_test::Outcome o = rbc_study_test::rbc_study(
      "run poiseuille-convergence --quick --set resolutions=10 --set time_step_factor=8 --no-plots --output " +
      folder);
  EXPECT_EQ(o.exit_code, 3) << o.output;
  expect_contains(o.output, "unstable: ");
  expect_contains(o.output, " at t = ");
  EXPECT_TRUE(std::filesystem::exists(folder + "/vtk/poiseuille_n010_initial.vtp"));
  EXPECT_TRUE(std::filesystem::exists(folder + "/vtk/poiseuille_n010_unstable.vtp"))
      << "the failing state is written for a look in ParaView";
  EXPECT_FALSE(std::filesystem::exists(folder + "/summary.json"));
}

}  // namespace
