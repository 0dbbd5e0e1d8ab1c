// Verlet neighbour list (Verlet 1967; the standard of molecular dynamics, used in SPH by e.g.
// Dominguez et al. 2011): the neighbours of each particle within the support radius plus a skin,
// found with the cell-linked list and kept until some particle has moved more than half the skin.
// At micro scale particles move a tiny fraction of a spacing per step, so one search serves many
// steps; every pass of a step then walks a short contiguous list.
#pragma once

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <vector>

#include "cell_list.h"
#include "lanes.h"

namespace sph {

class NeighbourList {
 public:
  // skin: extra search distance (m), reduced if the period cannot hold 2 (support + skin).
  NeighbourList(const Domain& domain, double support_radius, double skin);

  // When the lists must be rebuilt. They hold every pair within support + skin at the build, and
  // the distance of two particles has changed since by at most |d_i - d_j| <= |d_i - c| + |d_j - c|
  // for any vector c (d the displacements since the build). With c the centre of the displacements'
  // bounding box the lists stay valid while its half-diagonal is at most skin / 2: a rebuild when
  // the particles move apart, not when they move together (a uniform translation never needs one;
  // a channel flow, walls at rest, half as often as with c = 0).
  bool needs_rebuild(const std::vector<double>& x, const std::vector<double>& y) const;
  // Extends the bounding box [lo_x, hi_x] x [lo_y, hi_y] by the displacement of particle i at
  // (x, y) since the last build (minimum image), for a sweep that moves the particles anyway (a
  // non-finite displacement makes the box infinite); and whether a box asks for a rebuild.
  void extend_displacement_box(std::size_t i, double x, double y, double& lo_x, double& hi_x, double& lo_y,
                               double& hi_y) const {
    const double dx = domain_.minimum_image_dx(x - x_built_[i]);
    const double dy = domain_.minimum_image_dy(y - y_built_[i]);
    lo_x = std::min(lo_x, dx);
    hi_x = std::max(hi_x, dx);
    lo_y = std::min(lo_y, dy);
    hi_y = std::max(hi_y, dy);
    if (!(std::isfinite(dx) && std::isfinite(dy))) hi_x = std::numeric_limits<double>::infinity();
  }
  bool displacements_exceed_skin(double lo_x, double hi_x, double lo_y, double hi_y) const {
    const double half_x = 0.5 * (hi_x - lo_x), half_y = 0.5 * (hi_y - lo_y);
    return !(half_x * half_x + half_y * half_y <= 0.25 * skin_ * skin_);
  }
  // Bins the particles into cells.
  void bin(const std::vector<double>& x, const std::vector<double>& y) { cells_.build(x, y); }
  // Builds the lists from the current binning (bin() first, with the same positions).
  void build(const std::vector<double>& x, const std::vector<double>& y);

  // Calls f(j, dx, dy, r2) for every j != i within the support radius, (dx, dy) = x_i - x_j
  // (minimum image).
  template <class F>
  void for_each_neighbour(std::size_t i, const std::vector<double>& x, const std::vector<double>& y,
                          F&& f) const {
    for_each_entry(i, x, y, [&](std::uint32_t, std::uint32_t j, double dx, double dy, double r2) {
      if (r2 < radius2_) f(j, dx, dy, r2);
    });
  }

  // Every entry k of particle i's list, the skin included: f(k, j, dx, dy, r2) for k = entries_begin(i)
  // .. entries_end(i) - 1 in ascending j. What a per-pair array (one value per entry, such as the
  // weights of the implicit viscous operator) is indexed by; it is valid until the next build().
  template <class F>
  void for_each_entry(std::size_t i, const std::vector<double>& x, const std::vector<double>& y, F&& f) const {
    const double xi = x[i], yi = y[i];
    for (std::uint32_t k = start_[i]; k < start_[i + 1]; ++k) {
      const std::uint32_t j = neighbours_[k];
      const double dx = domain_.minimum_image_dx(xi - x[j]);
      const double dy = domain_.minimum_image_dy(yi - y[j]);
      f(k, j, dx, dy, dx * dx + dy * dy);
    }
  }
  // i's list in blocks of lane_count entries (sph/lanes.h): f(k0, j, dx, dy, r2, inside) with the
  // block's first entry k0 (its lanes are entries k0, k0 + 1, ... up to entries_end(i)), each
  // lane's neighbour j, its separation (minimum image) and whether it is within the support
  // radius; the last block's lanes past the list's end repeat its last entry, outside.
  template <class F>
  [[gnu::always_inline]] void for_each_neighbour_block(std::size_t i, const double* x, const double* y, F&& f) const {
    const Lanes xi(x[i]), yi(y[i]);
    const double period_x = domain_.period_x, half_x = 0.5 * period_x;
    const double period_y = domain_.periodic_y ? domain_.period_y() : 0.0;
    const std::uint32_t begin = start_[i], end = start_[i + 1];
    const Lanes lane_number([](auto l) { return double(l); });
    for (std::uint32_t k0 = begin; k0 < end; k0 += lane_count) {
      LaneIndices j;
      for (int l = 0; l < lane_count; ++l) j[l] = neighbours_[std::min<std::uint32_t>(k0 + l, end - 1)];
      Lanes dx = xi - gather(x, j), dy = yi - gather(y, j);
      where(dx > half_x, dx) -= period_x;
      where(dx < -half_x, dx) += period_x;
      if (domain_.periodic_y) {
        where(dy > 0.5 * period_y, dy) -= period_y;
        where(dy < -0.5 * period_y, dy) += period_y;
      }
      const Lanes r2 = dx * dx + dy * dy;
      const LaneMask in_list = lane_number < double(end - k0);
      f(k0, j, dx, dy, r2, in_list && r2 < radius2_);
    }
  }

  std::uint32_t entries_begin(std::size_t i) const { return start_[i]; }
  std::uint32_t entries_end(std::size_t i) const { return start_[i + 1]; }
  std::uint32_t entry(std::uint32_t k) const { return neighbours_[k]; }
  std::size_t entries() const { return neighbours_.size(); }

  // The positions of the last build and the number of builds so far: with restore(), what a
  // checkpoint needs to continue with the very same lists (Simulation::restore).
  const std::vector<double>& built_x() const { return x_built_; }
  const std::vector<double>& built_y() const { return y_built_; }
  // Rebuilds the lists from the positions of a last build (bin and build, the same lists as then)
  // and sets the build count.
  void restore(const std::vector<double>& x_built, const std::vector<double>& y_built, std::uint64_t builds) {
    bin(x_built, y_built);
    build(x_built, y_built);
    builds_ = builds;
  }

  double radius_squared() const { return radius2_; }  // what for_each_neighbour counts as within the support
  double skin() const { return skin_; }
  std::uint64_t builds() const { return builds_; }
  const CellList& cells() const { return cells_; }

 private:
  static double fitting_skin(const Domain& domain, double support_radius, double skin);

  Domain domain_;
  double radius_, radius2_, skin_;
  CellList cells_;
  std::vector<std::uint32_t> start_, neighbours_, count_;
  std::vector<double> x_built_, y_built_;
  std::uint64_t builds_ = 0;
};

}  // namespace sph
