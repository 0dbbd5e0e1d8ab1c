#include "neighbour_list.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace sph {

double NeighbourList::fitting_skin(const Domain& domain, double support_radius, double skin) {
  double limit = 0.5 * domain.period_x - support_radius;
  if (domain.periodic_y) limit = std::min(limit, 0.5 * domain.period_y() - support_radius);
  return std::max(0.0, std::min(skin, limit));
}

NeighbourList::NeighbourList(const Domain& domain, double support_radius, double skin)
    : domain_(domain),
      radius_(support_radius),
      radius2_(support_radius * support_radius),
      skin_(fitting_skin(domain, support_radius, skin)),
      // With no room for a skin, the cell list refuses a period below twice the support radius.
      cells_(domain, support_radius + skin_) {}

bool NeighbourList::needs_rebuild(const std::vector<double>& x, const std::vector<double>& y) const {
  const std::size_t n = x.size();
  if (builds_ == 0 || n != x_built_.size()) return true;
  const double infinity = std::numeric_limits<double>::infinity();
  double lo_x = infinity, hi_x = -infinity, lo_y = infinity, hi_y = -infinity;
#pragma omp parallel for schedule(static) reduction(min : lo_x, lo_y) reduction(max : hi_x, hi_y)
  for (std::size_t i = 0; i < n; ++i) extend_displacement_box(i, x[i], y[i], lo_x, hi_x, lo_y, hi_y);
  return displacements_exceed_skin(lo_x, hi_x, lo_y, hi_y);
}

void NeighbourList::build(const std::vector<double>& x, const std::vector<double>& y) {
  const std::size_t n = x.size();
  count_.resize(n);
  start_.resize(n + 1);
  // Two sweeps: count, then fill, so that the list is one contiguous array in particle order.
#pragma omp parallel for schedule(static)
  for (std::size_t i = 0; i < n; ++i) {
    std::uint32_t c = 0;
    cells_.for_each_neighbour(i, x, y, [&](std::uint32_t, double, double, double) { ++c; });
    count_[i] = c;
  }
  start_[0] = 0;
  for (std::size_t i = 0; i < n; ++i) start_[i + 1] = start_[i] + count_[i];
  neighbours_.resize(start_[n]);
#pragma omp parallel for schedule(static)
  for (std::size_t i = 0; i < n; ++i) {
    std::uint32_t k = start_[i];
    cells_.for_each_neighbour(i, x, y, [&](std::uint32_t j, double, double, double) { neighbours_[k++] = j; });
    // Ascending j within a list: neighbours near in memory are read in order.
    std::sort(neighbours_.begin() + start_[i], neighbours_.begin() + start_[i + 1]);
  }
  x_built_ = x;
  y_built_ = y;
  ++builds_;
}

bool core_pair_loops_in_lanes() { return pair_loops_in_lanes; }

}  // namespace sph
