// Many red cells in a straight periodic channel (docs/physics.md section 3, "Suspensions"): the
// cells of one parameter set at a target hematocrit, placed by studies/scenes/cell_placement.h,
// each with its own membrane (the same laws for all), in the plasma driven by the set's body force.
#pragma once

#include <string>
#include <vector>

#include "coupling/channel_geometry.h"
#include "studies/harness/parameters.h"
#include "studies/scenes/cell_placement.h"
#include "studies/scenes/cell_scene.h"
#include "sph/channel_fill.h"
#include "sph/membrane.h"
#include "sph/physics.h"

namespace studies {

// Declares the scene's parameters: those of every cell scene (studies/scenes/cell_scene.h) with
// the channel, the hematocrit, the seed and the starting gaps of the suspension.
void declare_suspension_scene_parameters(ParameterSet& parameters, bool quick);

struct SuspensionScene {
  std::string set;  // "thesis" or "physiological"
  coupling::ChannelGeometry channel;
  sph::ChannelParticles fill;
  sph::Physics physics;
  Placement placement;                 // the cells' centres, angles and starting contours
  std::vector<sph::Membrane> membranes;  // of cell 0, 1, ... (Particles::cell)
  DimensionlessGroups groups;          // of one cell in the channel without the others
  double plasma_density = 0.0, plasma_viscosity = 0.0;
  // The plasma alone at the same driving (exact, plane Poiseuille flow): its centreline velocity
  // F W^2 / (8 nu) and flow rate per unit depth F W^3 / (12 nu) (m^2/s).
  double plasma_velocity = 0.0, plasma_flow_rate = 0.0;
};

// Throws InputError naming the parameter for a hematocrit the channel cannot hold, a channel too
// narrow for a cell, too few membrane particles or a period too short for the kernel.
SuspensionScene make_suspension_scene(const std::string& set, const ParameterSet& parameters);

}  // namespace studies
