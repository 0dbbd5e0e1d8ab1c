#include "cell_list.h"

#include <algorithm>
#include <cmath>
#include <sstream>
#include <stdexcept>

namespace sph {

namespace {
void require_period(const char* axis, double period, double support_radius) {
  // A relative 1e-9 forgives the rounding of a period that is exactly two supports.
  if (period < 2.0 * support_radius * (1.0 - 1e-9)) {
    std::ostringstream message;
    message << "periodic length in " << axis << " (" << period
            << " m) is shorter than twice the kernel support radius; allowed: >= "
            << 2.0 * support_radius << " m";
    throw std::invalid_argument(message.str());
  }
}
int cells_along(double length, double support_radius) {
  return std::max(1, static_cast<int>(std::floor(length / support_radius)));
}
}  // namespace

CellList::Stencil::Stencil(int n, bool periodic) : start(n + 1, 0) {
  for (int c = 0; c < n; ++c) {
    std::vector<int> around;
    for (int d = -1; d <= 1; ++d) {
      if (periodic) around.push_back((c + d + n) % n);
      else if (c + d >= 0 && c + d < n) around.push_back(c + d);
    }
    std::sort(around.begin(), around.end());
    around.erase(std::unique(around.begin(), around.end()), around.end());
    cells.insert(cells.end(), around.begin(), around.end());
    start[c + 1] = static_cast<int>(cells.size());
  }
}

CellList::CellList(const Domain& domain, double support_radius)
    : domain_(domain),
      radius_(support_radius),
      radius2_(support_radius * support_radius),
      nx_(cells_along(domain.period_x, support_radius)),
      ny_(cells_along(domain.y_max - domain.y_min, support_radius)),
      cell_width_(domain.period_x / nx_),
      cell_height_((domain.y_max - domain.y_min) / ny_),
      columns_(nx_, true),
      rows_(ny_, domain.periodic_y) {
  if (!(support_radius > 0.0)) throw std::invalid_argument("support radius must be > 0");
  require_period("x", domain.period_x, support_radius);
  if (!(domain.y_max > domain.y_min)) throw std::invalid_argument("domain has no height");
  if (domain.periodic_y) require_period("y", domain.period_y(), support_radius);
  cell_start_.assign(static_cast<std::size_t>(nx_) * ny_ + 1, 0);
}

int CellList::cell_column(double x) const {
  const int c = static_cast<int>((x - domain_.x_min) / cell_width_);
  return std::clamp(c, 0, nx_ - 1);
}

int CellList::cell_row(double y) const {
  const double s = (y - domain_.y_min) / cell_height_;
  if (!(s > 0.0)) return 0;  // also catches NaN
  return std::min(static_cast<int>(s), ny_ - 1);
}

void CellList::build(const std::vector<double>& x, const std::vector<double>& y) {
  const std::size_t n = x.size();
  const std::size_t cells = static_cast<std::size_t>(nx_) * ny_;
  cell_of_.resize(n);
  sorted_.resize(n);
  fill_.assign(cells, 0);
  for (std::size_t i = 0; i < n; ++i) {
    const std::uint32_t cell = static_cast<std::uint32_t>(cell_row(y[i]) * nx_ + cell_column(x[i]));
    cell_of_[i] = cell;
    ++fill_[cell];
  }
  cell_start_[0] = 0;
  for (std::size_t c = 0; c < cells; ++c) {
    cell_start_[c + 1] = cell_start_[c] + fill_[c];
    fill_[c] = cell_start_[c];
  }
  for (std::size_t i = 0; i < n; ++i) sorted_[fill_[cell_of_[i]]++] = static_cast<std::uint32_t>(i);
}

std::vector<std::uint32_t> all_pairs_neighbours(std::size_t i, const Domain& domain,
                                                double support_radius,
                                                const std::vector<double>& x,
                                                const std::vector<double>& y) {
  std::vector<std::uint32_t> result;
  for (std::size_t j = 0; j < x.size(); ++j) {
    if (j == i) continue;
    const double dx = domain.minimum_image_dx(x[i] - x[j]);
    const double dy = domain.minimum_image_dy(y[i] - y[j]);
    if (dx * dx + dy * dy < support_radius * support_radius)
      result.push_back(static_cast<std::uint32_t>(j));
  }
  return result;
}

}  // namespace sph
