// Study `suspension` (docs/physics.md section 3, "Suspensions"): red cells at a hematocrit in a
// straight periodic channel, carried by the set's driving. Over time: the flow rate and the
// relative apparent viscosity against the plasma alone (exact), the tube and discharge hematocrits
// and the cell-free layer at each wall; averaged over equal windows at the end of the run, their
// spread over the windows the uncertainty; beside them the in-vitro laws of tubes of the same
// diameter (Pries et al. 1990, 1992), which a 2D channel is not (docs/verification/blood.md).
#include <cmath>
#include <iostream>
#include <map>
#include <nlohmann/json.hpp>

#include "studies/blood/blood_laws.h"
#include "studies/harness/input_error.h"
#include "studies/harness/provenance.h"
#include "studies/harness/study.h"
#include "studies/harness/table.h"
#include "studies/scenes/cell_run.h"
#include "studies/scenes/suspension_run.h"
#include "studies/scenes/suspension_scene.h"

namespace studies {

namespace {

const CheckDefinition viscosity_check{
    "relative_viscosity", "relative apparent viscosity Q_plasma / Q, mean over the windows less its spread", "",
    BoundKind::at_least, "1", "1", "the plasma alone at the same driving (plane Poiseuille flow, exact)",
    "cells add dissipation: a suspension at the same driving flows slower than its plasma, in every measurement of "
    "blood (Pries et al. 1992)"};
const CheckDefinition fahraeus_check{
    "tube_over_discharge", "H_T / H_D, mean over the windows plus its spread", "", BoundKind::at_most, "1", "1",
    "the discharge hematocrit of the same run",
    "the Fåhræus effect: cells crowd to the faster centre, so that they leave the channel at a higher hematocrit "
    "than it holds (Pries et al. 1990)"};
const CheckDefinition cell_free_layer_check{
    "cell_free_layer", "the cell-free layer at the walls, mean over the windows, in particle spacings", "",
    BoundKind::at_least, "1", "1", "the particle spacing",
    "the plasma layer between the walls and the cells' outer edge (Bagchi 2007, Fedosov et al. 2010): at least one "
    "row of plasma particles, or the particles do not resolve it"};
const CheckDefinition uncertainty_check{
    "viscosity_uncertainty", "spread of the relative apparent viscosity over the windows, over its mean", "",
    BoundKind::at_most, "0.03", "0.5", "the mean over the windows",
    "the uncertainty a comparison with the in-vitro laws needs (they differ by 10-20% between 10 and 20 um); the "
    "quick run, a few milliseconds from rest, is not steady and states only that the windows are measured"};
const CheckDefinition steady_check{
    "viscosity_change", "|last window less first| of the relative apparent viscosity, over its mean", "",
    BoundKind::at_most, "0.03", "0.5", "the mean over the windows",
    "a steady state: no trend across the windows beyond the uncertainty asked of them; the quick run is not "
    "steady"};

// The averaged quantities, by name.
double relative_viscosity(const SuspensionDiagnostics& d) { return d.relative_viscosity; }
double tube_over_discharge(const SuspensionDiagnostics& d) { return d.tube_over_discharge(); }
double tube_hematocrit(const SuspensionDiagnostics& d) { return d.tube_hematocrit; }
double discharge_hematocrit(const SuspensionDiagnostics& d) { return d.discharge_hematocrit; }
double cell_free_layer(const SuspensionDiagnostics& d) { return d.cell_free_layer; }
double flow_rate(const SuspensionDiagnostics& d) { return d.flow_rate; }

struct Averaged {
  std::string name, unit;
  double (*quantity)(const SuspensionDiagnostics&);
  double scale;  // to the table's unit
};
const std::vector<Averaged>& averaged_quantities() {
  static const std::vector<Averaged> list = {
      {"relative_viscosity", "", relative_viscosity, 1.0},
      {"tube_over_discharge", "", tube_over_discharge, 1.0},
      {"tube_hematocrit", "", tube_hematocrit, 1.0},
      {"discharge_hematocrit", "", discharge_hematocrit, 1.0},
      {"cell_free_layer", "um", cell_free_layer, 1e6},
      {"flow_rate", "um^2/ms", flow_rate, 1e9}};
  return list;
}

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
    // The relative viscosity of the 20 um channel at H = 0.3 rises from rest to a plateau by
    // about 8 ms, then fluctuates by a few per cent (docs/verification/blood.md): four windows of
    // 5 ms after 10 ms.
    declare_cell_run_parameters(p, quick ? "0.005" : "0.03", quick ? "0.0025,0.005" : "0.01,0.02,0.03",
                                quick ? "5e-5" : "1e-4");
    p.declare_integer("windows", quick ? "2" : "4", "equal windows at the end of the run the averages are taken over",
                      2, 1000);
    p.declare_real("averaging_time", quick ? "0.002" : "0.02", "s",
                   "the time the windows span together, ending at end_time", 0.0, false);
    declare_cell_checks(p, quick);
    for (const CheckDefinition* d :
         {&viscosity_check, &fahraeus_check, &cell_free_layer_check, &uncertainty_check, &steady_check})
      declare_check(p, *d, quick);
  }

