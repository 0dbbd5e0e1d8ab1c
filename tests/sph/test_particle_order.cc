// The particles' memory order (sph/particle_order.h): rows one spacing high, bottom to top, and
// along x within a row; every particle once, wherever it is.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <numeric>
#include <random>

#include "sph/particle_order.h"

namespace {

// A channel's lattice of `columns` x `rows` sites of spacing 1, at x = 1/2, 3/2, ... along the
// period and y = 0, 1, ... from the bottom row, jittered by up to `jitter`,
// listed in a shuffled order; site[k] is the row-major index of the site particle k sits on.
struct ShuffledLattice {
  std::vector<double> x, y;
  std::vector<int> site;
};

ShuffledLattice shuffled_lattice(int columns, int rows, double jitter, unsigned seed) {
  std::mt19937 random(seed);
  std::uniform_real_distribution<double> offset(-jitter, jitter);
  std::vector<int> sites(columns * rows);
  std::iota(sites.begin(), sites.end(), 0);
  std::shuffle(sites.begin(), sites.end(), random);
  ShuffledLattice l;
  for (int s : sites) {
    l.x.push_back(s % columns + 0.5 + offset(random));
    l.y.push_back(s / columns + offset(random));
    l.site.push_back(s);
  }
  return l;
}

sph::Domain channel_domain(int columns, int rows) {
  sph::Domain d;
  d.x_min = 0.0;
  d.period_x = columns;
  d.y_min = 0.0;  // the bottom row of particles
  d.y_max = rows - 1;
  return d;
}

TEST(RowOrder, PutsAJitteredLatticeInRowsAlongX) {
  // Jittered by up to 0.45 spacing, every particle stays in its site's bin: the order is the
  // lattice's row-major order, whatever order the particles came in.
  const int columns = 23, rows = 11;
  const ShuffledLattice l = shuffled_lattice(columns, rows, 0.45, 7);
  sph::RowOrder order(channel_domain(columns, rows), 1.0);
  const std::vector<std::uint32_t>& o = order.order(l.x, l.y);
  ASSERT_EQ(o.size(), l.x.size());
  for (std::size_t k = 0; k < o.size(); ++k) EXPECT_EQ(l.site[o[k]], static_cast<int>(k)) << "position " << k;
}

TEST(RowOrder, ListsEveryParticleOnceWhereverItIs) {
  // Beyond the walls, on the period's edges, at the same point, and not finite: each listed once.
  const int columns = 8, rows = 5;
  sph::Domain d = channel_domain(columns, rows);
  const double nan = std::numeric_limits<double>::quiet_NaN();
  std::vector<double> x = {0.0, 7.9999, 3.0, 3.0, 2.0, 1.0, nan, 5.0, 0.5};
  std::vector<double> y = {0.0, 4.0, 2.0, 2.0, -7.0, 40.0, 1.0, nan, 1.0};
  sph::RowOrder order(d, 1.0);
  std::vector<std::uint32_t> o = order.order(x, y);
  std::sort(o.begin(), o.end());
  for (std::size_t k = 0; k < o.size(); ++k) EXPECT_EQ(o[k], k);
  // The same again on a domain periodic in y, and after the particle count changed.
  d.periodic_y = true;
  d.y_max = rows;
  x.push_back(6.0);
  y.push_back(-0.6);
  sph::RowOrder periodic(d, 1.0);
  o = periodic.order(x, y);
  std::sort(o.begin(), o.end());
  ASSERT_EQ(o.size(), x.size());
  for (std::size_t k = 0; k < o.size(); ++k) EXPECT_EQ(o[k], k);
}

TEST(RowOrder, KeepsTheOrderAlongARowToThePeriodsEnd) {
  // Period 8 with sites at 0.5 .. 7.5: ordered by x over the whole row, the last bin up to the
  // period's end, and particles in the same bin in the order they came in.
  sph::RowOrder order(channel_domain(8, 1), 1.0);
  const std::vector<double> x = {7.6, 0.2, 3.0, 7.9999999, 7.1}, y(5, 0.0);
  const std::vector<std::uint32_t> o = order.order(x, y);
  EXPECT_EQ(o, (std::vector<std::uint32_t>{1, 2, 0, 3, 4}));
}

TEST(RowOrder, RefusesASpacingThatIsNotPositive) {
  const sph::Domain d = channel_domain(4, 4);
  EXPECT_THROW(sph::RowOrder(d, 0.0), std::invalid_argument);
  EXPECT_THROW(sph::RowOrder(d, -1.0), std::invalid_argument);
  EXPECT_THROW(sph::RowOrder(d, std::numeric_limits<double>::infinity()), std::invalid_argument);
}

}  // namespace
