// The numerical choices every SPH scene reads from its parameters the same way (physics.md
// section 1): kernel and smoothing length, density form, viscosity form, wall model, equation of
// state with its sound speed and background pressure, time-step factor. Each scene declares them
// with its own defaults and reads the rest of its physics itself.
#pragma once

#include "parameters.h"
#include "sph/physics.h"

namespace studies {

// The viscous time integration (explicit in the step, or implicit: Crank-Nicolson or backward
// Euler) and the implicit solver's tolerance; the same defaults in every scene.
void declare_viscous_integration_parameters(ParameterSet& parameters);

// h = smoothing_ratio x spacing. Throws InputError for an implicit viscous integration with the
// strain-rate viscosity form.
void read_sph_numerics(const ParameterSet& parameters, double spacing, sph::Physics& physics);

}  // namespace studies
