#include "studies/scenes/channel_parameters.h"

#include <cmath>
#include <sstream>
#include <stdexcept>

#include "studies/harness/input_error.h"

namespace studies {

namespace {
std::string text(double value) {
  std::ostringstream s;
  s << value;
  return s.str();
}
}  // namespace

void declare_contraction_lengths(ParameterSet& p) {
  const coupling::ContractionLengths d;
  p.declare_real("period", text(d.period), "m", "period of the contraction in x", 0.0, false);
  p.declare_real("wide_width", text(d.wide_width), "m", "width of the wide ends", 0.0, false);
  p.declare_real("throat_width", text(d.throat_width), "m", "width of the throat (<= wide_width)", 0.0, false);
  p.declare_real("wide_length", text(d.wide_length), "m", "length of each wide end", 0.0, true);
  p.declare_real("taper_length", text(d.taper_length), "m", "length of each linear taper", 0.0, false);
}

coupling::ChannelGeometry contraction_geometry(const ParameterSet& p, double centre_y) {
  coupling::ContractionLengths lengths;
  lengths.period = p.real("period");
  lengths.wide_width = p.real("wide_width");
  lengths.throat_width = p.real("throat_width");
  lengths.wide_length = p.real("wide_length");
  lengths.taper_length = p.real("taper_length");
  try {
    return coupling::ChannelGeometry::contraction(lengths, centre_y);
  } catch (const std::invalid_argument& e) {
    throw InputError(e.what());
  }
}

void require_spacing_fits(const coupling::ChannelGeometry& channel, double spacing, const std::string& parameter) {
  for (double w : channel.knot_width) {
    const double n = w / spacing;
    if (std::abs(n - std::round(n)) > 1e-6 * n) {
      std::ostringstream m;
      m << "parameter '" << parameter << "': the spacing " << spacing << " m does not divide the channel width " << w
        << " m; allowed: a spacing that fits a whole number of particles across every width";
      throw InputError(m.str());
    }
  }
}

}  // namespace studies
