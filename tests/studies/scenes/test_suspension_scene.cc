// Many cells in a straight channel (studies/scenes/suspension_scene.h): the placement's cells,
// each a membrane and cytoplasm of its own; the suspension in flow keeps every cell whole (no
// leak, no overlap: the run-time checks) and every cell's area; a hematocrit the channel cannot
// hold is refused naming the parameter and the largest it can. Its diagnostics: in plug flow the
// discharge hematocrit is the tube's and the flow rate W U; the cell-free layer of cells of known
// edges, across the periodic seam too.
#include <gtest/gtest.h>

#include <cmath>
#include <string>
#include <vector>

#include "studies/harness/input_error.h"
#include "studies/scenes/suspension_scene.h"
#include "sph/simulation.h"

namespace {

using namespace studies;

ParameterSet quick_parameters() {
  ParameterSet p;
  declare_suspension_scene_parameters(p, true);
  use_implicit_viscosity_by_default(p);
  p.set("channel_length", "40e-6");
  return p;
}

TEST(SuspensionScene, EachPlacedCellIsAMembraneAndCytoplasmOfItsOwn) {
  const ParameterSet p = quick_parameters();
  const SuspensionScene s = make_suspension_scene("thesis", p);
  const std::size_t cells = s.placement.cells.size();
  ASSERT_EQ(s.membranes.size(), cells);
  EXPECT_NEAR(s.placement.hematocrit, 0.3, 0.5 * coupling::EvansFungShape().area() / (20e-6 * 40e-6));
  std::vector<int> membrane(cells, 0), cytoplasm(cells, 0);
  const sph::Particles& q = s.fill.particles;
  for (std::size_t i = 0; i < q.size(); ++i) {
    if (q.cell[i] < 0) continue;
    ASSERT_LT(std::size_t(q.cell[i]), cells);
    (q.kind[i] == sph::Kind::membrane ? membrane : cytoplasm)[q.cell[i]]++;
  }
  for (std::size_t c = 0; c < cells; ++c) {
    EXPECT_EQ(std::size_t(membrane[c]), s.membranes[c].size()) << "cell " << c;
    EXPECT_GT(cytoplasm[c], 0) << "cell " << c;
    EXPECT_NEAR(s.membranes[c].rest_area, coupling::EvansFungShape().area(), 1e-9 * s.membranes[c].rest_area);
  }
  // The plasma alone: plane Poiseuille flow at the set's driving, F W^2 / (8 nu).
  EXPECT_NEAR(s.plasma_velocity, 80.0 * 20e-6 * 20e-6 / (8.0 * 1e-6), 1e-15);
  EXPECT_NEAR(s.plasma_flow_rate, 2.0 / 3.0 * s.plasma_velocity * 20e-6, 1e-18);
}

TEST(SuspensionScene, TheCellsStayWholeAndKeepTheirAreasInFlow) {
  const ParameterSet p = quick_parameters();
  SuspensionScene s = make_suspension_scene("thesis", p);
  sph::Simulation simulation(std::move(s.fill.particles), s.physics, s.fill.domain, s.membranes);
  simulation.advance_to(2e-3);  // the leak and overlap checks run every 20 steps: InstabilityError
  for (std::size_t c = 0; c < simulation.cells(); ++c) {
    const double drift = simulation.membrane_contour(c).area() / s.membranes[c].rest_area - 1.0;
    EXPECT_LT(std::abs(drift), 5e-3) << "cell " << c;
  }
}

TEST(SuspensionScene, AHematocritTheChannelCannotHoldIsRefusedNamingIt) {
  ParameterSet p = quick_parameters();
  p.set("channel_width", "5e-6");
  p.set("hematocrit", "0.6");
  try {
    make_suspension_scene("thesis", p);
    FAIL() << "hematocrit 0.6 in a 5 um channel was accepted";
  } catch (const InputError& e) {
    const std::string m = e.what();
    EXPECT_NE(m.find("parameter 'hematocrit' = 0.6"), std::string::npos) << m;
    EXPECT_NE(m.find("allowed: hematocrit <= "), std::string::npos) << m;
  }
}

sph::Contour rectangle(double x0, double x1, double y0, double y1) {
  return {{x0, x1, x1, x0}, {y0, y0, y1, y1}};
}

TEST(SuspensionScene, TheCellFreeLayerIsTheMeanDistanceFromEachWallToTheCellsOuterEdge) {
  // Lines at x = 0.5, 1.5, ..., 19.5 um; a low cell over 2-6 um, a high one over 4-10 um: at 2.5
  // and 3.5 the low one alone, at 4.5 and 5.5 both, at 6.5 .. 9.5 the high one alone.
  const double um = 1e-6;
  const std::vector<sph::Contour> cells = {rectangle(2 * um, 6 * um, 1 * um, 3 * um),
                                           rectangle(4 * um, 10 * um, 5 * um, 8 * um)};
  const CellFreeLayer layer = cell_free_layer(cells, 0.0, 10 * um, 20 * um, 20);
  EXPECT_NEAR(layer.lower, (2 * 1 + 2 * 1 + 4 * 5) / 8.0 * um, 1e-12 * um);
  EXPECT_NEAR(layer.upper, (2 * 7 + 2 * 2 + 4 * 2) / 8.0 * um, 1e-12 * um);
  // A cell across the seam (unwrapped from 18 to 22 um) crosses the lines at 18.5, 19.5, 0.5, 1.5.
  const CellFreeLayer seam = cell_free_layer({rectangle(18 * um, 22 * um, 2 * um, 4 * um),
                                              rectangle(7 * um, 9 * um, 3 * um, 7 * um)},
                                             0.0, 10 * um, 20 * um, 20);
  EXPECT_NEAR(seam.lower, (4 * 2 + 2 * 3) / 6.0 * um, 1e-12 * um);
  EXPECT_NEAR(seam.upper, (4 * 6 + 2 * 3) / 6.0 * um, 1e-12 * um);
  EXPECT_TRUE(std::isnan(cell_free_layer({}, 0.0, 10 * um, 20 * um, 20).lower));
}

TEST(SuspensionScene, InPlugFlowTheDischargeHematocritIsTheTubesAndTheFlowRateWU) {
  const ParameterSet p = quick_parameters();
  SuspensionScene s = make_suspension_scene("thesis", p);
  const double u = 1e-3;
  for (std::size_t i = 0; i < s.fill.particles.size(); ++i)
    if (s.fill.particles.kind[i] != sph::Kind::wall) s.fill.particles.vx[i] = u;
  const sph::Simulation simulation(s.fill.particles, s.physics, s.fill.domain, s.membranes);
  const SuspensionDiagnostics d = diagnose_suspension(simulation, s);
  EXPECT_NEAR(d.flow_rate, 20e-6 * u, 1e-12 * 20e-6 * u);
  EXPECT_NEAR(d.relative_viscosity, s.plasma_flow_rate / (20e-6 * u), 1e-9 * d.relative_viscosity);
  EXPECT_NEAR(d.tube_hematocrit, s.placement.hematocrit, 1e-9 * s.placement.hematocrit);
  EXPECT_NEAR(d.tube_over_discharge(), 1.0, 1e-12);
  EXPECT_LT(d.max_area_drift, 1e-9) << "the cells start at their rest shapes";
  EXPECT_GT(d.cell_free_layer, 0.0);
  EXPECT_LT(d.cell_free_layer, 10e-6);
}

}  // namespace
