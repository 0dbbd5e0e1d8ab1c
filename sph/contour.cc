#include "contour.h"

#include <algorithm>
#include <cmath>

namespace sph {

double Contour::area() const {
  const std::size_t n = size();
  double twice = 0.0;
  for (std::size_t k = 0; k < n; ++k) {
    const std::size_t l = (k + 1) % n;
    twice += x[k] * y[l] - x[l] * y[k];
  }
  return 0.5 * twice;
}

double Contour::perimeter() const {
  const std::size_t n = size();
  double length = 0.0;
  for (std::size_t k = 0; k < n; ++k) {
    const std::size_t l = (k + 1) % n;
    length += std::hypot(x[l] - x[k], y[l] - y[k]);
  }
  return length;
}

// c = 1/(6 A) sum_k (x_k + x_{k+1}, y_k + y_{k+1}) (x_k y_{k+1} - x_{k+1} y_k), about the first
// vertex to keep the sums small.
void Contour::centroid(double& cx, double& cy) const {
  const std::size_t n = size();
  const double x0 = x[0], y0 = y[0];
  double twice_area = 0.0, sx = 0.0, sy = 0.0;
  for (std::size_t k = 0; k < n; ++k) {
    const std::size_t l = (k + 1) % n;
    const double xk = x[k] - x0, yk = y[k] - y0, xl = x[l] - x0, yl = y[l] - y0;
    const double cross = xk * yl - xl * yk;
    twice_area += cross;
    sx += (xk + xl) * cross;
    sy += (yk + yl) * cross;
  }
  cx = x0 + sx / (3.0 * twice_area);
  cy = y0 + sy / (3.0 * twice_area);
}

double Contour::extent_x() const {
  const auto [lo, hi] = std::minmax_element(x.begin(), x.end());
  return *hi - *lo;
}

double Contour::extent_y() const {
  const auto [lo, hi] = std::minmax_element(y.begin(), y.end());
  return *hi - *lo;
}

// Green's theorem over the polygon, about the centroid:
// int x^2 dA = 1/12 sum (x_k^2 + x_k x_l + x_l^2) c_k, int xy dA = 1/24 sum (x_k y_l + 2 x_k y_k
// + 2 x_l y_l + x_l y_k) c_k, c_k = x_k y_l - x_l y_k.
void Contour::second_moments(double& ixx, double& iyy, double& ixy) const {
  double cx, cy;
  centroid(cx, cy);
  const std::size_t n = size();
  double sxx = 0.0, syy = 0.0, sxy = 0.0;
  for (std::size_t k = 0; k < n; ++k) {
    const std::size_t l = (k + 1) % n;
    const double xk = x[k] - cx, yk = y[k] - cy, xl = x[l] - cx, yl = y[l] - cy;
    const double c = xk * yl - xl * yk;
    sxx += (xk * xk + xk * xl + xl * xl) * c;
    syy += (yk * yk + yk * yl + yl * yl) * c;
    sxy += (xk * yl + 2.0 * xk * yk + 2.0 * xl * yl + xl * yk) * c;
  }
  iyy = sxx / 12.0;  // int (x - cx)^2 dA
  ixx = syy / 12.0;  // int (y - cy)^2 dA
  ixy = sxy / 24.0;
}

double Contour::principal_axes_ratio() const {
  double ixx, iyy, ixy;
  second_moments(ixx, iyy, ixy);
  const double mean = 0.5 * (ixx + iyy);
  const double radius = std::hypot(0.5 * (ixx - iyy), ixy);
  // An ellipse of semi-axes a, b has moments pi a b^3 / 4 and pi a^3 b / 4: a / b = sqrt(ratio).
  return std::sqrt((mean + radius) / (mean - radius));
}

bool Contour::contains(double px, double py) const {
  const std::size_t n = size();
  int winding = 0;
  for (std::size_t k = 0; k < n; ++k) {
    const std::size_t l = (k + 1) % n;
    const double cross = (x[l] - x[k]) * (py - y[k]) - (px - x[k]) * (y[l] - y[k]);
    if (y[k] <= py) {
      if (y[l] > py && cross > 0.0) ++winding;
    } else if (y[l] <= py && cross < 0.0) {
      --winding;
    }
  }
  return winding != 0;
}

namespace {
double orientation(double ax, double ay, double bx, double by, double cx, double cy) {
  return (bx - ax) * (cy - ay) - (by - ay) * (cx - ax);
}
}  // namespace

bool Contour::self_intersects(std::size_t* first, std::size_t* second) const {
  const std::size_t n = size();
  for (std::size_t a = 0; a < n; ++a) {
    const std::size_t a1 = (a + 1) % n;
    for (std::size_t b = a + 2; b < n; ++b) {
      const std::size_t b1 = (b + 1) % n;
      if (b1 == a) continue;  // edges sharing a vertex
      const double d1 = orientation(x[a], y[a], x[a1], y[a1], x[b], y[b]);
      const double d2 = orientation(x[a], y[a], x[a1], y[a1], x[b1], y[b1]);
      const double d3 = orientation(x[b], y[b], x[b1], y[b1], x[a], y[a]);
      const double d4 = orientation(x[b], y[b], x[b1], y[b1], x[a1], y[a1]);
      if (((d1 > 0.0 && d2 < 0.0) || (d1 < 0.0 && d2 > 0.0)) &&
          ((d3 > 0.0 && d4 < 0.0) || (d3 < 0.0 && d4 > 0.0))) {
        if (first) *first = a;
        if (second) *second = b;
        return true;
      }
    }
  }
  return false;
}

}  // namespace sph