  void validate(const ParameterSet& p) const override {
    options_of(p, "check");
    if (p.real("averaging_time") > p.real("end_time"))
      throw InputError("parameter 'averaging_time' = " + p.text("averaging_time") + " s is longer than end_time = " +
                       p.text("end_time") + " s; allowed: at most end_time");
    if (p.real("averaging_time") / p.integer("windows") < 2.0 * p.real("diagnostics_interval"))
      throw InputError("parameter 'windows' = " + p.text("windows") + ": windows of " +
                       std::to_string(p.real("averaging_time") / p.integer("windows")) +
                       " s hold fewer than two diagnostics at diagnostics_interval = " + p.text("diagnostics_interval") +
                       " s; allowed: at most averaging_time / (2 diagnostics_interval)");
    for (const std::string& set : chosen_parameter_sets(p))
      estimated_work(make_suspension_scene(set, p), p.real("end_time"), set + " parameter set");
  }

  std::vector<Check> run(const ParameterSet& p, const RunContext& context) const override {
    OutputDirectory out(context.output_directory);
    std::vector<PlannedSuspensionRun> plan;
    for (const std::string& set : chosen_parameter_sets(p)) {
      SuspensionScene scene = make_suspension_scene(set, p);
      const double work = estimated_work(scene, p.real("end_time"), set + " parameter set");
      plan.push_back({std::move(scene), options_of(p, set), work});
    }
    Checkpoints checkpoints(out, context.checkpoints);
    const std::vector<SuspensionRunResult> runs =
        run_suspension_scenes(std::move(plan), checkpoints, out, context, name());
    if (context.rank != 0) return {};

    const double span = p.real("averaging_time");
    const int windows = static_cast<int>(p.integer("windows"));
    const double spacing = p.real("spacing");
    Verdict verdict(p, name());
    nlohmann::json summary = summary_head(*this, p, context);
    Table steady({"set", "quantity", "mean", "spread", "change", "window means"});
    Table laws({"set", "W [um]", "H_T", "H_D", "mu_rel", "in vitro mu_rel (Pries 1992)", "ratio", "H_T/H_D",
                "in vitro H_T/H_D (Pries 1990)", "ratio", "cell-free layer [um]"});
    for (const SuspensionRunResult& r : runs) {
      check_cell_model(verdict, r.tag, r.max_area_drift, r.max_perimeter_drift, r.max_leaked, r.self_crossings);
      nlohmann::json j = suspension_run_json(r);
      std::map<std::string, WindowAverage> averages;
      for (const Averaged& a : averaged_quantities()) {
        const WindowAverage w = window_average(r.history, a.quantity, span, windows);
        averages[a.name] = w;
        std::string means;
        for (double m : w.window_means) means += (means.empty() ? "" : ", ") + Table::fixed(m * a.scale, 4);
        steady.add_row({r.set, a.name + (a.unit.empty() ? "" : " [" + a.unit + "]"), Table::fixed(w.mean * a.scale, 4),
                        Table::fixed(w.spread, 4), Table::fixed(w.change, 4), means});
        j["steady"][a.name] = {{"mean", number_or_null(w.mean)},
                               {"spread", number_or_null(w.spread)},
                               {"change", number_or_null(w.change)},
                               {"window_means", w.window_means},
                               {"from_s", w.start}};
      }
      const WindowAverage& mu = averages["relative_viscosity"];
      const WindowAverage& fahraeus = averages["tube_over_discharge"];
      verdict.add(viscosity_check, r.tag, mu.mean * (1.0 - mu.spread));
      verdict.add(fahraeus_check, r.tag, fahraeus.mean * (1.0 + fahraeus.spread));
      verdict.add(cell_free_layer_check, r.tag, averages["cell_free_layer"].mean / spacing);
      verdict.add(uncertainty_check, r.tag, mu.spread);
      verdict.add(steady_check, r.tag, std::abs(mu.change));

      // The in-vitro laws at a tube of the channel's width and the run's hematocrits.
      const double d_um = r.width * 1e6, h_d = averages["discharge_hematocrit"].mean;
      const double mu_vitro = pries_1992_relative_viscosity(d_um, h_d);
      const double fahraeus_vitro = pries_1990_tube_over_discharge(d_um, h_d);
      j["in_vitro"] = {{"diameter_um", d_um},
                       {"discharge_hematocrit", h_d},
                       {"relative_viscosity_pries_1992", mu_vitro},
                       {"tube_over_discharge_pries_1990", fahraeus_vitro},
                       {"relative_viscosity_ratio", mu.mean / mu_vitro},
                       {"tube_over_discharge_ratio", fahraeus.mean / fahraeus_vitro}};
      laws.add_row({r.set, Table::fixed(d_um, 1), Table::fixed(averages["tube_hematocrit"].mean, 3),
                    Table::fixed(h_d, 3), Table::fixed(mu.mean, 3), Table::fixed(mu_vitro, 3),
                    Table::fixed(mu.mean / mu_vitro, 3), Table::fixed(fahraeus.mean, 3), Table::fixed(fahraeus_vitro, 3),
                    Table::fixed(fahraeus.mean / fahraeus_vitro, 3),
                    Table::fixed(averages["cell_free_layer"].mean * 1e6, 2)});
      summary["runs"].push_back(j);
    }
    const std::vector<Check> checks = verdict.checks();
    Hdf5File h5 = results_file(out, *this, p, context);
    for (const SuspensionRunResult& r : runs) write_suspension_run(h5, r);
    write_checks(h5, checks);
    h5.close();

    summary["windows"] = windows;
    summary["averaging_time_s"] = span;
    summary["checks"] = checks_json(checks);
    summary["units"] = {{"time_s", "s"}, {"width_m", "m"}, {"flow_rate_m2_per_s", "m^2/s per unit depth"}};
    out.write_text("summary.json", summary.dump(2) + "\n");
    out.write_table("steady", steady, "suspension: the averages over the steady windows, their spread and change");
    out.write_table("laws", laws, "suspension: the 2D channel beside the in-vitro laws of a tube of its width");
    out.write_table("cost", cost_table(runs), "suspension: cells, particles, drifts and cost of each run");
    write_checks(out, checks);
    std::cout << laws.text() << "\n" << steady.text() << "\n"
              << "results in " << out.root() << ": summary.json, results.h5, tables/"
              << (p.flag("snapshots") ? ", vtk/ (open vtk/*.pvd in ParaView)" : "") << "\n";
    checkpoints.remove_all();
    return checks;
  }

