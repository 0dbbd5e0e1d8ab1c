// The Verlet neighbour list gives the same neighbours as the all-pairs search as long as no
// particle has moved more than half the skin, and asks for a rebuild as soon as one has.
#include <gtest/gtest.h>

#include <algorithm>
#include <random>

#include "sph/neighbour_list.h"

namespace {

TEST(NeighbourList, EqualsAllPairsSearchUntilARebuildIsDue) {
  const sph::Domain domain{0.0, 1.0, 0.0, 1.0, false};
  const double radius = 0.1, skin = 0.02;
  std::mt19937 random(7);
  std::uniform_real_distribution<double> u(0.0, 1.0), step(-1.0, 1.0);
  std::vector<double> x(800), y(800);
  for (std::size_t i = 0; i < x.size(); ++i) {
    x[i] = u(random);
    y[i] = u(random);
  }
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
  for (std::size_t i = 0; i < x.size(); ++i) {
    std::vector<std::uint32_t> found;
    list.for_each_neighbour(i, x, y, [&](std::uint32_t j, double, double, double) { found.push_back(j); });
    std::sort(found.begin(), found.end());
    ASSERT_EQ(found, sph::all_pairs_neighbours(i, domain, radius, x, y)) << "particle " << i;
  }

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
  std::uniform_real_distribution<double> u(0.0, 1.0), jitter(-1.0, 1.0);
  std::vector<double> x(600), y(600);
  for (std::size_t i = 0; i < x.size(); ++i) {
    x[i] = u(random);
    y[i] = u(random);
  }
  sph::NeighbourList list(domain, radius, skin);
  list.bin(x, y);
  list.build(x, y);
  const std::vector<double> x_built = x, y_built = y;
  for (std::size_t i = 0; i < x.size(); ++i) {
    x[i] = domain.wrap_x(x_built[i] + 5.0 * skin + 0.3 * skin * jitter(random));
    y[i] = domain.wrap_y(y_built[i] - 3.0 * skin + 0.3 * skin * jitter(random));
  }
  EXPECT_FALSE(list.needs_rebuild(x, y));
  for (std::size_t i = 0; i < x.size(); ++i) {
    std::vector<std::uint32_t> found;
    list.for_each_neighbour(i, x, y, [&](std::uint32_t j, double, double, double) { found.push_back(j); });
    std::sort(found.begin(), found.end());
    ASSERT_EQ(found, sph::all_pairs_neighbours(i, domain, radius, x, y)) << "particle " << i;
  }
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
