// Distances between cell shapes (coupling/shape_distance): zero from a shape to itself, the shift
// for a shifted copy (the extreme point in the shift's direction is that far from the other
// shape, and no point is farther), the gap between concentric circles, and the differences of
// area, perimeter and deformation index.
#include <gtest/gtest.h>

#include <cmath>

#include "coupling/red_cell_shape.h"
#include "coupling/shape_distance.h"

namespace {

sph::Contour circle(double r, int n, double cx = 0.0, double cy = 0.0) {
  sph::Contour c;
  for (int k = 0; k < n; ++k) {
    c.x.push_back(cx + r * std::cos(2.0 * M_PI * k / n));
    c.y.push_back(cy + r * std::sin(2.0 * M_PI * k / n));
  }
  return c;
}

TEST(ShapeDistance, OfAShapeToItselfIsZero) {
  const sph::Contour cell = coupling::EvansFungShape().contour(40, 1e-5, 2e-6, 0.3);
  const coupling::ShapeDistance d = coupling::compare_shapes(cell, cell);
  // Zero to the round-off of the sampled points (1e-15 of the cell's size).
  EXPECT_LT(d.hausdorff, 1e-20);
  EXPECT_LT(d.mean, 1e-20);
  EXPECT_EQ(d.area_difference, 0.0);
  EXPECT_EQ(d.perimeter_difference, 0.0);
  EXPECT_EQ(d.di_extents_difference, 0.0);
  EXPECT_EQ(d.di_axes_difference, 0.0);
}

TEST(ShapeDistance, OfAShiftedCopyIsTheShiftInHausdorffAndNothingElse) {
  const sph::Contour cell = coupling::EvansFungShape().contour(40, 1e-5, 2e-6, M_PI / 2);
  for (const auto& [sx, sy] : std::vector<std::pair<double, double>>{{3e-7, 0.0}, {-2e-7, 4e-7}}) {
    sph::Contour shifted = cell;
    for (double& x : shifted.x) x += sx;
    for (double& y : shifted.y) y += sy;
    const coupling::ShapeDistance d = coupling::compare_shapes(shifted, cell);
    EXPECT_NEAR(d.hausdorff, std::hypot(sx, sy), 1e-12 * 1e-5);
    EXPECT_GT(d.mean, 0.0);
    EXPECT_LT(d.mean, d.hausdorff);
    EXPECT_NEAR(d.area_difference, 0.0, 1e-12);
    EXPECT_NEAR(d.perimeter_difference, 0.0, 1e-12);
    // Centred on the reference's centroid, the copy is the reference again.
    double cx, cy;
    cell.centroid(cx, cy);
    EXPECT_NEAR(coupling::compare_shapes(coupling::centred(shifted, cx, cy), cell).hausdorff, 0.0, 1e-18);
  }
}

TEST(ShapeDistance, OfConcentricCirclesIsTheirGap) {
  // Inscribed polygons of 400 vertices: the radii are exact at the vertices, the edges sag by
  // r (1 - cos(pi / 400)) = 3e-5 r.
  const coupling::ShapeDistance d = coupling::compare_shapes(circle(1.1, 400), circle(1.0, 400));
  EXPECT_NEAR(d.hausdorff, 0.1, 1e-4);
  EXPECT_NEAR(d.mean, 0.1, 1e-4);
  EXPECT_NEAR(d.area_difference, 0.21, 1e-4);
  EXPECT_NEAR(d.perimeter_difference, 0.1, 1e-12);
  EXPECT_NEAR(d.di_axes_difference, 0.0, 1e-10);
  EXPECT_NEAR(coupling::distance_to_contour(circle(1.0, 400), 0.0, 0.0), 1.0, 1e-4);
}

TEST(ShapeDistance, SamplesEdgesSoThatTheSupIsNotMissedBetweenVertices) {
  // A square and the bow tie through its corners: every vertex of each lies on the other, but the
  // bow tie's diagonals cross the square's centre, 0.5 from its sides.
  const sph::Contour square{{0.0, 1.0, 1.0, 0.0}, {0.0, 0.0, 1.0, 1.0}};
  const sph::Contour bow_tie{{0.0, 1.0, 0.0, 1.0}, {0.0, 0.0, 1.0, 1.0}};
  EXPECT_EQ(coupling::compare_shapes(square, bow_tie, 1).hausdorff, 0.0);  // the vertices alone
  EXPECT_NEAR(coupling::compare_shapes(square, bow_tie, 2).hausdorff, 0.5, 1e-15);
  EXPECT_THROW(coupling::compare_shapes(square, bow_tie, 0), std::invalid_argument);
  EXPECT_THROW(coupling::compare_shapes(sph::Contour{{0.0, 1.0}, {0.0, 0.0}}, square), std::invalid_argument);
}

}  // namespace
