// Many cells in a straight channel (studies/scenes/suspension_scene.h): the placement's cells,
// each a membrane and cytoplasm of its own; the suspension in flow keeps every cell whole (no
// leak, no overlap: the run-time checks) and every cell's area; a hematocrit the channel cannot
// hold is refused naming the parameter and the largest it can.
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

}  // namespace
