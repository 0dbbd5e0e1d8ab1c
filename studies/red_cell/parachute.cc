// Study `parachute` (thesis section 4.2.1, figs. 4-8 and 4-9; docs/physics.md section 3): the
// red blood cell, its long axis across a 10 um channel, carried by pressure-driven flow until it
// takes its steady parachute shape; for each parameter set the shape at the thesis's times
// 0.001 ... 0.025 s and on to 0.1 s, the steady shape, its deformation indices, the cell velocity against the
// mean flow, and the area and perimeter drift, leaks and cost of the run.
#include <omp.h>

#include <iostream>
#include <nlohmann/json.hpp>

#include "studies/scenes/cell_run.h"
#include "studies/scenes/cell_scene.h"
#include "studies/harness/input_error.h"
#include "studies/harness/provenance.h"
#include "studies/harness/study.h"
#include "studies/harness/table.h"

namespace studies {

namespace {

class ParachuteStudy : public Study {
 public:
  std::string name() const override { return "parachute"; }
  std::string plot_script() const override { return "plot_cell_runs.py"; }
  std::string summary() const override {
    return "the red blood cell in a 10 um channel to its parachute shape (thesis fig. 4-8), thesis and "
           "physiological parameters: shapes, DI, U_cell/U_mean, drifts, leaks, cost";
  }

  void declare_parameters(ParameterSet& p, bool quick) const override {
    declare_cell_scene_parameters(p, CellSceneKind::parachute, quick);
    use_implicit_viscosity_by_default(p);
    // The thesis's figure ends at 0.025 s, when its cell is a steady parachute; the physiological
    // cell is neither before about 0.1 s (docs/verification/red-cell.md).
    declare_cell_run_parameters(p, quick ? "0.003" : "0.1",
                                quick ? "0.001,0.002,0.003" : "0.001,0.005,0.01,0.015,0.02,0.025,0.05,0.075,0.1",
                                quick ? "1e-4" : "2.5e-4");
    declare_cell_checks(p, quick);
    declare_check(p, velocity_ratio_check, quick);
    if (!quick)
      for (const CheckDefinition* d : {&rear_dimple_check, &front_dimple_check, &steady_check})
        declare_check(p, *d, quick);
  }

  void validate(const ParameterSet& p) const override {
    cell_run_options(p, "check");
    for (const std::string& set : chosen_parameter_sets(p)) {
      estimated_work(make_cell_scene(CellSceneKind::parachute, set, p), p.real("end_time"), set + " parameter set");
    }
  }

  std::vector<Check> run(const ParameterSet& p, const RunContext& context) const override {
    OutputDirectory out(context.output_directory);
    const std::vector<std::string> sets = chosen_parameter_sets(p);
    std::vector<PlannedCellRun> plan;
    for (const std::string& set : sets) {
      CellScene scene = make_cell_scene(CellSceneKind::parachute, set, p);
      const double work = estimated_work(scene, p.real("end_time"), set + " parameter set");
      plan.push_back({std::move(scene), cell_run_options(p, set), work});
    }
    // The parameter sets are independent runs: over MPI ranks, each rank runs its share.
    Checkpoints checkpoints(out, context.checkpoints);
    const std::vector<CellRunResult> runs = run_cell_scenes(std::move(plan), checkpoints, out, context, name());
    if (context.rank != 0) return {};  // rank 0 writes what collects the runs

    Verdict verdict(p, name());
    for (const CellRunResult& r : runs) {
      check_cell_run(verdict, r);
      const CellDiagnostics& end = r.history.back();
      verdict.add(velocity_ratio_check, r.tag, end.velocity_ratio());
      if (!context.quick) {
        verdict.add(rear_dimple_check, r.tag, end.rear_dimple / end.length_x);
        verdict.add(front_dimple_check, r.tag, end.front_dimple / end.length_x);
        verdict.add(steady_check, r.tag, r.steady_change);
      }
    }
    const std::vector<Check> checks = verdict.checks();
    Hdf5File h5 = results_file(out, *this, p, context);
    for (const CellRunResult& r : runs) write_cell_run(h5, r);
    write_checks(h5, checks);
    h5.close();

    nlohmann::json summary = summary_head(*this, p, context);
    for (const CellRunResult& r : runs) summary["runs"].push_back(cell_run_json(r));
    summary["checks"] = checks_json(checks);
    summary["units"] = {{"time_s", "s"}, {"u_cell_m_per_s", "m/s"}, {"drift", "1 (relative)"}};
    out.write_text("summary.json", summary.dump(2) + "\n");

    const Table shapes = shape_table(runs), groups = cell_groups_table(runs), outcome = cell_outcome_table(runs);
    out.write_table("shapes", shapes, "parachute: the cell at the snapshot times (thesis fig. 4-8)");
    out.write_table("groups", groups, "parachute: parameters and dimensionless groups of each set");
    out.write_table("outcome", outcome, "parachute: drifts, leaks, steady state, shape and cost of each run");
    write_checks(out, checks);
    std::cout << groups.text() << "\n" << shapes.text() << "\n" << outcome.text() << "\n"
              << "results in " << out.root() << ": summary.json, results.h5, tables/"
              << (p.flag("snapshots") ? ", vtk/ (open vtk/*.pvd in ParaView)" : "") << "\n";
    checkpoints.remove_all();
    return checks;
  }

  bool restartable() const override { return true; }
  bool distributed() const override { return true; }  // the parameter sets over the ranks

 private:
  static Table shape_table(const std::vector<CellRunResult>& runs) {
    Table t({"set", "t [s]", "x_c [um]", "U_cell [mm/s]", "U_cell/U_mean", "DI (extents)", "DI (axes)",
             "rear dimple [um]", "front dimple [um]", "parachute"});
    for (const CellRunResult& r : runs)
      for (const CellDiagnostics& d : r.at_snapshots)
        t.add_row({r.set, Table::fixed(d.time, 4), Table::fixed(d.centroid_x * 1e6, 2), Table::fixed(d.u_cell * 1e3, 4),
                   Table::fixed(d.velocity_ratio(), 3), Table::fixed(d.di_extents, 3), Table::fixed(d.di_axes, 3),
                   Table::fixed(d.rear_dimple * 1e6, 3), Table::fixed(d.front_dimple * 1e6, 3),
                   is_parachute(d) ? "yes" : "no"});
    return t;
  }

};

}  // namespace

std::unique_ptr<Study> make_parachute_study() { return std::make_unique<ParachuteStudy>(); }

}  // namespace studies
