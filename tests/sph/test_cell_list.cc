// The cell-linked list finds exactly the neighbours of the all-pairs search (thesis 3.8.2.1, the
// oracle) on random particles, across the periodic seam and near the walls.
#include <gtest/gtest.h>

#include <algorithm>
#include <random>

#include "sph/cell_list.h"

namespace {

struct Cloud {
  std::vector<double> x, y;
};

// Random particles in the domain, with a share of them crowded at the seam x = x_min and at the
// bounding rows y_min, y_max (where the walls are).
Cloud random_cloud(const sph::Domain& d, int n, unsigned seed) {
  std::mt19937 random(seed);
  std::uniform_real_distribution<double> ux(d.x_min, d.x_min + d.period_x), uy(d.y_min, d.y_max),
      near(0.0, 0.05);
  Cloud c;
  for (int i = 0; i < n; ++i) {
    double x = ux(random), y = uy(random);
    if (i % 4 == 1) x = d.wrap_x(d.x_min + (i % 8 == 1 ? near(random) : -near(random)));
    if (i % 4 == 2) y = (i % 8 == 2) ? d.y_min + near(random) : d.y_max - near(random);
    c.x.push_back(x);
    c.y.push_back(y);
  }
  return c;
}

void expect_same_as_all_pairs(const sph::Domain& domain, double radius, const Cloud& c) {
  sph::CellList cells(domain, radius);
  cells.build(c.x, c.y);
  std::size_t pairs = 0;
  for (std::size_t i = 0; i < c.x.size(); ++i) {
    std::vector<std::uint32_t> found;
    cells.for_each_neighbour(i, c.x, c.y, [&](std::uint32_t j, double, double, double) { found.push_back(j); });
    std::sort(found.begin(), found.end());
    ASSERT_EQ(found, sph::all_pairs_neighbours(i, domain, radius, c.x, c.y)) << "particle " << i;
    pairs += found.size();
  }
  EXPECT_GT(pairs, c.x.size());  // the test is not vacuous
}

TEST(CellList, EqualsAllPairsSearchInAPeriodicChannel) {
  sph::Domain domain{0.0, 1.0, -0.2, 0.7, false};
  expect_same_as_all_pairs(domain, 0.13, random_cloud(domain, 1500, 1));
}

TEST(CellList, EqualsAllPairsSearchWithTheSmallestAllowedPeriod) {
  // Two or three cells across the period: the stencil must not visit a cell twice.
  for (double period : {0.26, 0.3, 0.45}) {
    sph::Domain domain{-0.1, period, 0.0, 1.0, false};
    expect_same_as_all_pairs(domain, 0.13, random_cloud(domain, 600, 2));
  }
}

TEST(CellList, EqualsAllPairsSearchInADoublyPeriodicBox) {
  sph::Domain domain{0.0, 1.0, 0.0, 0.8, true};
  expect_same_as_all_pairs(domain, 0.1, random_cloud(domain, 1500, 3));
}

TEST(CellList, RefusesAPeriodShorterThanTwoSupports) {
  sph::Domain domain{0.0, 0.25, 0.0, 1.0, false};
  EXPECT_THROW(sph::CellList(domain, 0.13), std::invalid_argument);
  sph::Domain short_y{0.0, 1.0, 0.0, 0.2, true};
  EXPECT_THROW(sph::CellList(short_y, 0.13), std::invalid_argument);
}

TEST(Domain, WrapsAndTakesTheMinimumImage) {
  sph::Domain d{0.0, 2.0, 0.0, 1.0, false};
  EXPECT_DOUBLE_EQ(d.wrap_x(2.5), 0.5);
  EXPECT_DOUBLE_EQ(d.wrap_x(-0.5), 1.5);
  EXPECT_DOUBLE_EQ(d.wrap_x(-4.25), 1.75);
  EXPECT_LT(d.wrap_x(-1e-18), 2.0);
  EXPECT_NEAR(d.minimum_image_dx(1.9), -0.1, 1e-15);
  EXPECT_NEAR(d.minimum_image_dx(-1.9), 0.1, 1e-15);
  EXPECT_EQ(d.minimum_image_dx(0.7), 0.7);
  EXPECT_DOUBLE_EQ(d.minimum_image_dy(0.9), 0.9);  // y is not periodic here
}

}  // namespace
