// One run of the finite-element immersed-boundary capsule (coupling/immersed_capsule.h) of a
// cell scene, shared by the studies that use it as the mesh-based reference for cell shapes
// (`capsule-reference`, `cell-shape`): the capsule's parameters from the scene's (its channel, rest
// shape and place, membrane laws, viscosities and driving), its diagnostics at the cell runs' stop
// times, the contours at the snapshot times (VTK, results.h5).
#pragma once

#include <string>
#include <vector>

#include "studies/scenes/cell_scene.h"
#include "studies/harness/hdf5_file.h"
#include "studies/harness/output_directory.h"
#include "studies/harness/parameters.h"
#include "studies/harness/progress.h"
#include "coupling/immersed_capsule.h"

namespace studies {

// What the capsule takes differently from the SPH scene, said in every summary that uses it.
extern const char* const capsule_differences;

// The capsule of `scene`'s cell on a mesh of `cells_across` square cells across the channel,
// markers at `marker_spacing_ratio` of the mesh spacing: the same channel, rest shape, place and
// angle (`cell_angle`), membrane laws (no area penalty or repulsion: the flow is incompressible),
// k = E_s / l0 at the markers' own spacing, mu_out the plasma's and lambda the scene's, the body
// force rho_plasma F.
coupling::CapsuleParameters capsule_parameters(const ParameterSet& p, const CellScene& scene, int cells_across,
                                                    double marker_spacing_ratio, double viscosity_band);

struct CapsuleRun {
  std::string set;
  int cells_across = 0;
  std::size_t markers = 0;
  unsigned long unknowns = 0;
  long steps = 0, factorisations = 0, krylov_iterations = 0;
  double time_step = 0.0, wall_time = 0.0, viscosity_ratio = 1.0;
  std::vector<CellDiagnostics> history;       // at t = 0 and every diagnostics interval
  std::vector<CellDiagnostics> at_snapshots;  // at the snapshot times
  std::vector<sph::Contour> contours;         // at the snapshot times
  double steady_change = 0.0;                 // |U(end) - U(0.8 end)| / |U(end)|
  bool parachute = false;
  double max_area_drift = 0.0, max_perimeter_drift = 0.0;
};

// Runs the capsule to `end_time`, with diagnostics every interval and contours at the snapshot
// times (vtk/TAG_tK.vtp and vtk/TAG.pvd, TAG = SET_cN); U_mean is the flow rate over the width
// of the same run, through the section half a period from the cell. `work` is this run's share of `progress`.
CapsuleRun run_capsule(const coupling::CapsuleParameters& parameters, const CellScene& scene, double end_time,
                       double diagnostics_interval, const std::vector<double>& snapshot_times,
                       const OutputDirectory& out, Progress& progress, double work);

// The diagnostics' time series as the SPH runs' (write_cell_diagnostics, at /GROUP; `leaked` is 0,
// the capsule has no particles to leak; max_strain and bending_measure NaN, its markers have no rest
// lengths of their own) and /GROUP/tK/{x, y} with attribute time_s.
void write_capsule_run(Hdf5File& h5, const std::string& group, const CapsuleRun& run);

}  // namespace studies
