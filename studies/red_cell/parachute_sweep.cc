// Studies `parachute-stiffness`, `parachute-density-ratio` and `parachute-viscosity-ratio`
// (thesis section 4.2.1, figs. 4-10 to 4-15): the parachute scene run once per value of
// one parameter, for each parameter set; the steady shapes side by side, the cell velocity
// against that of the set's reference value (the thesis's "velocity ratio") and against the mean
// flow of the same run (which the blockage changes too: docs/physics.md section 3).
#include <omp.h>

#include <algorithm>
#include <iostream>
#include <nlohmann/json.hpp>
#include <sstream>

#include "studies/scenes/cell_run.h"
#include "studies/scenes/cell_scene.h"
#include "studies/harness/input_error.h"
#include "studies/harness/provenance.h"
#include "studies/harness/study.h"
#include "studies/harness/table.h"

namespace studies {

namespace {

struct SweepDefinition {
  std::string name, summary, parameter, unit, figures;
  std::string thesis_values, physiological_values;              // full study
  std::string thesis_quick, physiological_quick;                // quick variant
  std::string thesis_reference, physiological_reference;        // the value the ratios refer to
};

class ParachuteSweepStudy : public Study {
 public:
  explicit ParachuteSweepStudy(SweepDefinition d) : d_(std::move(d)) {}
  std::string name() const override { return d_.name; }
  std::string plot_script() const override { return "plot_cell_runs.py"; }
  std::string summary() const override { return d_.summary; }

  void declare_parameters(ParameterSet& p, bool quick) const override {
    declare_cell_scene_parameters(p, CellSceneKind::parachute, quick);
    use_implicit_viscosity_by_default(p);
    declare_cell_run_parameters(p, quick ? "0.002" : "0.025", quick ? "0.001,0.002" : "0.005,0.015,0.025",
                                quick ? "1e-4" : "2.5e-4");
    p.set_default("snapshots", "false");
    for (const std::string& set : cell_parameter_sets()) {
      const bool thesis = set == "thesis";
      p.declare_real_list(set + ".sweep",
                          quick ? (thesis ? d_.thesis_quick : d_.physiological_quick)
                                : (thesis ? d_.thesis_values : d_.physiological_values),
                          d_.unit, "values of " + set + "." + d_.parameter + ", one run each (" + d_.figures + ")",
                          0.0, false);
      p.declare_real(set + ".sweep_reference", thesis ? d_.thesis_reference : d_.physiological_reference, d_.unit,
                     "the value of " + set + "." + d_.parameter + " the velocity ratios refer to (one of the sweep)",
                     0.0, false);
    }
    declare_cell_checks(p, quick);
    declare_check(p, velocity_ratio_check, quick);
  }

  void validate(const ParameterSet& p) const override {
    cell_run_options(p, "check");
    for (const std::string& set : chosen_parameter_sets(p)) {
      const std::vector<double> values = p.real_list(set + ".sweep");
      if (std::find(values.begin(), values.end(), p.real(set + ".sweep_reference")) == values.end())
        throw InputError("parameter '" + set + ".sweep_reference' = " + number(p.real(set + ".sweep_reference")) +
                         ": not one of " + set + ".sweep; allowed: one of its values");
      for (double v : values) {
        estimated_work(make_cell_scene(CellSceneKind::parachute, set, with_value(p, set, v)), p.real("end_time"),
                       where(set, v));
      }
    }
  }

