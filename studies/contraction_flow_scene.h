// The scene `contraction-flow` (physics.md section 3 geometry, issue 5): the 15 -> 5 um
// contraction without a cell, one Newtonian fluid driven from rest by a body force to its steady
// state; what SPH is compared with the deal.II reference on (the same channel description, the
// same fluid and force). Its numerics are the SPH core's choices, each a parameter.
#pragma once

#include "coupling/channel_geometry.h"
#include "parameters.h"
#include "sph/channel_fill.h"
#include "sph/physics.h"

namespace studies {

// The contraction's lengths, the fluid (density, kinematic_viscosity), body_force and the SPH
// numerics, with the defaults of the deal.II reference study `contraction-reference`.
void declare_contraction_flow_scene_parameters(ParameterSet& parameters);

struct ContractionFlowScene {
  coupling::ChannelGeometry channel;
  sph::ChannelParticles fill;
  sph::Physics physics;
  double spacing = 0.0;
  // The throat's centreline velocity by lubrication theory, 1.5 Q / W_min (the run's speed scale).
  double lubrication_velocity = 0.0;
};

// Throws InputError naming the parameter for a spacing that does not divide every width or a
// period shorter than twice the kernel support.
ContractionFlowScene make_contraction_flow_scene(double spacing, const ParameterSet& parameters);

}  // namespace studies
