#include "red_cell_shape.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <vector>

namespace coupling {

namespace {
constexpr int quadrature_intervals = 20000;  // even, for Simpson's rule

// dx/dphi, dy/dphi.
void tangent(const EvansFungShape& s, double phi, double& dx, double& dy) {
  const double ac = s.a * s.c, co = std::cos(phi), si = std::sin(phi), c2 = co * co;
  dx = -ac * si;
  dy = 0.5 * ac * (co * (s.c1 + s.c2 * c2 + s.c3 * c2 * c2) + si * (-2.0 * s.c2 * co * si - 4.0 * s.c3 * c2 * co * si));
}

// Composite Simpson over [0, 2 pi] of f(phi).
template <class F>
double simpson(F&& f) {
  const int n = quadrature_intervals;
  const double h = 2.0 * M_PI / n;
  double sum = f(0.0) + f(2.0 * M_PI);
  for (int k = 1; k < n; ++k) sum += (k % 2 ? 4.0 : 2.0) * f(k * h);
  return sum * h / 3.0;
}
}  // namespace

void EvansFungShape::point(double phi, double& x, double& y) const {
  const double co = std::cos(phi), c2 = co * co;
  x = a * c * co;
  y = 0.5 * a * c * std::sin(phi) * (c1 + c2 * this->c2 + c3 * c2 * c2);
}

double EvansFungShape::max_thickness() const {
  double best = 0.0;
  for (int k = 0; k <= quadrature_intervals / 4; ++k) {
    double x, y;
    point(0.5 * M_PI * k / (quadrature_intervals / 4), x, y);
    best = std::max(best, 2.0 * y);
  }
  return best;
}

// A = 1/2 oint (x dy - y dx).
double EvansFungShape::area() const {
  return 0.5 * simpson([&](double phi) {
    double x, y, dx, dy;
    point(phi, x, y);
    tangent(*this, phi, dx, dy);
    return x * dy - y * dx;
  });
}

double EvansFungShape::perimeter() const {
  return simpson([&](double phi) {
    double dx, dy;
    tangent(*this, phi, dx, dy);
    return std::hypot(dx, dy);
  });
}

double EvansFungShape::reduced_area() const {
  const double l = perimeter();
  return 4.0 * M_PI * area() / (l * l);
}

sph::Contour EvansFungShape::contour(int n, double cx, double cy, double angle) const {
  if (n < 3) throw std::invalid_argument("a cell contour needs at least 3 points");
  // Arc length s(phi) on a fine grid (trapezoids of the speed), then inverted linearly.
  const int m = quadrature_intervals;
  std::vector<double> s(m + 1, 0.0);
  double dx0, dy0;
  tangent(*this, 0.0, dx0, dy0);
  double speed_before = std::hypot(dx0, dy0);
  for (int k = 1; k <= m; ++k) {
    double dx, dy;
    tangent(*this, 2.0 * M_PI * k / m, dx, dy);
    const double speed = std::hypot(dx, dy);
    s[k] = s[k - 1] + 0.5 * (speed + speed_before) * 2.0 * M_PI / m;
    speed_before = speed;
  }
  // The polygon of the equal-arc points encloses less than the curve (0.9% at 39 points); scaled
  // about the centre it encloses exactly the rest area A0 (its perimeter is then 0.1% long).
  std::vector<double> px, py;
  for (int i = 0; i < n; ++i) {
    const double target = s[m] * i / n;
    const std::size_t k = std::min<std::size_t>(
        std::max<std::ptrdiff_t>(std::lower_bound(s.begin(), s.end(), target) - s.begin(), 1), m);
    const double t = (target - s[k - 1]) / (s[k] - s[k - 1]);
    const double phi = 2.0 * M_PI * (k - 1 + t) / m;
    double x, y;
    point(phi, x, y);
    px.push_back(x);
    py.push_back(y);
  }
  const double scale = std::sqrt(area() / sph::Contour{px, py}.area());
  sph::Contour contour;
  const double co = std::cos(angle), si = std::sin(angle);
  for (int i = 0; i < n; ++i) {
    contour.x.push_back(cx + scale * (co * px[i] - si * py[i]));
    contour.y.push_back(cy + scale * (si * px[i] + co * py[i]));
  }
  return contour;
}

int EvansFungShape::particles_for_spacing(double spacing) const {
  return std::max(3, static_cast<int>(std::lround(perimeter() / spacing)));
}

}  // namespace coupling
