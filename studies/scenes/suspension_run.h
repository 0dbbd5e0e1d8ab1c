// One run of a suspension scene (studies/scenes/suspension_scene.h) with its outputs, shared by the
// suspension studies: the suspension's diagnostics at a fixed interval, particle snapshots (with
// the cell array) and every membrane (one closed polyline each) at the snapshot times, the time
// series in results.h5; and the averages over equal windows at the end of the run, their spread
// over the windows the uncertainty (docs/physics.md section 3, "Suspensions").
#pragma once

#include <cstdint>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "studies/harness/checkpoint.h"
#include "studies/harness/hdf5_file.h"
#include "studies/harness/output_directory.h"
#include "studies/harness/progress.h"
#include "studies/harness/study.h"
#include "studies/scenes/suspension_scene.h"

namespace studies {

struct SuspensionRunOptions {
  double end_time = 0.0;
  std::vector<double> snapshot_times;  // within (0, end_time]
  double diagnostics_interval = 0.0;
  bool snapshots = true;
  std::string tag;  // names the run's files: vtk/TAG_*.vtp, results.h5 group TAG
  // The study's checkpoints: the run writes its own and, restarting, continues from it; none if null.
  Checkpoints* checkpoints = nullptr;
};

struct SuspensionRunResult {
  std::string tag, set;
  double width = 0.0, period = 0.0, lower_wall = 0.0, hematocrit = 0.0;  // the hematocrit placed
  std::size_t cells = 0, particles = 0, membrane_particles = 0;
  double plasma_velocity = 0.0, plasma_flow_rate = 0.0;
  std::vector<SuspensionDiagnostics> history;  // at t = 0 and every diagnostics interval
  std::vector<sph::Contour> final_contours;      // every cell's membrane at the end
  // Over the whole run: the largest drifts of any cell, the most particles on a wrong side at one
  // diagnostics time, and the diagnostics times at which some membrane crossed itself.
  double max_area_drift = 0.0, max_perimeter_drift = 0.0;
  std::size_t max_leaked = 0, self_crossings = 0;
  std::uint64_t steps = 0, pair_interactions = 0;
  double wall_time = 0.0, first_time_step = 0.0;
};

// end_time, snapshot_times, diagnostics_interval and snapshots (declare_cell_run_parameters,
// studies/scenes/cell_run.h), refusing snapshot times after the end time; tag filled in.
SuspensionRunOptions suspension_run_options(const ParameterSet& parameters, const std::string& tag);

// Work of a run in particle-steps (for the progress bar), estimated from its first time step;
// throws InputError ending in " (WHERE)" for what the solver refuses.
double estimated_work(const SuspensionScene& scene, double end_time, const std::string& where);

// Runs the scene to the end time. Throws sph::InstabilityError after writing the failing state to
// vtk/TAG_unstable.vtp. With checkpoints, continues from the run's checkpoint when restarting (a
// finished run is read back) and throws Interrupted after writing one when asked to stop.
SuspensionRunResult run_suspension_scene(SuspensionScene scene, const SuspensionRunOptions& options,
                                         const OutputDirectory& out, Progress& progress);

// A study's suspension runs spread over the MPI ranks of `context` (studies/harness/rank_sweep.h);
// every run's result in plan order on rank 0, nothing on the others.
struct PlannedSuspensionRun {
  SuspensionScene scene;
  SuspensionRunOptions options;
  double work = 0.0;
};
std::vector<SuspensionRunResult> run_suspension_scenes(std::vector<PlannedSuspensionRun> plan, Checkpoints& checkpoints,
                                                       const OutputDirectory& out, const RunContext& context,
                                                       const std::string& study);

// A quantity averaged over `windows` equal windows that end at the run's end and span `span`: the
// mean of each window (of the samples in it, the end of one window in the next), their mean, and
// their spread, the largest less the smallest over |mean| (the uncertainty); the change, last
// window less first over |mean|, shows a trend the spread alone would not. NaN throughout if the
// run is shorter than the span.
struct WindowAverage {
  std::vector<double> window_means;
  double mean = 0.0, spread = 0.0, change = 0.0;
  double start = 0.0;  // the first window's start time
};
WindowAverage window_average(const std::vector<SuspensionDiagnostics>& history,
                             double (*quantity)(const SuspensionDiagnostics&), double span, int windows);

void write_suspension_run(Hdf5File& h5, const SuspensionRunResult& run);
nlohmann::json suspension_run_json(const SuspensionRunResult& run);

}  // namespace studies
