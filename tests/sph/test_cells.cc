// Several cells in one channel (sph/channel_fill.h, sph/simulation.h): each added cell is the next
// cell index with its own ring and cytoplasm, an overlapping cell is refused; two identical cells
// half a period apart move as one cell does in a channel of half the period (the bookkeeping of
// rings, membranes and forces per cell), their membranes repel each other's particles even at
// ring positions that would be neighbours on one ring, any two particles closer than the
// repulsion's range repel (fluid and walls too; two fluid particles within half of it), a cell's
// particle inside another cell is a leak that names the overlap, and the momentum pass in SIMD
// lanes gives the scalar loop's forces to round-off.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

#include "sph/channel_fill.h"
#include "sph/lanes.h"
#include "sph/membrane.h"
#include "sph/simulation.h"

namespace {

constexpr double dx = 0.5e-6, width = 10e-6;

sph::ProfiledChannel straight(double period) {
  sph::ProfiledChannel c;
  c.period = period;
  c.knot_x = {0.0, period};
  c.lower_y = {0.0, 0.0};
  c.upper_y = {width, width};
  return c;
}

sph::Contour ellipse(double a, double b, int n, double cx, double cy) {
  sph::Contour c;
  for (int k = 0; k < n; ++k) {
    c.x.push_back(cx + a * std::cos(2.0 * M_PI * k / n));
    c.y.push_back(cy + b * std::sin(2.0 * M_PI * k / n));
  }
  return c;
}

const sph::CellPhases phases{{1e3, 5e-3}, {1e3, 1e-3}, 0.7 * dx};

sph::Physics physics() {
  sph::Physics ph;
  ph.smoothing_length = dx;
  ph.sound_speed = 1.0;
  ph.reference_density = 1e3;
  ph.density = sph::DensityForm::number_density;
  ph.wall_model = sph::WallModel::adami;
  ph.equation_of_state = sph::EquationOfState::relative;
  ph.body_force.x = 80.0;
  ph.membrane_check_interval = 1;
  return ph;
}

// The membrane laws of every cell: springs, bending and area, with the rest shape an ellipse of
// the circle's area that the cells, started as circles, move towards.
sph::MembraneLaws laws() {
  sph::MembraneLaws l;
  l.spring_constant = 8e2;
  l.bending_modulus = 2e-19;
  l.area_modulus = 2e4;
  l.repulsion_strength = 0.01 * 1e3 * 1.0 * dx * dx;
  l.repulsion_range = 0.7 * dx;
  return l;
}

constexpr int ring_size = 36;
const sph::Contour rest = ellipse(2.2e-6, 4e-12 / 2.2e-6, ring_size, 0.0, 0.0);

// A channel of `period` with cells started as circles centred at each of `centres_x` (y mid-channel).
sph::Simulation cells_at(double period, const std::vector<double>& centres_x) {
  const sph::ProfiledChannel channel = straight(period);
  sph::ChannelParticles fill = sph::fill_profiled_channel(channel, dx, 3, {1e3, 1e-3});
  std::vector<sph::Membrane> membranes;
  for (double x : centres_x) {
    sph::add_cell(fill, channel, ellipse(2e-6, 2e-6, ring_size, x, 5e-6), phases);
    membranes.push_back(sph::make_membrane(rest, laws()));
  }
  sph::set_masses_from_number_density(fill.particles, fill.domain, sph::KernelType::quintic_spline, dx);
  return sph::Simulation(fill.particles, physics(), fill.domain, membranes);
}

double largest_distance(const sph::Contour& a, const sph::Contour& b, double shift_x) {
  double d = 0.0;
  for (std::size_t k = 0; k < a.size(); ++k) d = std::max(d, std::hypot(b.x[k] - a.x[k] - shift_x, b.y[k] - a.y[k]));
  return d;
}

TEST(Cells, EachAddedCellIsTheNextIndexWithItsOwnRingAndCytoplasm) {
  const sph::ProfiledChannel channel = straight(20e-6);
  sph::ChannelParticles fill = sph::fill_profiled_channel(channel, dx, 3, {1e3, 1e-3});
  sph::add_cell(fill, channel, ellipse(2e-6, 2e-6, 25, 5.25e-6, 5e-6), phases);
  sph::add_cell(fill, channel, ellipse(2e-6, 2e-6, 25, 15.25e-6, 5e-6), phases);
  const sph::Particles& p = fill.particles;
  std::vector<int> membrane(2, 0), cytoplasm(2, 0), rings(2, 0);
  for (std::size_t i = 0; i < p.size(); ++i) {
    if (p.kind[i] == sph::Kind::fluid || p.kind[i] == sph::Kind::wall) {
      EXPECT_EQ(p.cell[i], -1);
      continue;
    }
    ASSERT_TRUE(p.cell[i] == 0 || p.cell[i] == 1) << p.cell[i];
    const double centre = p.cell[i] == 0 ? 5.25e-6 : 15.25e-6;
    EXPECT_LT(std::hypot(p.x[i] - centre, p.y[i] - 5e-6), 2e-6 + 1e-12) << "a particle of cell " << p.cell[i];
    if (p.kind[i] == sph::Kind::membrane) {
      ++membrane[p.cell[i]];
      rings[p.cell[i]] += p.ring[i];
    } else {
      ++cytoplasm[p.cell[i]];
    }
  }
  for (int c = 0; c < 2; ++c) {
    EXPECT_EQ(membrane[c], 25);
    EXPECT_EQ(rings[c], 24 * 25 / 2) << "ring positions 0 .. 24 of cell " << c;
  }
  EXPECT_EQ(cytoplasm[0], cytoplasm[1]);
  EXPECT_GT(cytoplasm[0], 0);
}

TEST(Cells, ACellOverlappingOrTooCloseToAnotherIsRefused) {
  const sph::ProfiledChannel channel = straight(20e-6);
  for (double x : {7.25e-6, 9.4e-6}) {  // overlapping; membranes 0.15 um apart, inside the clearance
    sph::ChannelParticles fill = sph::fill_profiled_channel(channel, dx, 3, {1e3, 1e-3});
    sph::add_cell(fill, channel, ellipse(2e-6, 2e-6, 25, 5.25e-6, 5e-6), phases);
    try {
      sph::add_cell(fill, channel, ellipse(2e-6, 2e-6, 25, x, 5e-6), phases);
      FAIL() << "a cell at x = " << x << " m was accepted beside the cell at 5.25 um";
    } catch (const std::invalid_argument& e) {
      EXPECT_NE(std::string(e.what()).find("overlaps cell 0"), std::string::npos) << e.what();
    }
  }
}

TEST(Cells, TwoCellsHalfAPeriodApartMoveAsOneCellInHalfThePeriod) {
  sph::Simulation one = cells_at(10e-6, {5.25e-6});
  sph::Simulation two = cells_at(20e-6, {5.25e-6, 15.25e-6});
  ASSERT_EQ(two.cells(), 2u);
  const sph::Contour start = one.membrane_contour();
  const double t_end = 2e-6;
  one.advance_to(t_end);
  two.advance_to(t_end);
  ASSERT_EQ(one.steps(), two.steps());
  const sph::Contour c = one.membrane_contour(), c0 = two.membrane_contour(0), c1 = two.membrane_contour(1);
  const double moved = largest_distance(start, c, 0.0);
  EXPECT_GT(moved, 1e-3 * dx) << "the circles moved towards their elliptic rest shape";
  // The same periodic system: equal to round-off, each cell by its own ring. Rounding a 10 um
  // coordinate is 2e-21 m; some hundred steps of it stay far below 1e-10 of a spacing (5e-17 m).
  EXPECT_LT(largest_distance(c, c0, 0.0), 1e-10 * dx);
  EXPECT_LT(largest_distance(c, c1, 10e-6), 1e-10 * dx);
}

TEST(Cells, TheMomentumPassInSimdLanesGivesTheScalarPairsForcesToRoundOff) {
  // The pair loop takes the list eight entries at a time where the build has the registers for it
  // (sph/lanes.h) and one entry at a time where a pair holds more (XSPH among it). At an XSPH
  // factor of 1e-300 the correction, some 1e-303 m/s, is below the last bit of every velocity it is
  // added to, so the two loops compute the same forces summed in another order: the cell's
  // plasma, cytoplasm, membrane and walls, the explicit viscous force and the implicit one.
  if (!sph::core_pair_loops_in_lanes()) GTEST_SKIP() << "this build's pair loops are scalar: nothing to compare";
  for (sph::ViscousIntegration integration :
       {sph::ViscousIntegration::explicit_step, sph::ViscousIntegration::crank_nicolson}) {
    auto scene = [&](double xsph) {
      const sph::ProfiledChannel channel = straight(10e-6);
      sph::ChannelParticles fill = sph::fill_profiled_channel(channel, dx, 3, {1e3, 1e-3});
      sph::add_cell(fill, channel, ellipse(2e-6, 2e-6, ring_size, 5.25e-6, 5e-6), phases);
      sph::set_masses_from_number_density(fill.particles, fill.domain, sph::KernelType::quintic_spline, dx);
      sph::Physics ph = physics();
      ph.viscous_integration = integration;
      ph.implicit_viscosity_tolerance = 1e-13;
      ph.xsph_epsilon = xsph;
      sph::Simulation s(fill.particles, ph, fill.domain, sph::make_membrane(rest, laws()));
      s.advance_to(2e-7);
      return s;
    };
    const sph::Simulation lanes = scene(0.0), scalar = scene(1e-300);
    ASSERT_EQ(lanes.steps(), scalar.steps());
    const sph::Particles &a = lanes.particles(), &b = scalar.particles();
    double largest_a = 0.0, largest_v = 0.0, difference_a = 0.0, difference_v = 0.0;
    for (std::size_t i = 0; i < a.size(); ++i) {
      ASSERT_EQ(a.id[i], b.id[i]);
      largest_a = std::max(largest_a, std::hypot(a.ax[i], a.ay[i]));
      largest_v = std::max(largest_v, std::hypot(a.vx[i], a.vy[i]));
      difference_a = std::max(difference_a, std::hypot(a.ax[i] - b.ax[i], a.ay[i] - b.ay[i]));
      difference_v = std::max(difference_v, std::hypot(a.vx[i] - b.vx[i], a.vy[i] - b.vy[i]));
    }
    EXPECT_GT(largest_v, 0.0);
    EXPECT_LT(difference_a, 1e-10 * largest_a) << sph::to_string(integration);
    EXPECT_LT(difference_v, 1e-10 * largest_v) << sph::to_string(integration);
  }
}

TEST(Cells, MembranesOfTwoCellsRepelAtRingPositionsThatWouldBeNeighboursOnOneRing) {
  // Two triangles (cells 0 and 1), ring position 0 of cell 0 and ring position 1 of cell 1 at
  // 0.2 um, every other pair farther than the repulsion's range: the difference the repulsion
  // makes to that particle's acceleration is D [(r0/r)^12 - (r0/r)^4] x_ij / r^2 / m_i.
  const sph::Domain domain{0.0, 40e-6, -20e-6, 20e-6, true};
  auto triangles = [&](double strength) {
    sph::Particles p;
    const double xs[2][3] = {{10e-6, 7e-6, 7e-6}, {13e-6, 10.2e-6, 13e-6}};
    const double ys[2][3] = {{0.0, 3e-6, -3e-6}, {3e-6, 0.0, -3e-6}};
    std::vector<sph::Membrane> membranes;
    for (int c = 0; c < 2; ++c) {
      sph::Contour contour;
      for (int k = 0; k < 3; ++k) {
        const std::size_t i = p.add(sph::Kind::membrane, xs[c][k], ys[c][k], 1e-10, 1e3, 1e-3);
        p.ring[i] = k;
        p.cell[i] = c;
        contour.x.push_back(xs[c][k]);
        contour.y.push_back(ys[c][k]);
      }
      sph::MembraneLaws l;
      l.spring = sph::SpringLaw::none;
      l.repulsion_strength = strength;
      l.repulsion_range = 0.35e-6;
      membranes.push_back(sph::make_membrane(contour, l));
    }
    sph::Physics ph = physics();
    ph.body_force.x = 0.0;
    return sph::Simulation(p, ph, domain, membranes);
  };
  const double strength = 1e-14;
  const sph::Simulation with = triangles(strength), without = triangles(0.0);
  std::size_t i = 0;  // cell 0, ring position 0: the first particle added (id 0)
  while (with.particles().id[i] != 0) ++i;
  ASSERT_EQ(with.particles().cell[i], 0);
  ASSERT_EQ(with.particles().ring[i], 0);
  const double r = 0.2e-6, s4 = std::pow(0.35e-6 / r, 4);
  const double expected = strength * (s4 * s4 * s4 - s4) / (r * r) * (-r) / 1e-10;  // x_ij = -0.2 um
  const double difference = with.particles().ax[i] - without.particles().ax[i];
  EXPECT_NEAR(difference, expected, 1e-9 * std::abs(expected));
  EXPECT_LT(difference, 0.0) << "pushed away from cell 1";
}

TEST(Cells, WithACellAnyTwoParticlesCloserThanTheRangeRepelFluidAndWallsAlike) {
  // A triangle cell far away; two plasma particles 0.1 um apart (within half the range, that of
  // two fluid particles), and a plasma particle 0.2 um above a wall particle, every other pair
  // farther than the range: the difference the repulsion makes to their accelerations is
  // D [(R/r)^12 - (R/r)^4] x_ij / r^2 / m_i, R = r0 / 2 and r0.
  const sph::Domain domain{0.0, 40e-6, -20e-6, 20e-6, true};
  const double r = 0.2e-6, rf = 0.1e-6, r0 = 0.35e-6, m = 1e-10;
  auto scene = [&](double strength) {
    sph::Particles p;
    sph::Contour contour;
    const double xs[3] = {30e-6, 27e-6, 27e-6}, ys[3] = {0.0, 3e-6, -3e-6};
    for (int k = 0; k < 3; ++k) {
      const std::size_t i = p.add(sph::Kind::membrane, xs[k], ys[k], m, 1e3, 1e-3);
      p.ring[i] = k;
      p.cell[i] = 0;
      contour.x.push_back(xs[k]);
      contour.y.push_back(ys[k]);
    }
    p.add(sph::Kind::fluid, 5e-6, 0.0, m, 1e3, 1e-3);      // id 3
    p.add(sph::Kind::fluid, 5e-6 + rf, 0.0, m, 1e3, 1e-3);  // id 4
    p.add(sph::Kind::wall, 15e-6, 0.0, m, 1e3, 1e-3);      // id 5
    p.add(sph::Kind::fluid, 15e-6, r, m, 1e3, 1e-3);       // id 6
    for (std::size_t i = 0; i < p.size(); ++i) p.id[i] = static_cast<std::int64_t>(i);
    sph::MembraneLaws l;
    l.spring = sph::SpringLaw::none;
    l.repulsion_strength = strength;
    l.repulsion_range = r0;
    sph::Physics ph = physics();
    ph.body_force.x = 0.0;
    return sph::Simulation(p, ph, domain, sph::make_membrane(contour, l));
  };
  const double strength = 1e-14;
  const sph::Simulation with = scene(strength), without = scene(0.0);
  auto index = [&](std::int64_t id) {
    std::size_t i = 0;
    while (with.particles().id[i] != id) ++i;
    return i;
  };
  auto law = [&](double range, double d) {
    const double s4 = std::pow(range / d, 4);
    return strength * (s4 * s4 * s4 - s4) / (d * d) * d / m;
  };
  const double push = law(r0, r), fluid_push = law(0.5 * r0, rf);
  const sph::Particles &a = with.particles(), &b = without.particles();
  EXPECT_NEAR(a.ax[index(3)] - b.ax[index(3)], -fluid_push, 1e-9 * fluid_push) << "pushed from its fluid neighbour";
  EXPECT_NEAR(a.ax[index(4)] - b.ax[index(4)], fluid_push, 1e-9 * fluid_push);
  EXPECT_NEAR(a.ay[index(6)] - b.ay[index(6)], push, 1e-9 * push) << "pushed away from the wall";
}

TEST(Cells, ACellsParticleInsideAnotherCellIsALeakThatNamesTheOverlap) {
  sph::Simulation two = cells_at(20e-6, {5.25e-6, 15.25e-6});
  sph::Particles p = two.particles();
  // A cytoplasm particle of cell 1 and one of cell 0 trade places.
  std::size_t a = 0, b = 0;
  while (!(p.kind[a] == sph::Kind::cytoplasm && p.cell[a] == 0)) ++a;
  while (!(p.kind[b] == sph::Kind::cytoplasm && p.cell[b] == 1)) ++b;
  std::swap(p.x[a], p.x[b]);
  std::swap(p.y[a], p.y[b]);
  const sph::LeakCount leaks = sph::leaked_particles(p, two.membrane_contour(0), two.domain(), 0);
  EXPECT_EQ(leaks.count, 2u);
  EXPECT_EQ(leaks.of_other_cells, 1u);
  EXPECT_EQ(sph::leaked_particles(p, two.membrane_contour(1), two.domain(), 1).count, 2u);
  EXPECT_EQ(sph::leaked_particles(two.particles(), two.membrane_contour(0), two.domain(), 0).count, 0u);
  EXPECT_EQ(sph::leaked_particles(two.particles(), two.membrane_contour(1), two.domain(), 1).count, 0u);

  std::vector<sph::Membrane> membranes = {two.membrane(0), two.membrane(1)};
  sph::Simulation swapped(p, two.physics(), two.domain(), membranes);
  try {
    swapped.advance_to(1e-8);
    FAIL() << "the swapped cytoplasm was not found";
  } catch (const sph::InstabilityError& e) {
    const std::string m = e.what();
    EXPECT_NE(m.find("2 particle(s) leaked through the membrane of cell 0 (1 of other cells: the cells overlap)"),
              std::string::npos)
        << m;
  }
}

}  // namespace
