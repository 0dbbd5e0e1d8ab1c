// The cell scenes (studies/scenes/cell_scene.h): the quick parachute scene has the membrane, phases and
// dimensionless groups its parameters say; a cell in fluid at rest, with no driving, stays where
// it is and keeps its shape; a stretched cell relaxes back to its rest edge lengths; the
// membrane's internal forces leave the total momentum of the scene unchanged.
#include <gtest/gtest.h>

#include <cmath>
#include <string>
#include <utility>
#include <vector>

#include "studies/scenes/cell_scene.h"

namespace {

using namespace studies;

ParameterSet quick_parachute(const std::vector<std::string>& assignments = {}) {
  ParameterSet p;
  declare_cell_scene_parameters(p, CellSceneKind::parachute, true);
  for (const auto& a : assignments) p.set_assignment(a);
  return p;
}

TEST(CellScene, QuickParachuteHasTheMembranePhasesAndGroupsOfItsParameters) {
  const CellScene s = make_cell_scene(CellSceneKind::parachute, "physiological", quick_parachute());
  const sph::Particles& p = s.fill.particles;
  EXPECT_EQ(p.count(sph::Kind::membrane), 19u);  // 19.26 um at 1 um
  EXPECT_GT(p.count(sph::Kind::cytoplasm), 0u);
  for (std::size_t i = 0; i < p.size(); ++i) {
    if (p.kind[i] == sph::Kind::cytoplasm) {
      EXPECT_DOUBLE_EQ(p.rho0[i], 1.025e3 * 1.05);
      EXPECT_DOUBLE_EQ(p.mu[i], 1.2e-3 * 5.0);
    }
    if (p.kind[i] == sph::Kind::fluid) {
      EXPECT_DOUBLE_EQ(p.rho0[i], 1.025e3);
    }
  }
  EXPECT_NEAR(s.groups.viscosity_ratio, 5.0, 1e-12);
  EXPECT_NEAR(s.groups.density_ratio, 1.05, 1e-12);
  // Ca = mu U / E_s with U = F W^2 / (8 nu) = 96 (1e-5)^2 / (8 x 1.2e-6 / 1.025e3) m/s.
  const double u = 96.0 * 1e-10 / (8.0 * 1.2e-3 / 1.025e3);
  EXPECT_NEAR(s.channel_velocity, u, 1e-15);
  EXPECT_NEAR(s.groups.capillary_number, 1.2e-3 * u / 5e-6, 1e-12);
  EXPECT_NEAR(s.groups.confinement, 2.0 * s.membrane.rest_perimeter / (2.0 * M_PI) / 10e-6, 1e-12);
  EXPECT_NEAR(s.groups.reduced_area, 0.461, 0.01);
  EXPECT_NEAR(s.groups.perimeter_number, 3e-3 / 5e-6, 1e-9);  // the physiological set's kL / E_s
  EXPECT_NEAR(s.initial_centroid_x, 5e-6, 1e-12);
  EXPECT_NEAR(s.initial_centroid_y, 5e-6, 1e-9);  // 19 vertices: not quite symmetric about the axis
  EXPECT_EQ(s.membrane.laws.spring, sph::SpringLaw::worm_like_chain);
  EXPECT_TRUE(s.physics.body_force.per_unit_volume);
}

double total_momentum_x(const sph::Particles& p) {
  double m = 0.0;
  for (std::size_t i = 0; i < p.size(); ++i)
    if (p.kind[i] != sph::Kind::wall) m += p.m[i] * p.vx[i];
  return m;
}

TEST(CellScene, CellInFluidAtRestStaysWhereItIsAndKeepsItsShape) {
  for (const std::string set : {"thesis", "physiological"}) {
    CellScene s = make_cell_scene(CellSceneKind::parachute, set,
                                  quick_parachute({set + ".body_force=0", "membrane_check_interval=1"}));
    sph::Simulation simulation(std::move(s.fill.particles), s.physics, s.fill.domain, s.membrane);
    const CellDiagnostics start = diagnose_cell(simulation, s, NAN);
    simulation.advance_to(2e-4);  // thousands of steps, several viscous times of the cell
    const CellDiagnostics end = diagnose_cell(simulation, s, start.centroid_x);
    double max_speed = 0.0;
    for (std::size_t i = 0; i < simulation.particles().size(); ++i)
      max_speed = std::max(max_speed, std::hypot(simulation.particles().vx[i], simulation.particles().vy[i]));
    EXPECT_LT(max_speed, 1e-12) << set;  // the rest state is an equilibrium: no motion at all
    EXPECT_LT(std::abs(end.centroid_x - start.centroid_x), 1e-15) << set;
    EXPECT_LT(std::abs(end.centroid_y - start.centroid_y), 1e-15) << set;
    EXPECT_LT(std::abs(end.area_drift), 1e-12) << set;
    EXPECT_LT(std::abs(end.perimeter_drift), 1e-12) << set;
    EXPECT_EQ(end.leaked, 0u) << set;
  }
}

// max_k |l_k / l0_k - 1| over the membrane's edges.
double largest_edge_strain(const sph::Simulation& simulation) {
  const sph::Contour c = simulation.membrane_contour();
  double strain = 0.0;
  for (std::size_t k = 0; k < c.size(); ++k) {
    const std::size_t l = (k + 1) % c.size();
    const double length = std::hypot(c.x[l] - c.x[k], c.y[l] - c.y[k]);
    strain = std::max(strain, std::abs(length / simulation.membrane().rest_length[k] - 1.0));
  }
  return strain;
}

double membrane_energy(const sph::Simulation& simulation) {
  std::vector<std::uint32_t> ring;
  sph::ring_particles(simulation.particles(), simulation.membrane().size(), ring);
  return sph::membrane_energy(simulation.particles(), ring, simulation.membrane(), simulation.domain());
}

TEST(CellScene, StretchedCellRelaxesBack) {
  for (const std::string set : {"thesis", "physiological"}) {
    // A 14 um channel leaves room for the stretched cell (its tips 2.5 um from the walls).
    const ParameterSet p = quick_parachute({set + ".body_force=0", "channel_width=14e-6"});
    CellScene s = make_cell_scene(CellSceneKind::parachute, set, p);
    // The same scene with the membrane placed on the rest contour stretched along the cell's long
    // axis (y) and shrunk along x to keep its area: the fill follows the stretched contour, the
    // membrane's rest state stays the unstretched one. The thesis's membrane is 800 times stiffer:
    // 3% there drives the fluid at about 0.1 m/s (Mach 0.2) already, 15% would break the weakly
    // compressible fluid.
    const double stretch = set == "thesis" ? 1.03 : 1.15;
    const coupling::EvansFungShape shape;
    sph::Contour stretched = shape.contour(int(s.membrane.size()), 5e-6, 7e-6, 0.5 * M_PI);
    for (std::size_t k = 0; k < stretched.size(); ++k) {
      stretched.x[k] = 5e-6 + (stretched.x[k] - 5e-6) / stretch;
      stretched.y[k] = 7e-6 + (stretched.y[k] - 7e-6) * stretch;
    }
    const sph::ProfiledChannel walls = s.channel.profiled_channel();
    sph::ChannelParticles fill = sph::fill_profiled_channel(walls, p.real("spacing"), s.fill.wall_rows,
                                                            {s.plasma_density, s.plasma_viscosity});
    const double rho_c = s.plasma_density * p.real(set + ".density_ratio");
    const double mu_c = s.plasma_viscosity * p.real(set + ".viscosity_ratio");
    sph::add_cell(fill, walls, stretched,
                  {{rho_c, mu_c},
                   {0.5 * (s.plasma_density + rho_c), 0.5 * (s.plasma_viscosity + mu_c)},
                   p.real("repulsion_range") * p.real("spacing")});
    sph::set_masses_from_number_density(fill.particles, fill.domain, s.physics.kernel, s.physics.smoothing_length);
    s.fill = std::move(fill);
    sph::Simulation simulation(std::move(s.fill.particles), s.physics, s.fill.domain, s.membrane);
    const double momentum_scale = [&] {
      double m = 0.0;
      for (std::size_t i = 0; i < simulation.particles().size(); ++i) m += simulation.particles().m[i] * 1e-3;
      return m;  // the momentum of everything moving at 1 mm/s
    }();
    const CellDiagnostics start = diagnose_cell(simulation, s, NAN);
    ASSERT_GT(start.perimeter_drift, 0.4 * (stretch - 1.0)) << set;
    const double start_strain = largest_edge_strain(simulation), start_energy = membrane_energy(simulation);
    const double relaxation = set == "thesis" ? 2e-4 : 2e-3;  // about mu R / E_s (1 + lambda) or more
    simulation.advance_to(relaxation);
    const CellDiagnostics end = diagnose_cell(simulation, s, start.centroid_x);
    EXPECT_LT(std::abs(end.perimeter_drift), 0.1 * start.perimeter_drift) << set;
    // The membrane's elastic energy mostly released, and in the thesis's stiff membrane every edge
    // back at its rest length. (The physiological membrane's soft springs even out their strains
    // along the contour more slowly than its perimeter penalty restores the length; the shape
    // itself comes back only as fast as the bending stiffness brings it, mu R^3 / kb ~ 0.1 s: the
    // springs alone are content with any shape of the rest edge lengths.)
    const double end_energy = membrane_energy(simulation);
    EXPECT_LT(end_energy, 0.05 * start_energy) << set;
    if (set == "thesis") {
      EXPECT_LT(largest_edge_strain(simulation), 0.1 * start_strain);
    }
    EXPECT_LT(std::abs(end.centroid_x - start.centroid_x), 0.05e-6) << set;
    EXPECT_EQ(end.leaked, 0u) << set;
    // Walls take up momentum through the viscous term; the membrane itself adds none: the x
    // momentum stays far below that of the flow the test would have at 1 mm/s.
    EXPECT_LT(std::abs(total_momentum_x(simulation.particles())), 1e-3 * momentum_scale) << set;
  }
}

// The scene offers exactly the names the solver reads (one list each, from sph/), so that no name
// in a parameter file can pass the check and then fail in the solver, nor a solver's choice be
// missing from the file.
TEST(CellScene, OffersEveryPhysicsChoiceByTheSolversOwnNames) {
  const ParameterSet p = quick_parachute();
  const std::vector<std::pair<std::string, std::vector<std::string>>> expected = {
      {"kernel", sph::kernel_type_names()},
      {"wall_model", sph::wall_model_names()},
      {"density_form", sph::density_form_names()},
      {"viscosity_form", sph::viscosity_form_names()},
      {"interface_viscosity", sph::interface_viscosity_names()},
      {"equation_of_state", sph::equation_of_state_names()},
      {"viscous_integration", sph::viscous_integration_names()},
      {"riemann_dissipation", sph::riemann_dissipation_names()},
      {"thesis.spring_law", sph::spring_law_names()},
      {"physiological.spring_law", sph::spring_law_names()}};
  for (const auto& [name, names] : expected) {
    bool declared = false;
    for (const ParameterSet::Parameter& q : p.all())
      if (q.name == name) {
        declared = true;
        EXPECT_EQ(q.choices, names) << name;
      }
    EXPECT_TRUE(declared) << name;
  }
}

}  // namespace
