// The Verlet neighbour list gives the same neighbours as the all-pairs search as long as the
// particles have not moved apart by the skin (a translation of any length keeps it valid), and
// asks for a rebuild as soon as they have.
#include <gtest/gtest.h>

#include <algorithm>
#include <random>

#include "sph/neighbour_list.h"

namespace {

// n particles uniformly at random in the unit square.
void random_positions(std::size_t n, std::mt19937& random, std::vector<double>& x, std::vector<double>& y) {
  std::uniform_real_distribution<double> u(0.0, 1.0);
  x.resize(n);
  y.resize(n);
  for (std::size_t i = 0; i < n; ++i) {
    x[i] = u(random);
    y[i] = u(random);
  }
}

// Every particle's neighbours from the list equal the all-pairs search's at these positions.
void expect_all_pairs_neighbours(const sph::NeighbourList& list, const sph::Domain& domain, double radius,
                                 const std::vector<double>& x, const std::vector<double>& y) {
  for (std::size_t i = 0; i < x.size(); ++i) {
    std::vector<std::uint32_t> found;
    list.for_each_neighbour(i, x, y, [&](std::uint32_t j, double, double, double) { found.push_back(j); });
    std::sort(found.begin(), found.end());
    ASSERT_EQ(found, sph::all_pairs_neighbours(i, domain, radius, x, y)) << "particle " << i;
  }
}

TEST(NeighbourList, EqualsAllPairsSearchUntilARebuildIsDue) {
  const sph::Domain domain{0.0, 1.0, 0.0, 1.0, false};
  const double radius = 0.1, skin = 0.02;
  std::mt19937 random(7);
  std::uniform_real_distribution<double> step(-1.0, 1.0);
  std::vector<double> x, y;
  random_positions(800, random, x, y);
  sph::NeighbourList list(domain, radius, skin);
  EXPECT_TRUE(list.needs_rebuild(x, y));
  list.bin(x, y);
  list.build(x, y);
  EXPECT_FALSE(list.needs_rebuild(x, y));
  const std::vector<double> x_built = x, y_built = y;

  // Move every particle by less than skin / 2: same neighbours as the oracle, no rebuild.
  for (std::size_t i = 0; i < x.size(); ++i) {
    x[i] = domain.wrap_x(x[i] + 0.35 * skin * step(random));
    y[i] = std::clamp(y[i] + 0.35 * skin * step(random), 0.0, 1.0);
  }
  EXPECT_FALSE(list.needs_rebuild(x, y));
  expect_all_pairs_neighbours(list, domain, radius, x, y);

  // One particle moving more than skin / 2 triggers a rebuild.
  x[10] = domain.wrap_x(x_built[10] + 0.6 * skin);
  y[10] = y_built[10];
  EXPECT_TRUE(list.needs_rebuild(x, y));
}

TEST(NeighbourList, TranslationNeedsNoRebuildButMovingApartDoes) {
  // The lists stay valid while the displacements' bounding box is within the skin: a whole
  // translation by many skins keeps every pair (checked against the all-pairs oracle), a shear
  // whose displacements span more than the skin does not.
  const sph::Domain domain{0.0, 1.0, 0.0, 1.0, true};
  const double radius = 0.08, skin = 0.02;
  std::mt19937 random(3);
  std::uniform_real_distribution<double> jitter(-1.0, 1.0);
  std::vector<double> x, y;
  random_positions(600, random, x, y);
  sph::NeighbourList list(domain, radius, skin);
  list.bin(x, y);
  list.build(x, y);
  const std::vector<double> x_built = x, y_built = y;
  for (std::size_t i = 0; i < x.size(); ++i) {
    x[i] = domain.wrap_x(x_built[i] + 5.0 * skin + 0.3 * skin * jitter(random));
    y[i] = domain.wrap_y(y_built[i] - 3.0 * skin + 0.3 * skin * jitter(random));
  }
  EXPECT_FALSE(list.needs_rebuild(x, y));
  expect_all_pairs_neighbours(list, domain, radius, x, y);
  // A shear u = y: displacements from 0 to 1.2 skin across the box.
  for (std::size_t i = 0; i < x.size(); ++i) {
    x[i] = domain.wrap_x(x_built[i] + 1.2 * skin * y_built[i]);
    y[i] = y_built[i];
  }
  EXPECT_TRUE(list.needs_rebuild(x, y));
}

TEST(NeighbourList, ShrinksTheSkinToFitTheMinimumImage) {
  const sph::Domain domain{0.0, 0.25, 0.0, 1.0, false};
  sph::NeighbourList list(domain, 0.12, 0.05);
  EXPECT_NEAR(list.skin(), 0.005, 1e-15);
}

}  // namespace
