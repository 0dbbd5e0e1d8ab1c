// Particle fills: walls of any shape give, for straight walls, exactly the straight-channel fill;
// in a contraction every wall particle knows its depth behind the wall curve and the unit normal
// to it, within the rows asked for; a cell's membrane particles replace the fluid next to them,
// the fluid inside becomes cytoplasm, a cell too close to a wall is refused; the Hu & Adams masses
// start every phase at its rest density; the fill's domain knows the wall lines.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <tuple>

#include "sph/channel_fill.h"
#include "sph/kernels.h"
#include "sph/simulation.h"

namespace {

sph::ProfiledChannel straight_profile(double lower, double upper, double period) {
  return {period, {0.0, period}, {lower, lower}, {upper, upper}};
}

// The contraction of docs/physics.md section 3 (um): 15 wide, tapers over [5, 15] and [35, 45] to 5.
sph::ProfiledChannel contraction() {
  const double u = 1e-6;
  sph::ProfiledChannel c;
  c.period = 50 * u;
  c.knot_x = {0, 5 * u, 15 * u, 35 * u, 45 * u, 50 * u};
  for (double w : {15.0, 15.0, 5.0, 5.0, 15.0, 15.0}) {
    c.lower_y.push_back(-0.5 * w * u);
    c.upper_y.push_back(0.5 * w * u);
  }
  return c;
}

using Row = std::tuple<int, long, long, long, long, long>;
std::vector<Row> rows(const sph::Particles& p) {
  auto q = [](double v) { return std::lround(v * 1e12); };  // to the picometre
  std::vector<Row> r;
  for (std::size_t i = 0; i < p.size(); ++i)
    r.emplace_back(int(p.kind[i]), q(p.x[i]), q(p.y[i]), q(p.wall_nx[i] * 1e-6), q(p.wall_ny[i] * 1e-6),
                   q(p.wall_depth[i]));
  std::sort(r.begin(), r.end());
  return r;
}

TEST(ProfiledChannelFill, StraightWallsGiveTheStraightChannelFill) {
  const sph::FluidProperties fluid{1e3, 1e-3};
  const sph::ChannelParticles a = sph::fill_straight_channel({40e-6, 0.0, 10e-6, 0.0, 0.0}, 20, 3, fluid);
  const sph::ChannelParticles b = sph::fill_profiled_channel(straight_profile(0.0, 10e-6, 40e-6), 0.5e-6, 3, fluid);
  EXPECT_EQ(a.particles.size(), b.particles.size());
  EXPECT_EQ(rows(a.particles), rows(b.particles));
  EXPECT_EQ(b.particles_across, 20);
  EXPECT_DOUBLE_EQ(a.domain.y_min, b.domain.y_min);
  EXPECT_DOUBLE_EQ(a.domain.y_max, b.domain.y_max);
}

TEST(ProfiledChannelFill, ContractionWallParticlesKnowTheirDepthAndNormal) {
  const sph::ProfiledChannel c = contraction();
  const double dx = 0.5e-6;
  const sph::ChannelParticles fill = sph::fill_profiled_channel(c, dx, 3, {1e3, 1e-3});
  const sph::Particles& p = fill.particles;
  std::size_t fluid = 0, walls = 0;
  for (std::size_t i = 0; i < p.size(); ++i) {
    if (p.kind[i] == sph::Kind::fluid) {
      ++fluid;
      EXPECT_GT(p.y[i], c.lower(p.x[i]));
      EXPECT_LT(p.y[i], c.upper(p.x[i]));
      continue;
    }
    ++walls;
    EXPECT_NEAR(std::hypot(p.wall_nx[i], p.wall_ny[i]), 1.0, 1e-12);
    EXPECT_GE(p.wall_depth[i], 0.0);
    EXPECT_LT(p.wall_depth[i], 3 * dx);
    // Stepping the depth along the normal lands on the wall curve.
    const double x = p.x[i] + p.wall_depth[i] * p.wall_nx[i], y = p.y[i] + p.wall_depth[i] * p.wall_ny[i];
    const double wall_y = p.wall_ny[i] > 0.0 ? c.lower(x) : c.upper(x);
    EXPECT_NEAR(y, wall_y, 1e-12) << "wall particle at (" << p.x[i] << ", " << p.y[i] << ")";
  }
  // Fluid area / dx^2 = (2 x 5 x 15 + 2 x 10 x 10 + 20 x 5) um^2 / 0.25 um^2 = 1800 (the tapers
  // cut the lattice symmetrically); with 3 wall rows about the thesis' 2406 particles in all.
  EXPECT_EQ(fluid, 1800u);
  EXPECT_NEAR(double(p.size()), 2406.0, 60.0);
  EXPECT_GT(walls, 2u * 3u * 100u);
}

TEST(ProfiledChannelFill, TheDomainKnowsTheWallLinesItsFluidLiesBetween) {
  const sph::ProfiledChannel c = contraction();
  const double dx = 0.5e-6, u = 1e-6;
  const sph::Domain domain = sph::fill_profiled_channel(c, dx, 3, {1e3, 1e-3}).domain;
  ASSERT_TRUE(domain.has_wall_lines());
  // In the throat (walls at -+2.5 um), on the taper (the lower wall at -5 um at x = 10 um) and
  // across the period's end (x = 52 um is x = 2 um of the wide end), the distance to the wall line
  // along its normal.
  EXPECT_NEAR(domain.walls.behind_wall(25 * u, -2.75 * u), 0.25 * u, 1e-15);
  EXPECT_NEAR(domain.walls.behind_wall(25 * u, 2.6 * u), 0.1 * u, 1e-15);
  // On the taper (slope 1/2) along its normal: 1 um above the wall vertically, 1 / sqrt(1.25) um.
  EXPECT_NEAR(domain.walls.behind_wall(10 * u, -4.0 * u), -1.0 * u / std::sqrt(1.25), 1e-15);
  EXPECT_NEAR(domain.walls.behind_wall(52 * u, 7.0 * u), -0.5 * u, 1e-15);
  EXPECT_LE(domain.walls.behind_wall(25 * u, 0.0), -2.5 * u + 1e-15);
  // A straight channel's fill gives its two wall lines.
  const sph::Domain straight = sph::fill_straight_channel({40e-6, 1e-6, 11e-6, 0.0, 0.0}, 20, 3, {1e3, 1e-3}).domain;
  ASSERT_TRUE(straight.has_wall_lines());
  EXPECT_NEAR(straight.walls.behind_wall(3 * u, 0.5 * u), 0.5 * u, 1e-15);
  EXPECT_NEAR(straight.walls.behind_wall(3 * u, 11.2 * u), 0.2 * u, 1e-15);
  EXPECT_NEAR(straight.walls.behind_wall(3 * u, 6 * u), -5 * u, 1e-15);
}

TEST(ProfiledChannelFill, ImpossibleChannelsAreRefused) {
  const sph::FluidProperties fluid{1e3, 1e-3};
  EXPECT_THROW(sph::fill_profiled_channel(straight_profile(0.0, 0.0, 40e-6), 0.5e-6, 3, fluid), std::invalid_argument);
  EXPECT_THROW(sph::fill_profiled_channel(straight_profile(0.0, 1e-5, 40e-6), 0.0, 3, fluid), std::invalid_argument);
  sph::ProfiledChannel not_periodic = straight_profile(0.0, 1e-5, 40e-6);
  not_periodic.lower_y.back() = 1e-6;
  EXPECT_THROW(sph::fill_profiled_channel(not_periodic, 0.5e-6, 3, fluid), std::invalid_argument);
}

sph::Contour circle(double r, int n, double cx, double cy) {
  sph::Contour c;
  for (int k = 0; k < n; ++k) {
    c.x.push_back(cx + r * std::cos(2.0 * M_PI * k / n));
    c.y.push_back(cy + r * std::sin(2.0 * M_PI * k / n));
  }
  return c;
}

TEST(CellFill, MembraneReplacesTheFluidNextToItAndEnclosesTheCytoplasm) {
  const double dx = 0.5e-6;
  const sph::ProfiledChannel channel = straight_profile(0.0, 10e-6, 40e-6);
  sph::ChannelParticles fill = sph::fill_profiled_channel(channel, dx, 3, {1e3, 1e-3});
  const std::size_t before = fill.particles.count(sph::Kind::fluid);
  const sph::Contour ring = circle(2e-6, 25, 0.5e-6, 5e-6);  // across the periodic seam
  sph::add_cell(fill, channel, ring, {{1.5e3, 5e-3}, {1.25e3, 3e-3}});
  const sph::Particles& p = fill.particles;
  EXPECT_EQ(p.count(sph::Kind::membrane), 25u);
  const std::size_t cytoplasm = p.count(sph::Kind::cytoplasm), plasma = p.count(sph::Kind::fluid);
  // Lattice points (+-0.25 +- 0.5 i, +-0.25 +- 0.5 j) um about the centre: 32 lie within 1.75 um
  // (cytoplasm), 28 between 1.75 and 2.25 um (within half a spacing of the membrane: removed).
  EXPECT_EQ(cytoplasm, 32u);
  EXPECT_EQ(before - plasma - cytoplasm, 28u);
  for (std::size_t i = 0; i < p.size(); ++i) {
    if (p.kind[i] == sph::Kind::cytoplasm) {
      EXPECT_DOUBLE_EQ(p.rho0[i], 1.5e3);
      EXPECT_DOUBLE_EQ(p.mu[i], 5e-3);
    }
    if (p.kind[i] == sph::Kind::membrane) {
      EXPECT_EQ(p.ring[i], std::int32_t(i - (p.size() - 25)));
    }
    EXPECT_EQ(p.id[i], std::int64_t(i));
  }
  sph::Particles copy = p;
  sph::Domain domain = fill.domain;
  const sph::Contour c = sph::Simulation(copy, [] {
                           sph::Physics physics;
                           physics.smoothing_length = 0.5e-6;
                           physics.sound_speed = 1.0;
                           physics.reference_density = 1e3;
                           return physics;
                         }(), domain, sph::make_membrane(ring, {})).membrane_contour();
  EXPECT_NEAR(c.area(), ring.area(), 1e-24);
  EXPECT_EQ(sph::leaked_particles(p, c, domain).count, 0u);
}

TEST(CellFill, CellTooCloseToAWallIsRefused) {
  const sph::ProfiledChannel channel = straight_profile(0.0, 10e-6, 40e-6);
  sph::ChannelParticles fill = sph::fill_profiled_channel(channel, 0.5e-6, 3, {1e3, 1e-3});
  try {
    sph::add_cell(fill, channel, circle(4.8e-6, 60, 20e-6, 5e-6), {{1e3, 1e-3}, {1e3, 1e-3}});
    FAIL() << "a cell 0.2 um from the walls was accepted";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("overlaps a wall"), std::string::npos) << e.what();
  }
}

