// Study `suspension` (docs/physics.md section 3, "Suspensions"): red cells at a hematocrit in a
// straight periodic channel, carried by the set's driving. Over time: the flow rate and the
// relative apparent viscosity against the plasma alone (exact), the tube and discharge hematocrits
// and the cell-free layer at each wall; averaged over equal windows at the end of the run, their
// spread over the windows the uncertainty; beside them the in-vitro laws of tubes of the same
// diameter (Pries et al. 1990, 1992), which a 2D channel is not (docs/verification/blood.md).
#include <cmath>
#include <iostream>
#include <nlohmann/json.hpp>

#include "studies/blood/steady_suspension.h"
#include "studies/harness/input_error.h"
#include "studies/harness/provenance.h"
#include "studies/harness/study.h"
#include "studies/harness/table.h"
#include "studies/scenes/cell_run.h"
#include "studies/scenes/suspension_run.h"
#include "studies/scenes/suspension_scene.h"

namespace studies {

namespace {

class SuspensionStudy : public Study {
 public:
  std::string name() const override { return "suspension"; }
  std::string summary() const override {
    return "red cells at a hematocrit in a straight channel: relative apparent viscosity, tube over discharge "
           "hematocrit, cell-free layer over time and over steady windows, beside the in-vitro laws";
  }

  void declare_parameters(ParameterSet& p, bool quick) const override {
    declare_suspension_scene_parameters(p, quick);
    use_implicit_viscosity_by_default(p);
    p.set_default("parameter_sets", "physiological");
    if (quick) {
      p.set_default("channel_width", "10e-6");
      p.set_default("channel_length", "40e-6");
      p.set_default("hematocrit", "0.2");
    }
    // The relative viscosity of the 20 um channel at H = 0.3 rises from rest to about 2.4 by 8 ms
    // (docs/verification/blood.md): four windows of 5 ms after 10 ms.
    declare_cell_run_parameters(p, quick ? "0.005" : "0.03", quick ? "0.0025,0.005" : "0.01,0.02,0.03",
                                quick ? "5e-5" : "1e-4");
    declare_suspension_averaging(p, quick);
  }

  void validate(const ParameterSet& p) const override {
    suspension_run_options(p, "check");
    validate_suspension_averaging(p);
    for (const std::string& set : chosen_parameter_sets(p))
      estimated_work(make_suspension_scene(set, p), p.real("end_time"), set + " parameter set");
  }

  std::vector<Check> run(const ParameterSet& p, const RunContext& context) const override {
    OutputDirectory out(context.output_directory);
    std::vector<PlannedSuspensionRun> plan;
    for (const std::string& set : chosen_parameter_sets(p)) {
      SuspensionScene scene = make_suspension_scene(set, p);
      const double work = estimated_work(scene, p.real("end_time"), set + " parameter set");
      plan.push_back({std::move(scene), suspension_run_options(p, set), work});
    }
    Checkpoints checkpoints(out, context.checkpoints);
    const std::vector<SuspensionRunResult> runs =
        run_suspension_scenes(std::move(plan), checkpoints, out, context, name());
    if (context.rank != 0) return {};

    Verdict verdict(p, name());
    nlohmann::json summary = summary_head(*this, p, context);
    const SuspensionFindings found =
        find_steady_suspensions(runs, std::vector<double>(runs.size(), p.real("hematocrit")), p, verdict, summary);
    const std::vector<Check> checks = verdict.checks();
    write_suspension_results(out, *this, p, context, runs, found, checks, summary, name());
    std::cout << found.laws_table.text() << "\n" << found.steady_table.text() << "\n"
              << "results in " << out.root() << ": summary.json, results.h5, tables/"
              << (p.flag("snapshots") ? ", vtk/ (open vtk/*.pvd in ParaView)" : "") << "\n";
    checkpoints.remove_all();
    return checks;
  }

  bool restartable() const override { return true; }
  bool distributed() const override { return true; }  // the parameter sets over the ranks
};

}  // namespace

std::unique_ptr<Study> make_suspension_study() { return std::make_unique<SuspensionStudy>(); }

}  // namespace studies
