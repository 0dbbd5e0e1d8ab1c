// The numerical choices every SPH scene reads from its parameters the same way (docs/physics.md
// section 1): kernel and smoothing length, density form, viscosity form, wall model, equation of
// state with its sound speed and background pressure, time-step factor. Each scene declares them
// with its own defaults and reads the rest of its physics itself.
#pragma once

#include <string>

#include "studies/harness/parameters.h"
#include "sph/physics.h"

namespace studies {

// Kernel, smoothing ratio, wall model, density form, viscosity form, equation of state with its
// background pressure, sound speed, time-step factor and the viscous integration, with generic
// defaults (Morris 1997's quintic spline, h = dx, Adami walls, summation density, Morris
// viscosity, the relative equation of state); a scene changes what it needs with set_default.
// What a scene without a cell sweeps (contraction-flow, work-precision).
// With zero_sound_speed_allowed, sound_speed = 0 is accepted: the scene then derives c itself
// (its meaning says how).
void declare_sph_numerics_parameters(ParameterSet& parameters, const std::string& sound_speed,
                                     const std::string& sound_speed_meaning, bool zero_sound_speed_allowed = false);

// The viscous time integration (explicit in the step, or implicit: Crank-Nicolson or backward
// Euler) and the implicit solver's tolerance, the time stepping (single or dual), the kernel
// correction and particle shifting; the same defaults in every scene.
void declare_viscous_integration_parameters(ParameterSet& parameters);

// h = smoothing_ratio x spacing. Throws InputError for an implicit viscous integration with the
// strain-rate viscosity form.
void read_sph_numerics(const ParameterSet& parameters, double spacing, sph::Physics& physics);

}  // namespace studies
