// The Evans-Fung rest shape (docs/physics.md section 3): the derived values of the smooth curve, and
// the rest shape's area 13.61 um^2, perimeter 19.26 um and reduced area 0.461 to 0.5% from the
// discrete membrane at the scenes' spacings; equal arc length, counterclockwise, turned and placed.
#include <gtest/gtest.h>

#include <cmath>

#include "coupling/red_cell_shape.h"

namespace {

constexpr double um = 1e-6;

TEST(EvansFungShape, DerivedValuesOfTheSmoothCurve) {
  const coupling::EvansFungShape s;
  EXPECT_NEAR(s.diameter() / um, 7.816, 0.001);
  EXPECT_NEAR(s.max_thickness() / um, 2.564, 0.002);
  EXPECT_NEAR(s.dimple_thickness() / um, 0.809, 0.001);
  EXPECT_NEAR(s.area() / (um * um), 13.61, 0.01);
  EXPECT_NEAR(s.perimeter() / um, 19.26, 0.01);
  EXPECT_NEAR(s.reduced_area(), 0.461, 0.001);
}

TEST(EvansFungShape, DiscreteMembraneMatchesTheRestShapeToHalfAPercent) {
  const coupling::EvansFungShape s;
  for (double spacing : {0.25 * um, 0.5 * um}) {
    const int n = s.particles_for_spacing(spacing);
    const sph::Contour c = s.contour(n, 0.0, 0.0, 0.5 * M_PI);
    const double area = c.area(), perimeter = c.perimeter();
    EXPECT_NEAR(area / (13.61 * um * um), 1.0, 0.005) << spacing;
    EXPECT_NEAR(perimeter / (19.26 * um), 1.0, 0.005) << spacing;
    EXPECT_NEAR(4.0 * M_PI * area / (perimeter * perimeter) / 0.461, 1.0, 0.005) << spacing;
  }
  EXPECT_EQ(s.particles_for_spacing(0.5 * um), 39);  // docs/physics.md: about 39 at 0.5 um
}

TEST(EvansFungShape, ContourIsAtEqualArcLengthCounterclockwiseTurnedAndPlaced) {
  const coupling::EvansFungShape s;
  const sph::Contour c = s.contour(80, 5 * um, 3 * um, 0.5 * M_PI);
  EXPECT_GT(c.area(), 0.0);
  double cx, cy;
  c.centroid(cx, cy);
  EXPECT_NEAR(cx, 5 * um, 1e-12);
  EXPECT_NEAR(cy, 3 * um, 1e-12);
  // Long axis along y; the polygon is scaled by about 1 + 1e-3 at 80 points to enclose A0.
  EXPECT_NEAR(c.extent_y() / s.diameter(), 1.0, 2e-3);
  EXPECT_LT(c.extent_x(), 0.5 * s.diameter());
  double smallest = 1.0, largest = 0.0;
  for (std::size_t k = 0; k < c.size(); ++k) {
    const std::size_t l = (k + 1) % c.size();
    const double chord = std::hypot(c.x[l] - c.x[k], c.y[l] - c.y[k]);
    smallest = std::min(smallest, chord);
    largest = std::max(largest, chord);
  }
  EXPECT_LT(largest / smallest, 1.01);  // chords of equal arcs: equal up to the curvature
  EXPECT_THROW(s.contour(2, 0.0, 0.0, 0.0), std::invalid_argument);
}

}  // namespace
