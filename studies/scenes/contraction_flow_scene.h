// The scene `contraction-flow` (docs/physics.md section 3 geometry): the 15 -> 5 um
// contraction without a cell, one Newtonian fluid driven from rest by a body force to its steady
// state; what SPH is compared with the deal.II reference on (the same channel description, the
// same fluid and force). Its numerics are the SPH core's choices, each a parameter.
#pragma once

#include <vector>

#include "studies/harness/check.h"
#include "coupling/channel_geometry.h"
#include "coupling/error_norms.h"
#include "studies/harness/parameters.h"
#include "sph/channel_fill.h"
#include "reference_fem/channel_flow.h"
#include "sph/physics.h"
#include "sph/simulation.h"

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

// The deal.II reference of the scene's channel, fluid and force: Taylor-Hood Q(degree)/Q(degree-1),
// steady Navier-Stokes, `refinements` global refinements of the corner-graded coarse mesh.
reference_fem::ChannelFlowParameters contraction_flow_reference(const coupling::ChannelGeometry& channel,
                                                                const ParameterSet& parameters, int degree,
                                                                int refinements, int corner_refinements);
// The reference velocity of the comparisons: the FE centreline velocity in the middle of the throat.
double throat_centre_velocity(const reference_fem::ChannelFlow& flow, const coupling::ChannelGeometry& channel);

// Every fluid particle's velocity against the FE velocity at its position (docs/physics.md section 5):
// L2 = sqrt(sum_i V_i |u_i - u_FE(x_i)|^2 / sum_i V_i) / U_ref and the maximum.
struct FieldComparison {
  std::vector<std::size_t> particle;  // the compared particles' indices
  std::vector<double> x, y, u, v, u_fem, v_fem, volume;
  coupling::ErrorNorms errors;
};
FieldComparison compare_with_fem(const sph::Simulation& simulation, const reference_fem::ChannelFlow& flow,
                                 double reference_velocity);

// The checks of SPH against the mesh in the contraction at the finest resolution of a study's full
// and quick ladders: the field error, the profiles' and the flow rate's, each within the acceptance
// of 2% at 0.5 um (10 particles across the 5 um throat), stated at the finest by the first-order
// factor 10/n.
struct ContractionChecks {
  CheckDefinition field, profile, flow_rate;
};
ContractionChecks contraction_checks(int full_finest, int quick_finest);

}  // namespace studies
