#include "shape_distance.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

namespace coupling {

namespace {
double distance_to_segment(double px, double py, double ax, double ay, double bx, double by) {
  const double ex = bx - ax, ey = by - ay, length2 = ex * ex + ey * ey;
  double t = length2 > 0.0 ? ((px - ax) * ex + (py - ay) * ey) / length2 : 0.0;
  t = std::clamp(t, 0.0, 1.0);
  return std::hypot(px - (ax + t * ex), py - (ay + t * ey));
}

void require_polygon(const sph::Contour& c, const char* which) {
  if (c.size() < 3 || c.x.size() != c.y.size())
    throw std::invalid_argument(std::string("shape distance: the ") + which + " contour needs at least three vertices");
}

// sup and arc-length integral over `from` of the distance to `to`.
void one_sided(const sph::Contour& from, const sph::Contour& to, int samples, double& sup, double& integral) {
  sup = 0.0;
  integral = 0.0;
  const std::size_t n = from.size();
  for (std::size_t k = 0; k < n; ++k) {
    const std::size_t l = (k + 1) % n;
    const double ex = from.x[l] - from.x[k], ey = from.y[l] - from.y[k];
    const double ds = std::hypot(ex, ey) / samples;
    for (int s = 0; s < samples; ++s) {
      const double t = double(s) / samples;
      const double d = distance_to_contour(to, from.x[k] + t * ex, from.y[k] + t * ey);
      sup = std::max(sup, d);
      integral += d * ds;
    }
  }
}
}  // namespace

double distance_to_contour(const sph::Contour& c, double px, double py) {
  double d = std::numeric_limits<double>::infinity();
  const std::size_t n = c.size();
  for (std::size_t k = 0; k < n; ++k) {
    const std::size_t l = (k + 1) % n;
    d = std::min(d, distance_to_segment(px, py, c.x[k], c.y[k], c.x[l], c.y[l]));
  }
  return d;
}

ShapeDistance compare_shapes(const sph::Contour& shape, const sph::Contour& reference, int samples_per_edge) {
  require_polygon(shape, "first");
  require_polygon(reference, "reference");
  if (samples_per_edge < 1) throw std::invalid_argument("shape distance: samples_per_edge must be >= 1");
  double sup_a, int_a, sup_b, int_b;
  one_sided(shape, reference, samples_per_edge, sup_a, int_a);
  one_sided(reference, shape, samples_per_edge, sup_b, int_b);
  ShapeDistance d;
  d.hausdorff = std::max(sup_a, sup_b);
  d.mean = (int_a + int_b) / (shape.perimeter() + reference.perimeter());
  d.area_difference = shape.area() / reference.area() - 1.0;
  d.perimeter_difference = shape.perimeter() / reference.perimeter() - 1.0;
  d.di_extents_difference = shape.extent_x() / shape.extent_y() - reference.extent_x() / reference.extent_y();
  d.di_axes_difference = shape.principal_axes_ratio() - reference.principal_axes_ratio();
  return d;
}

sph::Contour centred(const sph::Contour& contour, double cx, double cy) {
  double x0, y0;
  contour.centroid(x0, y0);
  sph::Contour c = contour;
  for (double& x : c.x) x += cx - x0;
  for (double& y : c.y) y += cy - y0;
  return c;
}

}  // namespace coupling
