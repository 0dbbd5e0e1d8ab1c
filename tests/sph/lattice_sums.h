// Sums of a kernel over a square lattice around a point (test_kernels.cc, test_wall_models.cc):
// what the quadrature of the continuous kernel integrals becomes on the particles' lattice.
#pragma once

#include <cmath>

namespace sph_test {

struct LatticeSums {
  // sum W (1 for an exact quadrature), sum grad W (0), and the gradient's moments M_ab =
  // -sum x_a dW / dx_b (the identity: integration by parts of x_a against grad W).
  double integral = 0.0, gradient_x = 0.0, gradient_y = 0.0, moment_xx = 0.0, moment_yy = 0.0, moment_xy = 0.0;
  // -sum x . grad W = 2 in 2D for an exact quadrature (the divergence of x).
  double second_moment() const { return moment_xx + moment_yy; }
};

// Over a square lattice of spacing 1 around a point offset by (ox, oy) from a lattice site, for
// the kernel of smoothing length h (in spacings: the sums depend on h / dx alone).
template <class Kernel>
LatticeSums lattice_sums(double h, double ox, double oy) {
  const Kernel kernel(h);
  LatticeSums s;
  const int n = static_cast<int>(std::ceil(kernel.radius())) + 1;
  for (int i = -n; i <= n; ++i)
    for (int j = -n; j <= n; ++j) {
      const double dx = ox - i, dy = oy - j, r = std::hypot(dx, dy);
      s.integral += kernel.value(r);
      if (r > 0.0) {
        const double f = kernel.derivative(r) / r;
        s.gradient_x += f * dx;
        s.gradient_y += f * dy;
        s.moment_xx -= f * dx * dx;
        s.moment_yy -= f * dy * dy;
        s.moment_xy -= f * dx * dy;
      }
    }
  return s;
}

}  // namespace sph_test
