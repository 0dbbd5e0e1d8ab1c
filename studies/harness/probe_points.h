// Probe points for the finite-element references: a CSV file with the header `x,y`
// and one point per line, SI metres; every point must lie in the channel's fluid.
#pragma once

#include <array>
#include <iosfwd>
#include <string>
#include <vector>

#include "reference_fem/channel_flow.h"
#include "reference_fem/channel_shape.h"

namespace studies {

// Throws InputError naming the file and, for a bad line, its number and content; for points
// outside the fluid, every such point (none is skipped silently).
std::vector<std::array<double, 2>> read_probe_points(const std::string& path,
                                                     const reference_fem::ChannelShape& channel);
// The same from a stream, `path` naming it in the messages (what the fuzz target feeds, tests/fuzz).
std::vector<std::array<double, 2>> read_probe_points(std::istream& in, const std::string& path,
                                                     const reference_fem::ChannelShape& channel);

// probes.csv: header `x,y,u,v,p`, full precision.
std::string probe_csv(const std::vector<reference_fem::PointValue>& values);

}  // namespace studies
