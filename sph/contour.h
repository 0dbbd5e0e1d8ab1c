// A closed polygon in the plane: the membrane of a cell as a contour (docs/physics.md section 3,
// "Diagnostics"). Vertices in order, counterclockwise for a positive area, the last joined to the
// first; coordinates unwrapped (no jump across a periodic seam).
#pragma once

#include <cstddef>
#include <vector>

namespace sph {

struct Contour {
  std::vector<double> x, y;

  std::size_t size() const { return x.size(); }
  // Shoelace formula: A = 1/2 sum_k (x_k y_{k+1} - x_{k+1} y_k); > 0 counterclockwise.
  double area() const;
  double perimeter() const;
  // Centroid of the enclosed area (not of the vertices).
  void centroid(double& cx, double& cy) const;
  // Extents of the vertices along x and y.
  double extent_x() const;
  double extent_y() const;
  // Second moments of area about the centroid, I_xx = int (y - cy)^2 dA, I_yy = int (x - cx)^2 dA,
  // I_xy = int (x - cx)(y - cy) dA; and the semi-axes ratio of the equivalent ellipse,
  // sqrt(lambda_max / lambda_min) of the moment tensor: the principal-axes deformation index.
  void second_moments(double& ixx, double& iyy, double& ixy) const;
  double principal_axes_ratio() const;
  // Winding-number test; a point on the boundary may go either way.
  bool contains(double px, double py) const;
  // Whether two edges that share no vertex cross; the first such pair in (first, second).
  bool self_intersects(std::size_t* first = nullptr, std::size_t* second = nullptr) const;
};

}  // namespace sph