  std::vector<Check> run(const ParameterSet& p, const RunContext& context) const override {
    OutputDirectory out(context.output_directory);
    struct Planned {
      std::string set, tag;
      double value;
    };
    std::vector<Planned> plan;
    std::vector<PlannedCellRun> runs_planned;
    for (const std::string& set : chosen_parameter_sets(p))
      for (double v : p.real_list(set + ".sweep")) {
        CellScene scene = make_cell_scene(CellSceneKind::parachute, set, with_value(p, set, v));
        const double work = estimated_work(scene, p.real("end_time"), where(set, v));
        const std::string tag = set + "_" + d_.parameter + "_" + number(v);
        plan.push_back({set, tag, v});
        runs_planned.push_back({std::move(scene), cell_run_options(p, tag), work});
      }
    // The values are independent runs: over MPI ranks, each rank runs its share.
    Checkpoints checkpoints(out, context.checkpoints);
    const std::vector<CellRunResult> runs = run_cell_scenes(std::move(runs_planned), checkpoints, out, context, name());
    if (context.rank != 0) return {};  // rank 0 writes what collects the runs

    Verdict verdict(p, name());
    for (const CellRunResult& r : runs) {
      check_cell_run(verdict, r);
      verdict.add(velocity_ratio_check, r.tag, r.history.back().velocity_ratio());
    }
    const std::vector<Check> checks = verdict.checks();
    Hdf5File h5 = results_file(out, *this, p, context);
    for (const CellRunResult& r : runs) write_cell_run(h5, r);
    write_checks(h5, checks);
    h5.close();

    // The reference run of each set, for the thesis's velocity ratio.
    auto reference_velocity = [&](const std::string& set) {
      for (std::size_t k = 0; k < plan.size(); ++k)
        if (plan[k].set == set && plan[k].value == p.real(set + ".sweep_reference")) return runs[k].history.back().u_cell;
      return 0.0;
    };
    Table sweep({"set", d_.parameter + (d_.unit.empty() ? "" : " [" + d_.unit + "]"), "U_cell [mm/s]",
                 "U_cell/U_cell(ref)", "U_mean [mm/s]", "U_cell/U_mean", "DI (extents)", "DI (axes)", "parachute",
                 "steady change"});
    nlohmann::json summary = summary_head(*this, p, context);
    summary["swept_parameter"] = d_.parameter;
    summary["thesis_figures"] = d_.figures;
    for (std::size_t k = 0; k < runs.size(); ++k) {
      const CellDiagnostics& end = runs[k].history.back();
      const double ratio = end.u_cell / reference_velocity(plan[k].set);
      sweep.add_row({plan[k].set, number(plan[k].value), Table::fixed(end.u_cell * 1e3, 4), Table::fixed(ratio, 3),
                     Table::fixed(end.u_mean * 1e3, 4), Table::fixed(end.velocity_ratio(), 3),
                     Table::fixed(end.di_extents, 3), Table::fixed(end.di_axes, 3), runs[k].parachute ? "yes" : "no",
                     Table::scientific(runs[k].steady_change, 2)});
      nlohmann::json j = cell_run_json(runs[k]);
      j["value"] = plan[k].value;
      j["velocity_ratio_to_reference"] = ratio;
      summary["runs"].push_back(j);
    }
    summary["units"] = {{"value", d_.unit.empty() ? "1" : d_.unit}, {"u_cell_m_per_s", "m/s"}};
    summary["checks"] = checks_json(checks);
    out.write_text("summary.json", summary.dump(2) + "\n");
    write_checks(out, checks);
    const Table groups = cell_groups_table(runs), outcome = cell_outcome_table(runs);
    out.write_table("sweep", sweep, name() + ": steady cell velocity and shape against " + d_.parameter + " (" +
                                        d_.figures + ")");
    out.write_table("groups", groups, name() + ": parameters and dimensionless groups of each run");
    out.write_table("outcome", outcome, name() + ": drifts, leaks, steady state, shape and cost of each run");
    std::cout << sweep.text() << "\n" << outcome.text() << "\n"
              << "results in " << out.root() << ": summary.json, results.h5, tables/" << "\n";
    checkpoints.remove_all();
    return checks;
  }

  bool restartable() const override { return true; }
  bool distributed() const override { return true; }  // the values over the ranks

 private:
  std::string where(const std::string& set, double value) const {
    return set + " set, " + d_.parameter + " = " + number(value);
  }
  ParameterSet with_value(const ParameterSet& p, const std::string& set, double value) const {
    ParameterSet q = p;
    q.set(set + "." + d_.parameter, number(value));
    return q;
  }
  SweepDefinition d_;
};

}  // namespace

std::unique_ptr<Study> make_parachute_stiffness_study() {
  return std::make_unique<ParachuteSweepStudy>(SweepDefinition{
      "parachute-stiffness",
      "the parachute at three membrane moduli (thesis figs. 4-10, 4-11: k = 8e2, 8e3, 8e4 N/m^2 at 0.5 um): "
      "shapes and velocity ratios, both parameter sets",
      "membrane_modulus", "N/m", "thesis figs. 4-10 and 4-11",
      "4e-4,4e-3,4e-2", "5e-7,5e-6,5e-5", "4e-3,4e-2", "5e-6,5e-5", "4e-3", "5e-6"});
}

std::unique_ptr<Study> make_parachute_density_ratio_study() {
  return std::make_unique<ParachuteSweepStudy>(SweepDefinition{
      "parachute-density-ratio",
      "the parachute at cytoplasm/plasma density ratios 0.7, 1, 1.5 (thesis figs. 4-12, 4-13), both parameter sets",
      "density_ratio", "", "thesis figs. 4-12 and 4-13",
      "0.7,1,1.5", "0.7,1.05,1.5", "1,1.5", "1.05,1.5", "1", "1.05"});
}

std::unique_ptr<Study> make_parachute_viscosity_ratio_study() {
  return std::make_unique<ParachuteSweepStudy>(SweepDefinition{
      "parachute-viscosity-ratio",
      "the parachute at cytoplasm/plasma viscosity ratios (thesis figs. 4-14, 4-15), both parameter sets",
      "viscosity_ratio", "", "thesis figs. 4-14 and 4-15",
      "0.5,1,2", "1,2.5,5", "1,2", "1,5", "1", "5"});
}

}  // namespace studies
