// Cell-linked list (thesis section 3.8.2.2): cells of side >= the support radius over a domain
// periodic in x and bounded in y, so that every neighbour of a particle lies in its own cell or
// one of the eight around it. Built in O(N) by a counting sort; after the first build it
// allocates nothing as long as the particle count and the domain stay the same.
#pragma once

#include <cmath>
#include <cstdint>
#include <vector>

#include "profiled_channel.h"

namespace sph {

// The region the particles live in: periodic in x with period `period_x`, starting at x_min;
// in y either bounded by [y_min, y_max] (the outermost wall particles) or periodic with period
// y_max - y_min. A channel fill also gives the wall lines its fluid lies between (`walls`; no
// knots where there are none or they are not known), which the run-time checks hold it to within
// `wall_tolerance`: half the fill's spacing, the depth of a straight wall's first row (the fill
// of a profiled wall puts fluid particles up to the wall line).
struct Domain {
  double x_min = 0.0;
  double period_x = 0.0;
  double y_min = 0.0;
  double y_max = 0.0;
  bool periodic_y = false;
  ProfiledChannel walls;
  double wall_tolerance = 0.0;  // m

  Domain() = default;
  Domain(double x_min, double period_x, double y_min, double y_max, bool periodic_y)
      : x_min(x_min), period_x(period_x), y_min(y_min), y_max(y_max), periodic_y(periodic_y) {}

  bool has_wall_lines() const { return !walls.knot_x.empty(); }

  double period_y() const { return y_max - y_min; }
  // Minimum-image separations (thesis section 3.8.4).
  double minimum_image_dx(double dx) const { return minimum_image(dx, period_x); }
  double minimum_image_dy(double dy) const {
    return periodic_y ? minimum_image(dy, period_y()) : dy;
  }
  double wrap_x(double x) const { return wrap(x, x_min, period_x); }
  double wrap_y(double y) const { return periodic_y ? wrap(y, y_min, period_y()) : y; }

 private:
  static double minimum_image(double d, double period) {
    if (d > 0.5 * period) return d - period;
    if (d < -0.5 * period) return d + period;
    return d;
  }
  static double wrap(double x, double origin, double period) {
    double s = x - origin;
    if (s >= period || s < 0.0) s -= period * std::floor(s / period);
    if (s >= period) s = 0.0;  // -tiny + period rounds up to period
    return origin + s;
  }
};

class CellList {
 public:
  // Throws std::invalid_argument if the period is shorter than twice the support radius
  // (docs/physics.md section 1: the minimum image must be unique).
  CellList(const Domain& domain, double support_radius);

  // Sorts particle indices into cells. Positions must already be wrapped into the period;
  // particles outside [y_min, y_max] go to the nearest row of cells.
  void build(const std::vector<double>& x, const std::vector<double>& y);

  // Calls f(j, dx, dy, r2) for every particle j with r2 = |p - x_j|^2 < support^2 from the point
  // p = (px, py) (wrapped into the period), dx, dy = p - x_j (minimum image): what interpolation
  // at arbitrary points needs (coupling/particle_interpolation).
  template <class F>
  void for_each_near(double px, double py, const std::vector<double>& x, const std::vector<double>& y,
                     F&& f) const;
  // The same around particle i, without i itself.
  template <class F>
  void for_each_neighbour(std::size_t i, const std::vector<double>& x, const std::vector<double>& y,
                          F&& f) const {
    for_each_near(x[i], y[i], x, y, [&](std::uint32_t j, double dx, double dy, double r2) {
      if (j != i) f(j, dx, dy, r2);
    });
  }

  int cells_x() const { return nx_; }
  int cells_y() const { return ny_; }
  double support_radius() const { return radius_; }

 private:
  int cell_column(double x) const;
  int cell_row(double y) const;

  // The distinct neighbouring cells along one axis of each cell: three, fewer when the axis has
  // fewer than three cells, and at a bounded edge only those inside.
  struct Stencil {
    std::vector<int> start, cells;
    Stencil(int n, bool periodic);
  };

  Domain domain_;
  double radius_, radius2_;
  int nx_, ny_;
  double cell_width_, cell_height_;
  Stencil columns_, rows_;
  std::vector<std::uint32_t> cell_start_;   // size nx*ny + 1
  std::vector<std::uint32_t> sorted_;       // particle indices, cell-major
  std::vector<std::uint32_t> cell_of_;      // cell of each particle
  std::vector<std::uint32_t> fill_;         // counting-sort cursor
};

template <class F>
void CellList::for_each_near(double px, double py, const std::vector<double>& x, const std::vector<double>& y,
                             F&& f) const {
  const double xi = domain_.wrap_x(px), yi = domain_.wrap_y(py);
  const int column = cell_column(xi), row = cell_row(yi);
  for (int s = columns_.start[column]; s < columns_.start[column + 1]; ++s) {
    const int c = columns_.cells[s];
    for (int t = rows_.start[row]; t < rows_.start[row + 1]; ++t) {
      const std::size_t cell = static_cast<std::size_t>(rows_.cells[t]) * nx_ + c;
      for (std::uint32_t k = cell_start_[cell]; k < cell_start_[cell + 1]; ++k) {
        const std::uint32_t j = sorted_[k];
        const double dx = domain_.minimum_image_dx(xi - x[j]);
        const double dy = domain_.minimum_image_dy(yi - y[j]);
        const double r2 = dx * dx + dy * dy;
        if (r2 < radius2_) f(j, dx, dy, r2);
      }
    }
  }
}

// The O(N^2) all-pairs search (thesis section 3.8.2.1), kept as the test oracle: the neighbours
// of particle i, sorted by index.
std::vector<std::uint32_t> all_pairs_neighbours(std::size_t i, const Domain& domain,
                                                double support_radius,
                                                const std::vector<double>& x,
                                                const std::vector<double>& y);

}  // namespace sph
