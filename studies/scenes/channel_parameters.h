// The contraction's lengths as study parameters (docs/physics.md section 3): declared once, with the
// defaults of coupling::ContractionLengths, for every study that builds the contraction (the
// deal.II references and the cell scene), and read back into the one channel description.
#pragma once

#include <string>

#include "coupling/channel_geometry.h"
#include "studies/harness/parameters.h"

namespace studies {

// period, wide_width, throat_width, wide_length, taper_length (m).
void declare_contraction_lengths(ParameterSet& parameters);
// Throws InputError naming the length that makes no contraction.
coupling::ChannelGeometry contraction_geometry(const ParameterSet& parameters, double centre_y = 0.0);

// Throws InputError naming `parameter` unless the spacing fits a whole number of particles across
// every width of the channel (so that the lattice fill puts the walls where the channel has them).
void require_spacing_fits(const coupling::ChannelGeometry& channel, double spacing, const std::string& parameter);

}  // namespace studies
