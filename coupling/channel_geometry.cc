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

ChannelGeometry ChannelGeometry::contraction(const ContractionLengths& lengths, double centre_y) {
  require_positive_length("period", lengths.period);
  require_positive_length("wide_width", lengths.wide_width);
  require_positive_length("throat_width", lengths.throat_width);
  require_positive_length("taper_length", lengths.taper_length);
  if (!(lengths.wide_length >= 0.0) || !std::isfinite(lengths.wide_length)) {
    std::ostringstream message;
    message << "wide_length = " << lengths.wide_length << " m is not allowed; it must be a length >= 0";
    throw std::invalid_argument(message.str());
  }
  if (lengths.throat_width > lengths.wide_width) {
    std::ostringstream message;
    message << "throat_width = " << lengths.throat_width << " m is wider than the ends (wide_width = "
            << lengths.wide_width << " m); a contraction needs throat_width <= wide_width";
    throw std::invalid_argument(message.str());
  }
  if (!(lengths.throat_length() > 0.0)) {
    std::ostringstream message;
    message << "taper_length = " << lengths.taper_length << " m with wide_length = " << lengths.wide_length
            << " m leaves no throat in period = " << lengths.period
            << " m; they need 2 (wide_length + taper_length) < period";
    throw std::invalid_argument(message.str());
  }
  ChannelGeometry g;
  g.name = "contraction";
  g.period = lengths.period;
  g.centre_y = centre_y;
  const double a = lengths.wide_length, b = a + lengths.taper_length;
  const double W = lengths.wide_width, w = lengths.throat_width, L = lengths.period;
  g.knot_x = {0.0, a, b, L - b, L - a, L};
  g.knot_width = {W, W, w, w, W, W};
  if (a == 0.0) {  // no straight ends: the tapers start at x = 0 and end at x = L
    g.knot_x = {0.0, b, L - b, L};
    g.knot_width = {W, w, w, W};
  }
  return g;
}

bool ChannelGeometry::is_straight() const {
  return std::all_of(knot_width.begin(), knot_width.end(),
                     [&](double w) { return w == knot_width.front(); });
}

double ChannelGeometry::narrowest_width() const { return *std::min_element(knot_width.begin(), knot_width.end()); }

double ChannelGeometry::lubrication_flow_rate(double body_force, double kinematic_viscosity) const {
  double resistance = 0.0;  // int_0^L W^-3 dx, exactly for a piecewise-linear W
  for (std::size_t k = 0; k + 1 < knot_x.size(); ++k) {
    const double a = knot_width[k], b = knot_width[k + 1], l = knot_x[k + 1] - knot_x[k];
    resistance += a == b ? l / (a * a * a) : l * (1.0 / (a * a) - 1.0 / (b * b)) / (2.0 * (b - a));
  }
  return body_force * period / (12.0 * kinematic_viscosity * resistance);
}

sph::StraightChannel ChannelGeometry::straight_channel(double lower_wall_velocity,
                                                       double upper_wall_velocity) const {
  if (!is_straight())
    throw std::invalid_argument("channel '" + name + "' is not straight; fill it as a profiled channel");
  sph::StraightChannel c;
  c.period = period;
  c.lower_wall_y = lower_wall(0.0);
  c.upper_wall_y = upper_wall(0.0);
  c.lower_wall_velocity = lower_wall_velocity;
  c.upper_wall_velocity = upper_wall_velocity;
  return c;
}

sph::ProfiledChannel ChannelGeometry::profiled_channel() const {
  sph::ProfiledChannel c;
  c.period = period;
  c.knot_x = knot_x;
  for (std::size_t k = 0; k < knot_x.size(); ++k) {
    c.lower_y.push_back(centre_y - 0.5 * knot_width[k]);
    c.upper_y.push_back(centre_y + 0.5 * knot_width[k]);
  }
  return c;
}

}  // namespace coupling