  bool restartable() const override { return true; }
  bool distributed() const override { return true; }  // the parameter sets over the ranks

 private:
  static SuspensionRunOptions options_of(const ParameterSet& p, const std::string& tag) {
    const CellRunOptions cell = cell_run_options(p, tag);
    SuspensionRunOptions o;
    o.end_time = cell.end_time;
    o.snapshot_times = cell.snapshot_times;
    o.diagnostics_interval = cell.diagnostics_interval;
    o.snapshots = cell.snapshots;
    o.tag = tag;
    return o;
  }

  static Table cost_table(const std::vector<SuspensionRunResult>& runs) {
    Table t({"set", "W x L [um]", "cells", "H placed", "particles", "max |area drift|", "max |L/L0 - 1|", "leaked",
             "steps", "wall [s]", "particle-steps/s"});
    for (const SuspensionRunResult& r : runs)
      t.add_row({r.set, Table::fixed(r.width * 1e6, 1) + " x " + Table::fixed(r.period * 1e6, 1),
                 std::to_string(r.cells), Table::fixed(r.hematocrit, 3), std::to_string(r.particles),
                 Table::scientific(r.max_area_drift, 2), Table::scientific(r.max_perimeter_drift, 2),
                 std::to_string(r.max_leaked), std::to_string(r.steps), Table::fixed(r.wall_time, 1),
                 Table::scientific(double(r.particles) * double(r.steps) / r.wall_time, 2)});
    return t;
  }
};

}  // namespace

std::unique_ptr<Study> make_suspension_study() { return std::make_unique<SuspensionStudy>(); }

}  // namespace studies
