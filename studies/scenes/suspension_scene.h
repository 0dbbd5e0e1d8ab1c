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
#include "sph/simulation.h"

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

// What the suspension does at one time (docs/physics.md section 3, "Suspensions"):
struct SuspensionDiagnostics {
  double time = 0.0;
  // Q = W U_mean per unit depth (m^2/s), U_mean the volume-weighted mean velocity of all the fluid
  // (plasma and cells); the relative apparent viscosity Q_plasma / Q at the same driving.
  double flow_rate = 0.0, relative_viscosity = 0.0;
  // Tube hematocrit H_T = sum A_c / (W L) (the cells' present areas) and discharge hematocrit
  // H_D = (1/L) sum A_c u_c / Q, u_c a cell's mass-weighted mean velocity: the cells' share of the flux.
  double tube_hematocrit = 0.0, discharge_hematocrit = 0.0;
  // The cell-free layer at each wall and their mean (m): cell_free_layer below.
  double cell_free_layer_lower = 0.0, cell_free_layer_upper = 0.0, cell_free_layer = 0.0;
  // The largest |A/A0 - 1| and |L/L0 - 1| over the cells.
  double max_area_drift = 0.0, max_perimeter_drift = 0.0;
  // Particles on the wrong side of a membrane, summed over the cells (a cell's particle inside
  // another cell among them: sph::leaked_particles), and the cells whose membrane crosses itself.
  std::size_t leaked = 0, self_crossings = 0;
  double tube_over_discharge() const { return discharge_hematocrit > 0.0 ? tube_hematocrit / discharge_hematocrit : 0.0; }
};

SuspensionDiagnostics diagnose_suspension(const sph::Simulation& simulation, const SuspensionScene& scene);

// The cell-free layer next to each wall: at `samples` lines x = (k + 1/2) L / samples across the
// period, the distance from the wall to the nearest membrane crossing the line, averaged over the
// lines that some cell crosses (the layer is the plasma between the wall and the cells' outer
// edge; Fedosov et al. 2010, Bagchi 2007). NaN at a wall if no cell crosses any line.
struct CellFreeLayer {
  double lower = 0.0, upper = 0.0;
};
CellFreeLayer cell_free_layer(const std::vector<sph::Contour>& contours, double lower_wall, double upper_wall,
                              double period, int samples);

}  // namespace studies
