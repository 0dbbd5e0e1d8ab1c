#include "channel_shape.h"

#include <cmath>

namespace reference_fem {

double ChannelShape::width(double x) const {
  x -= period * std::floor(x / period);
  for (std::size_t k = 0; k + 1 < knot_x.size(); ++k)
    if (x <= knot_x[k + 1]) {
      const double s = (x - knot_x[k]) / (knot_x[k + 1] - knot_x[k]);
      return knot_width[k] + s * (knot_width[k + 1] - knot_width[k]);
    }
  return knot_width.back();
}

bool ChannelShape::contains(double x, double y) const {
  const double tolerance = 1e-9 * width(x);
  return x >= -1e-9 * period && x <= period * (1.0 + 1e-9) && y >= lower_wall(x) - tolerance &&
         y <= upper_wall(x) + tolerance;
}

}  // namespace reference_fem
