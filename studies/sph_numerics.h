// The numerical choices every SPH scene reads from its parameters the same way (physics.md
// section 1): kernel and smoothing length, density form, viscosity form, wall model, equation of
// state with its sound speed and background pressure, time-step factor. Each scene declares them
// with its own defaults and reads the rest of its physics itself.
#pragma once

#include "parameters.h"
#include "sph/physics.h"

namespace studies {

// h = smoothing_ratio x spacing.
void read_sph_numerics(const ParameterSet& parameters, double spacing, sph::Physics& physics);

}  // namespace studies
