#include "channel_geometry.h"

#include <algorithm>
#include <cmath>
#include <sstream>
#include <stdexcept>

namespace coupling {

namespace {
void require_positive_length(const char* name, double value) {
  if (!(value > 0.0) || !std::isfinite(value)) {
    std::ostringstream message;
    message << name << " = " << value << " m is not allowed; it must be a length > 0";
    throw std::invalid_argument(message.str());
  }
}
}  // namespace

ChannelGeometry ChannelGeometry::straight(double gap, double period, double lower_wall_y) {
  require_positive_length("channel_width", gap);
  require_positive_length("channel_length", period);
  ChannelGeometry g;
  g.name = "straight";
  g.period = period;
  g.centre_y = lower_wall_y + 0.5 * gap;
  g.knot_x = {0.0, period};
  g.knot_width = {gap, gap};
  return g;
}

double ChannelGeometry::width(double x) const {
  const double s = x - period * std::floor(x / period);
  const auto upper = std::upper_bound(knot_x.begin(), knot_x.end(), s);
  if (upper == knot_x.begin()) return knot_width.front();
  if (upper == knot_x.end()) return knot_width.back();
  const std::size_t k = static_cast<std::size_t>(upper - knot_x.begin());
  const double t = (s - knot_x[k - 1]) / (knot_x[k] - knot_x[k - 1]);
  return (1.0 - t) * knot_width[k - 1] + t * knot_width[k];
}

bool ChannelGeometry::is_straight() const {
  return std::all_of(knot_width.begin(), knot_width.end(),
                     [&](double w) { return w == knot_width.front(); });
}

sph::StraightChannel ChannelGeometry::straight_channel(double lower_wall_velocity,
                                                       double upper_wall_velocity) const {
  if (!is_straight())
    throw std::invalid_argument("channel '" + name + "' is not straight; the particle fill of "
                                "profiled walls is not available yet");
  sph::StraightChannel c;
  c.period = period;
  c.lower_wall_y = lower_wall(0.0);
  c.upper_wall_y = upper_wall(0.0);
  c.lower_wall_velocity = lower_wall_velocity;
  c.upper_wall_velocity = upper_wall_velocity;
  return c;
}

}  // namespace coupling
