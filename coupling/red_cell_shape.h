// The red blood cell's rest shape (docs/physics.md section 3; thesis eq. 2.4): the Evans & Fung 1972
// biconcave section, as Pozrikidis 2005 (Phys. Fluids 17, eq. 31) writes it,
//   x = a c cos(phi),  y = (a c / 2) sin(phi) (c1 + c2 cos^2 phi + c3 cos^4 phi),
// the one description read by the SPH cell, the tests and the immersed-boundary capsule.
#pragma once

#include "sph/contour.h"

namespace coupling {

struct EvansFungShape {
  double a = 2.82e-6;  // m
  double c = 1.3858189, c1 = 0.207, c2 = 2.003, c3 = -1.123;

  // The point at parameter phi with the long axis along x, centred on the origin.
  void point(double phi, double& x, double& y) const;
  double diameter() const { return 2.0 * a * c; }
  double dimple_thickness() const { return a * c * c1; }
  double max_thickness() const;
  // Of the smooth curve, by composite Simpson quadrature (converged to round-off).
  double area() const;
  double perimeter() const;
  double reduced_area() const;  // 4 pi A / L^2

  // n points at equal arc length, counterclockwise from the rim point phi = 0, the long axis
  // turned by `angle` (rad) from x, centred on (cx, cy); the polygon scaled about its centre to
  // enclose exactly area(). Throws std::invalid_argument for n < 3.
  sph::Contour contour(int n, double cx, double cy, double angle) const;
  // The number of membrane particles whose spacing is closest to `spacing` (at least 3).
  int particles_for_spacing(double spacing) const;
};

}  // namespace coupling
