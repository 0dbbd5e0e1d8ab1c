// Contour geometry: area, perimeter, centroid, second moments and the principal-axes ratio of
// polygons whose values are known; point containment and self-crossing.
#include <gtest/gtest.h>

#include <cmath>

#include "sph/contour.h"

namespace {

sph::Contour ellipse(double a, double b, int n, double cx = 0.0, double cy = 0.0) {
  sph::Contour c;
  for (int k = 0; k < n; ++k) {
    const double phi = 2.0 * M_PI * k / n;
    c.x.push_back(cx + a * std::cos(phi));
    c.y.push_back(cy + b * std::sin(phi));
  }
  return c;
}

TEST(Contour, RectangleAreaPerimeterCentroidMoments) {
  const sph::Contour r{{1.0, 4.0, 4.0, 1.0}, {2.0, 2.0, 4.0, 4.0}};  // 3 x 2, counterclockwise
  EXPECT_DOUBLE_EQ(r.area(), 6.0);
  EXPECT_DOUBLE_EQ(r.perimeter(), 10.0);
  double cx, cy;
  r.centroid(cx, cy);
  EXPECT_DOUBLE_EQ(cx, 2.5);
  EXPECT_DOUBLE_EQ(cy, 3.0);
  double ixx, iyy, ixy;
  r.second_moments(ixx, iyy, ixy);
  EXPECT_NEAR(ixx, 3.0 * 8.0 / 12.0, 1e-12);   // b h^3 / 12 about the horizontal axis
  EXPECT_NEAR(iyy, 27.0 * 2.0 / 12.0, 1e-12);  // h b^3 / 12
  EXPECT_NEAR(ixy, 0.0, 1e-12);
  EXPECT_DOUBLE_EQ(r.extent_x(), 3.0);
  EXPECT_DOUBLE_EQ(r.extent_y(), 2.0);
  const sph::Contour clockwise{{1.0, 1.0, 4.0, 4.0}, {2.0, 4.0, 4.0, 2.0}};
  EXPECT_DOUBLE_EQ(clockwise.area(), -6.0);
}

TEST(Contour, EllipsePrincipalAxesRatioIsItsAspectRatioAtAnyOrientation) {
  for (double angle : {0.0, 0.4, 1.2}) {
    sph::Contour e = ellipse(3.0, 1.0, 2000, 5.0, -2.0);
    for (std::size_t k = 0; k < e.size(); ++k) {  // turn about the centre
      const double x = e.x[k] - 5.0, y = e.y[k] + 2.0;
      e.x[k] = 5.0 + std::cos(angle) * x - std::sin(angle) * y;
      e.y[k] = -2.0 + std::sin(angle) * x + std::cos(angle) * y;
    }
    EXPECT_NEAR(e.principal_axes_ratio(), 3.0, 1e-4) << angle;
    EXPECT_NEAR(e.area(), 3.0 * M_PI, 1e-4);
    double cx, cy;
    e.centroid(cx, cy);
    EXPECT_NEAR(cx, 5.0, 1e-12);
    EXPECT_NEAR(cy, -2.0, 1e-12);
  }
}

TEST(Contour, ContainsPointsInsideNotOutside) {
  const sph::Contour e = ellipse(2.0, 1.0, 64);
  EXPECT_TRUE(e.contains(0.0, 0.0));
  EXPECT_TRUE(e.contains(1.9, 0.0));
  EXPECT_TRUE(e.contains(0.0, -0.95));
  EXPECT_FALSE(e.contains(2.1, 0.0));
  EXPECT_FALSE(e.contains(0.0, 1.1));
  EXPECT_FALSE(e.contains(1.5, 0.9));
  // A concave (biconcave-like) shape: the dimple is outside.
  const sph::Contour c{{0.0, 4.0, 4.0, 2.0, 0.0}, {0.0, 0.0, 3.0, 1.0, 3.0}};
  EXPECT_TRUE(c.contains(2.0, 0.5));
  EXPECT_FALSE(c.contains(2.0, 2.0));
}

TEST(Contour, SelfCrossingFoundAndSimplePolygonsPass) {
  EXPECT_FALSE(ellipse(2.0, 1.0, 40).self_intersects());
  // A bow tie: edges 0 (0,0)-(2,2) and 2 (2,0)-(0,2) cross.
  const sph::Contour bow{{0.0, 2.0, 2.0, 0.0}, {0.0, 2.0, 0.0, 2.0}};
  std::size_t a = 99, b = 99;
  EXPECT_TRUE(bow.self_intersects(&a, &b));
  EXPECT_EQ(a, 0u);
  EXPECT_EQ(b, 2u);
}

}  // namespace
