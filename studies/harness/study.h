// A study: a named, parameterised computation that writes its results to a folder
// (docs/architecture.md, data flow). Each study lives in one source file; the registry lists them.
#pragma once

#include <chrono>
#include <memory>
#include <string>
#include <vector>

#include "studies/harness/check.h"
#include "studies/harness/checkpoint.h"
#include "studies/harness/parameters.h"

namespace studies {

struct RunContext {
  std::string command;  // the command line that ran the study (its results' provenance)
  std::chrono::steady_clock::time_point started = std::chrono::steady_clock::now();  // when it began
  // A restart: the wall-clock seconds of the invocations a signal stopped before, oldest first.
  std::vector<double> earlier_wall_times;
  std::string output_directory;
  int threads = 0;  // 0: OpenMP's default
  bool quick = false;
  int rank = 0, ranks = 1;  // MPI: every rank runs the study, rank 0 writes what is not collective
  CheckpointSettings checkpoints;  // a restartable study's checkpoints (studies/harness/checkpoint.h)
};

class Study {
 public:
  virtual ~Study() = default;
  virtual std::string name() const = 0;
  virtual std::string summary() const = 0;  // one line for `rbc-study list`
  // Declares every parameter with its default (the quick variant's where `quick`).
  virtual void declare_parameters(ParameterSet& parameters, bool quick) const = 0;
  // Checks everything that can be checked before anything is written; throws InputError.
  virtual void validate(const ParameterSet& parameters) const = 0;
  // Runs, writes results and returns its verdict: the checks of its results against their bounds
  // (studies/harness/check.h), which it has written too (summary.json, tables/checks.*, results.h5). Rank
  // 0 returns them; the other ranks of a distributed study return none. Prints where the results
  // are. Throws sph::InstabilityError (exit 3).
  virtual std::vector<Check> run(const ParameterSet& parameters, const RunContext& context) const = 0;
  // Whether the study runs on several MPI ranks: the finite-element studies distribute their
  // meshes (deal.II), the sweeps spread their independent runs (studies/harness/rank_sweep.h); the others
  // refuse to start on more than one rank.
  virtual bool distributed() const { return false; }
  // Whether the study keeps checkpoints of its runs and continues them with --restart
  // (studies/harness/checkpoint.h); the others refuse --restart.
  virtual bool restartable() const { return false; }
  // The file name of its plot script in postprocess/ (studies/harness/plots.h): plot_NAME.py, dashes as
  // underscores, unless studies that write the same files share one.
  virtual std::string plot_script() const;
};

std::unique_ptr<Study> make_couette_convergence_study();
std::unique_ptr<Study> make_poiseuille_convergence_study();
std::unique_ptr<Study> make_fem_convergence_study();
std::unique_ptr<Study> make_channel_reference_study();
std::unique_ptr<Study> make_contraction_reference_study();
std::unique_ptr<Study> make_startup_reference_study();
std::unique_ptr<Study> make_startup_comparison_study();
std::unique_ptr<Study> make_parachute_study();
std::unique_ptr<Study> make_parachute_stiffness_study();
std::unique_ptr<Study> make_parachute_density_ratio_study();
std::unique_ptr<Study> make_parachute_viscosity_ratio_study();
std::unique_ptr<Study> make_contraction_study();
std::unique_ptr<Study> make_stiffness_screen_study();
std::unique_ptr<Study> make_suspension_study();
std::unique_ptr<Study> make_apparent_viscosity_study();
std::unique_ptr<Study> make_contraction_flow_study();
std::unique_ptr<Study> make_capsule_reference_study();
std::unique_ptr<Study> make_cell_shape_study();
std::unique_ptr<Study> make_work_precision_study();
std::unique_ptr<Study> make_stability_map_study();
std::unique_ptr<Study> make_long_run_study();
std::unique_ptr<Study> make_bench_study();
std::unique_ptr<Study> make_verify_study();

// Every study, in the order `rbc-study list` prints them (verify, the main job, runs the others).
const std::vector<std::unique_ptr<Study>>& all_studies();
// Throws InputError listing the known names.
const Study& find_study(const std::string& name);

}  // namespace studies
