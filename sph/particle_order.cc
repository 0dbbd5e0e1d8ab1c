#include "particle_order.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace sph {

namespace {

double checked_spacing(double spacing) {
  if (!(spacing > 0.0) || !std::isfinite(spacing))
    throw std::invalid_argument("row order: the particle spacing must be finite and > 0");
  return spacing;
}

// Bins of `spacing` along an axis of the domain. A bounded axis starts at a particle row (Domain:
// y_min is the outermost wall particle), so its bins are centred on the sites 0, spacing, ...; a
// periodic axis starts at the period's edge with the particles half a spacing in (channel_fill),
// so its bins are [k, k + 1) spacings. Coordinates past the ends go to the end bins, a non-finite
// one to bin 0.
long bins_along(double length, double spacing, bool periodic) {
  return std::max(1L, std::lround(length / spacing) + (periodic ? 0 : 1));
}

long bin_along(double s, double spacing, long bins, bool periodic) {
  const double b = std::floor(s / spacing + (periodic ? 0.0 : 0.5));
  if (!std::isfinite(b)) return 0;
  return static_cast<long>(std::clamp(b, 0.0, double(bins - 1)));
}

}  // namespace

RowOrder::RowOrder(const Domain& domain, double spacing)
    : domain_(domain),
      spacing_(checked_spacing(spacing)),
      columns_(bins_along(domain.period_x, spacing_, true)),
      rows_(bins_along(domain.y_max - domain.y_min, spacing_, domain.periodic_y)) {
  if (double(columns_) * double(rows_) > 4.0e9)
    throw std::invalid_argument("row order: the domain holds more than 4e9 bins of the particle spacing");
}

std::uint32_t RowOrder::bin(double x, double y) const {
  const long column = bin_along(x - domain_.x_min, spacing_, columns_, true);
  const long row = bin_along(y - domain_.y_min, spacing_, rows_, domain_.periodic_y);
  return static_cast<std::uint32_t>(row * columns_ + column);
}

const std::vector<std::uint32_t>& RowOrder::order(const std::vector<double>& x, const std::vector<double>& y) {
  const std::size_t n = x.size();
  order_.resize(n);
  bin_of_.resize(n);
  cursor_.assign(static_cast<std::size_t>(columns_ * rows_) + 1, 0);
  for (std::size_t i = 0; i < n; ++i) ++cursor_[(bin_of_[i] = bin(x[i], y[i])) + 1];
  for (std::size_t b = 1; b < cursor_.size(); ++b) cursor_[b] += cursor_[b - 1];
  for (std::size_t i = 0; i < n; ++i) order_[cursor_[bin_of_[i]]++] = static_cast<std::uint32_t>(i);
  return order_;
}

}  // namespace sph