TEST(CellFill, HuAdamsMassesStartEveryPhaseAtItsRestDensity) {
  const sph::ProfiledChannel channel = straight_profile(0.0, 10e-6, 40e-6);
  sph::ChannelParticles fill = sph::fill_profiled_channel(channel, 0.5e-6, 3, {1e3, 1e-3});
  sph::add_cell(fill, channel, circle(2e-6, 25, 20e-6, 5e-6), {{1.5e3, 5e-3}, {1.25e3, 3e-3}});
  sph::set_masses_from_number_density(fill.particles, fill.domain, sph::KernelType::quintic_spline, 0.5e-6);
  const sph::Particles& p = fill.particles;
  const sph::QuinticSpline w(0.5e-6);
  for (std::size_t i = 0; i < p.size(); i += 7) {
    if (p.kind[i] == sph::Kind::wall) continue;
    double sigma = w.value(0.0);
    for (std::size_t j = 0; j < p.size(); ++j) {
      if (j == i) continue;
      const double dx = std::remainder(p.x[i] - p.x[j], 40e-6), dy = p.y[i] - p.y[j];
      sigma += w.value(std::hypot(dx, dy));
    }
    EXPECT_NEAR(p.m[i] * sigma / p.rho0[i], 1.0, 1e-12);
  }
}

}  // namespace
