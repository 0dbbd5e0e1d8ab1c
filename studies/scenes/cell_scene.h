// The scenes with a red blood cell (docs/physics.md section 3; thesis section 4.2): `parachute`, the
// cell in pressure-driven flow in a straight 10 um channel, and `contraction`, the cell entering
// the 15 -> 5 um contraction (and the parameters of `suspension`, many cells in a straight
// channel: studies/scenes/suspension_scene.h). Each has two parameter sets, the thesis's and a physiological one,
// declared side by side as `thesis.NAME` and `physiological.NAME`; numerics and geometry are
// shared. The cell's diagnostics (docs/physics.md section 3, "Diagnostics") are computed here too.
#pragma once

#include <string>
#include <vector>

#include "coupling/channel_geometry.h"
#include "coupling/red_cell_shape.h"
#include "studies/harness/parameters.h"
#include "sph/channel_fill.h"
#include "sph/membrane.h"
#include "sph/physics.h"
#include "sph/simulation.h"

namespace studies {

enum class CellSceneKind { parachute, contraction, suspension };
std::string to_string(CellSceneKind);

// The two parameter sets (docs/physics.md section 3).
const std::vector<std::string>& cell_parameter_sets();  // {"thesis", "physiological"}

// Declares the scene's parameters with the thesis's and the physiological defaults; `quick`
// gives the quick variant's spacing and times.
void declare_cell_scene_parameters(ParameterSet& parameters, CellSceneKind kind, bool quick);

// The cell studies' default time integration: Crank-Nicolson viscosity and the membrane's bound
// times 4 (docs/physics.md section 1). The physiological cytoplasm's explicit viscous bound is
// 5.6e-9 s at 0.5 um; with the viscous term implicit the step goes to the acoustic and membrane
// bounds, and the thesis's parachute keeps its shape table to the printed digits in half the wall
// time (docs/verification/cost-and-performance.md).
void use_implicit_viscosity_by_default(ParameterSet& parameters);

// The dimensionless groups reported with every run (docs/physics.md section 3).
struct DimensionlessGroups {
  double capillary_number = 0.0;     // Ca = mu_out U_max / E_s
  double confinement = 0.0;          // 2 R0 / W, R0 = L0 / (2 pi) (W the narrowest width)
  double viscosity_ratio = 0.0;      // lambda = mu_in / mu_out
  double density_ratio = 0.0;        // rho_in / rho_out
  double reduced_area = 0.0;         // 4 pi A0 / L0^2 of the discrete membrane
  double reynolds_number = 0.0;      // rho_out U_max W / mu_out (W the narrowest width)
  double bending_number = 0.0;       // kb / (E_s R0^2)
  double perimeter_number = 0.0;     // kL / E_s: the perimeter penalty against the springs (0: off)
};

struct CellScene {
  CellSceneKind kind;
  std::string set;  // "thesis" or "physiological"
  coupling::ChannelGeometry channel;
  sph::ChannelParticles fill;
  sph::Physics physics;
  sph::Membrane membrane;
  DimensionlessGroups groups;
  double membrane_modulus = 0.0;  // E_s, N/m
  double spring_constant = 0.0;   // k = E_s / l0, N/m^2
  double plasma_viscosity = 0.0;  // Pa s
  double plasma_density = 0.0;    // kg/m^3
  // Centreline velocity without the cell at the narrowest section, by lubrication theory (exact,
  // F W^2 / (8 nu), for the straight channel).
  double channel_velocity = 0.0;
  double initial_centroid_x = 0.0, initial_centroid_y = 0.0;
};

// Builds the scene of one parameter set (parachute or contraction). Throws InputError naming the
// parameter for a cell that does not fit the channel or overlaps a wall, too few membrane
// particles, a cell outside the period, or a period too short for the kernel.
CellScene make_cell_scene(CellSceneKind kind, const std::string& set, const ParameterSet& parameters);

// The pieces every scene with cells is built from, one description each (docs/physics.md
// section 3): the SPH physics of a parameter set; its channel filled with plasma; the phases of a
// cell (cytoplasm, membrane, the fluid's clearance); the membrane particles of a cell and the
// membrane laws for its rest edge length; the dimensionless groups at a velocity and width.
// Throw InputError naming the parameter.
sph::Physics cell_physics(const std::string& set, const ParameterSet& parameters);
sph::ChannelParticles fill_cell_channel(const coupling::ChannelGeometry& channel, const sph::Physics& physics,
                                        const std::string& set, const ParameterSet& parameters);
sph::CellPhases cell_phases(const std::string& set, const ParameterSet& parameters);
int cell_membrane_particles(const ParameterSet& parameters);
sph::MembraneLaws cell_membrane_laws(const std::string& set, const ParameterSet& parameters, double rest_edge,
                                     const sph::Physics& physics);
DimensionlessGroups cell_groups(const std::string& set, const ParameterSet& parameters, const sph::Membrane& membrane,
                                double velocity, double width);

// The cell's state at one time (docs/physics.md section 3, "Diagnostics").
struct CellDiagnostics {
  double time = 0.0;
  double centroid_x = 0.0, centroid_y = 0.0;  // of the enclosed area; x continued across the seam
  double u_cell = 0.0, v_cell = 0.0;          // mass-weighted mean velocity of membrane and cytoplasm
  double area = 0.0, perimeter = 0.0;
  double area_drift = 0.0, perimeter_drift = 0.0;  // relative to the rest values
  double di_extents = 0.0;  // extent along the flow over extent across (Tsukada 2001, thesis eq. 3.55)
  double di_axes = 0.0;     // major over minor axis of the equivalent ellipse (second moments)
  double length_x = 0.0, length_y = 0.0;
  double rear_x = 0.0, front_x = 0.0;  // the contour's smallest and largest x, continued with the centroid
  // Dimples on the line y = centroid_y: how far the rear (upstream) face lies ahead of the
  // rearmost point of the contour, and the front face behind the frontmost (m). The biconcave
  // rest shape across the flow has both about 0.88 um; a parachute, a deep rear one only.
  double rear_dimple = 0.0, front_dimple = 0.0;
  std::size_t leaked = 0;
  double self_crossing = 0.0;  // 1 where the membrane contour crosses itself, else 0
  double u_mean = 0.0;  // volume-weighted mean velocity of all the fluid (plasma, cell)
  // The membrane's largest edge strain and its bending measure B (1/m; the bending energy kb B),
  // from its rest state (sph::membrane_deformation); NaN where the cell has no rest lengths (the
  // immersed-boundary capsule's markers).
  double max_strain = 0.0, bending_measure = 0.0;
  double velocity_ratio() const { return u_mean != 0.0 ? u_cell / u_mean : 0.0; }
};

// What the membrane contour alone says: area, perimeter and their drifts from the rest values,
// centroid (of the contour as it is), extents, both deformation indices, dimples.
CellDiagnostics shape_diagnostics(const sph::Contour& contour, double rest_area, double rest_perimeter);

// The mean velocities of a scene with cells: U_mean, the volume-weighted mean x velocity of all the
// fluid (plasma and cells, V_i = m_i / rho_i, walls left out), and each cell's mass-weighted mean
// velocity over its membrane and cytoplasm (Particles::cell).
struct FlowMeans {
  double u_mean = 0.0;
  std::vector<double> u_cell, v_cell;  // of cell 0, 1, ...
};
FlowMeans flow_means(const sph::Particles& particles, std::size_t cells);

// `previous_centroid_x` continues the centroid across the periodic seam (NaN for the first).
CellDiagnostics diagnose_cell(const sph::Simulation& simulation, const CellScene& scene,
                              double previous_centroid_x);

// "Parachute": the rear face concave (its dimple deeper than a tenth of the cell's length along
// the flow) and the front face convex (its dimple shallower than 2% of that length).
constexpr double parachute_rear_dimple = 0.1, parachute_front_dimple = 0.02;  // of the length along the flow
bool is_parachute(const CellDiagnostics& d);

}  // namespace studies
