// One run of a cell scene (studies/scenes/cell_scene.h) with its outputs, shared by the cell
// studies: diagnostics at a fixed interval, particle snapshots and membrane contours at the
// snapshot times (VTK .vtp + .pvd; the membrane as a closed polyline), the time series and
// contours in results.h5, and the run's figures as JSON for summary.json.
#pragma once

#include <cstdint>
#include <functional>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "studies/scenes/cell_scene.h"
#include "studies/harness/checkpoint.h"
#include "studies/harness/hdf5_file.h"
#include "studies/harness/output_directory.h"
#include "studies/harness/progress.h"
#include "studies/harness/study.h"

namespace studies {

struct CellRunOptions {
  double end_time = 0.0;
  std::vector<double> snapshot_times;  // within (0, end_time]
  double diagnostics_interval = 0.0;
  bool snapshots = true;
  std::string tag;  // names the run's files: vtk/TAG_*.vtp, results.h5 group TAG
  // Ends the run early when it returns true for the diagnostics at a stop and the time series
  // recorded before it (the contraction: once the cell has left the throat; the stiffness screen
  // also once the cell is blocked).
  std::function<bool(const CellDiagnostics& last, const std::vector<CellDiagnostics>& history)> stop_when;
  // The study's checkpoints (studies/harness/checkpoint.h): the run writes its own and, restarting,
  // continues from it; none if null.
  Checkpoints* checkpoints = nullptr;
};

struct CellRunResult {
  std::string tag, set;
  DimensionlessGroups groups;
  double membrane_modulus = 0.0, spring_constant = 0.0, channel_velocity = 0.0;
  std::vector<CellDiagnostics> history;       // at t = 0 and every diagnostics interval
  bool stopped_early = false;                 // by stop_when
  std::vector<CellDiagnostics> at_snapshots;  // at the snapshot times
  std::vector<sph::Contour> contours;         // at the snapshot times
  std::size_t particles = 0, membrane_particles = 0;
  std::uint64_t steps = 0, pair_interactions = 0;
  std::uint64_t viscous_solves = 0, viscous_iterations = 0;  // implicit viscosity
  std::uint64_t advection_steps = 0;  // dual time stepping: the steps that evaluated viscosity
  double wall_time = 0.0, first_time_step = 0.0;
  // Over the whole run.
  double max_area_drift = 0.0, max_perimeter_drift = 0.0;  // largest |drift|
  std::size_t max_leaked = 0;
  std::size_t self_crossings = 0;  // diagnostics at which the membrane crossed itself
  // |U_cell(end) - U_cell(0.8 end)| / |U_cell(end)|: the steady-state criterion (docs/physics.md section 3).
  double steady_change = 0.0;
  bool parachute = false;  // of the final shape (is_parachute)
  double particle_steps_per_second() const { return double(particles) * double(steps) / wall_time; }
};

// The time the centroid first crosses x upwards (linear between diagnostics); NaN if it never does.
double crossing_time(const std::vector<CellDiagnostics>& history, double x);
// The same of another of the diagnostics (the cell's front_x or rear_x, say).
double crossing_time(const std::vector<CellDiagnostics>& history, double CellDiagnostics::*field, double x);

// The times a cell run stops at, in order: every diagnostics interval, every snapshot time and the
// end time (times within 1e-12 of the end time of each other once).
std::vector<double> cell_run_stops(double end_time, double diagnostics_interval,
                                   const std::vector<double>& snapshot_times);

// Work of a run in particle-steps (for the progress bar), estimated from its first time step; the
// scene is set up as the run will set it up, so that what the solver refuses (a period below two
// supports, say) is refused here, as an InputError that ends with " (WHERE)".
double estimated_work(const CellScene& scene, double end_time, const std::string& where);

// Runs the scene to the end time. Throws sph::InstabilityError after writing the failing state
// to vtk/TAG_unstable.vtp (the snapshots before it are kept). With checkpoints, continues from the
// run's checkpoint when restarting (a finished run is read back, not run again) and throws
// Interrupted after writing one when asked to stop.
CellRunResult run_cell_scene(CellScene scene, const CellRunOptions& options, const OutputDirectory& out,
                             Progress& progress);

// A study's cell runs, independent of each other: run by run_cell_scenes, spread over the MPI
// ranks of `context` (studies/harness/rank_sweep.h; the costs are the runs' estimated_work), each rank
// running its share with the study's checkpoints and a progress bar labelled `study` (rank 0's
// shown). Returns every run's result, in plan order, on rank 0; nothing on the other ranks.
struct PlannedCellRun {
  CellScene scene;
  CellRunOptions options;
  double work = 0.0;
};
std::vector<CellRunResult> run_cell_scenes(std::vector<PlannedCellRun> plan, Checkpoints& checkpoints,
                                           const OutputDirectory& out, const RunContext& context,
                                           const std::string& study);

void write_cell_run(Hdf5File& h5, const CellRunResult& run);
// A cell's diagnostics as time series, /GROUP/{time, centroid_x, centroid_y, u_cell, v_cell, u_mean,
// velocity_ratio, area, perimeter, area_drift, perimeter_drift, di_extents, di_axes, rear_dimple,
// front_dimple, leaked, self_crossing, rear_x, front_x, max_strain, bending_measure}: the SPH
// runs' (write_cell_run) and the capsule's (capsule_run.h).
void write_cell_diagnostics(Hdf5File& h5, const std::string& group, const std::vector<CellDiagnostics>& history);
// One row per run: the parameters and dimensionless groups; the drifts, leaks, steady state,
// shape and cost.
class Table;
Table cell_groups_table(const std::vector<CellRunResult>& runs);
Table cell_outcome_table(const std::vector<CellRunResult>& runs);
nlohmann::json cell_run_json(const CellRunResult& run);
// A value for summary.json: the number, or null where it is not one (a crossing that did not happen).
nlohmann::json number_or_null(double value);

// The checks every cell run makes (the cell model's own: area and perimeter held, no particle on
// the wrong side of the membrane, a membrane that never crosses itself), and the velocity ratio of
// a cell in a straight channel, U_cell / U_mean at the end, between the mean flow and the
// centreline's.
// `perimeter` false leaves out the perimeter drift (a study that reports the stretch itself);
// `area` false the area drift, for a membrane without the area law (the thesis's springs alone).
void declare_cell_checks(ParameterSet& parameters, bool quick, bool perimeter = true);
void check_cell_run(Verdict& verdict, const CellRunResult& run, bool perimeter = true, bool area = true);
// The same checks of any run of cells (a suspension's: the largest drifts of any cell, leaks into
// and out of every cell).
void check_cell_model(Verdict& verdict, const std::string& where, double max_area_drift, double max_perimeter_drift,
                      std::size_t max_leaked, std::size_t self_crossings, bool perimeter = true, bool area = true);
extern const CheckDefinition velocity_ratio_check;
// The steady parachute at the end of a run long enough to form it: the rear dimple deeper than
// parachute_rear_dimple of the length along the flow, the front one shallower than
// parachute_front_dimple, U_cell steady over the last fifth.
extern const CheckDefinition rear_dimple_check, front_dimple_check, steady_check;

// Declares end_time, snapshot_times, diagnostics_interval and snapshots with these defaults.
void declare_cell_run_parameters(ParameterSet& p, const std::string& end_time, const std::string& snapshot_times,
                                 const std::string& diagnostics_interval);
// Reads them back, refusing snapshot times after the end time; tag and snapshots filled in.
CellRunOptions cell_run_options(const ParameterSet& p, const std::string& tag);
// The parameter sets named by `parameter_sets`, refusing unknown names.
std::vector<std::string> chosen_parameter_sets(const ParameterSet& p);

}  // namespace studies
