#include "studies/blood/steady_suspension.h"

#include <cmath>

#include "studies/blood/blood_laws.h"
#include "studies/harness/input_error.h"
#include "studies/harness/provenance.h"
#include "studies/scenes/cell_run.h"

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
const CheckDefinition viscosity_steady_check{
    "viscosity_change", "|last window less first| of the relative apparent viscosity, over its mean", "",
    BoundKind::at_most, "0.03", "0.5", "the mean over the windows",
    "a steady state: no trend across the windows beyond the uncertainty asked of them; the quick run is not "
    "steady"};

// The averaged quantities, by name, and their unit in the tables.
struct Averaged {
  std::string name, unit;
  double (*quantity)(const SuspensionDiagnostics&);
  double scale;  // to the table's unit
};
const std::vector<Averaged>& averaged_quantities() {
  static const std::vector<Averaged> list = {
      {"relative_viscosity", "", [](const SuspensionDiagnostics& d) { return d.relative_viscosity; }, 1.0},
      {"tube_over_discharge", "", [](const SuspensionDiagnostics& d) { return d.tube_over_discharge(); }, 1.0},
      {"tube_hematocrit", "", [](const SuspensionDiagnostics& d) { return d.tube_hematocrit; }, 1.0},
      {"discharge_hematocrit", "", [](const SuspensionDiagnostics& d) { return d.discharge_hematocrit; }, 1.0},
      {"cell_free_layer", "um", [](const SuspensionDiagnostics& d) { return d.cell_free_layer; }, 1e6},
      {"flow_rate", "um^2/ms", [](const SuspensionDiagnostics& d) { return d.flow_rate; }, 1e9}};
  return list;
}

}  // namespace

void declare_suspension_averaging(ParameterSet& p, bool quick) {
  p.declare_integer("windows", quick ? "2" : "4", "equal windows at the end of the run the averages are taken over",
                    2, 1000);
  p.declare_real("averaging_time", quick ? "0.002" : "0.02", "s",
                 "the time the windows span together, ending at end_time", 0.0, false);
  declare_cell_checks(p, quick);
  for (const CheckDefinition* d : {&viscosity_check, &fahraeus_check, &cell_free_layer_check, &uncertainty_check,
                                   &viscosity_steady_check})
    declare_check(p, *d, quick);
}

void validate_suspension_averaging(const ParameterSet& p) {
  if (p.real("averaging_time") > p.real("end_time"))
    throw InputError("parameter 'averaging_time' = " + p.text("averaging_time") + " s is longer than end_time = " +
                     p.text("end_time") + " s; allowed: at most end_time");
  if (p.real("averaging_time") / p.integer("windows") < 2.0 * p.real("diagnostics_interval"))
    throw InputError("parameter 'windows' = " + p.text("windows") + ": windows of " +
                     std::to_string(p.real("averaging_time") / p.integer("windows")) +
                     " s hold fewer than two diagnostics at diagnostics_interval = " + p.text("diagnostics_interval") +
                     " s; allowed: at most averaging_time / (2 diagnostics_interval)");
}

SteadySuspension steady_suspension(const SuspensionRunResult& run, const ParameterSet& p) {
  SteadySuspension s;
  const double span = p.real("averaging_time");
  const int windows = static_cast<int>(p.integer("windows"));
  for (const Averaged& a : averaged_quantities())
    s.averages[a.name] = window_average(run.history, a.quantity, span, windows);
  s.diameter_um = run.width * 1e6;
  const double h_d = s["discharge_hematocrit"].mean;
  s.in_vitro_viscosity = pries_1992_relative_viscosity(s.diameter_um, h_d);
  s.in_vitro_tube_over_discharge = pries_1990_tube_over_discharge(s.diameter_um, h_d);
  return s;
}

namespace {

void check_suspension_run(Verdict& verdict, const SuspensionRunResult& r, const SteadySuspension& s, double spacing) {
  check_cell_model(verdict, r.tag, r.max_area_drift, r.max_perimeter_drift, r.max_leaked, r.self_crossings);
  const WindowAverage &mu = s["relative_viscosity"], &fahraeus = s["tube_over_discharge"];
  verdict.add(viscosity_check, r.tag, mu.mean * (1.0 - mu.spread));
  verdict.add(fahraeus_check, r.tag, fahraeus.mean * (1.0 + fahraeus.spread));
  verdict.add(cell_free_layer_check, r.tag, s["cell_free_layer"].mean / spacing);
  verdict.add(uncertainty_check, r.tag, mu.spread);
  verdict.add(viscosity_steady_check, r.tag, std::abs(mu.change));
}

void add_steady_json(nlohmann::json& j, const SteadySuspension& s) {
  for (const auto& [name, w] : s.averages)
    j["steady"][name] = {{"mean", number_or_null(w.mean)},
                         {"spread", number_or_null(w.spread)},
                         {"change", number_or_null(w.change)},
                         {"window_means", w.window_means},
                         {"from_s", w.start}};
  const double mu = s["relative_viscosity"].mean, fahraeus = s["tube_over_discharge"].mean;
  j["in_vitro"] = {{"diameter_um", s.diameter_um},
                   {"discharge_hematocrit", number_or_null(s["discharge_hematocrit"].mean)},
                   {"relative_viscosity_pries_1992", number_or_null(s.in_vitro_viscosity)},
                   {"tube_over_discharge_pries_1990", number_or_null(s.in_vitro_tube_over_discharge)},
                   {"relative_viscosity_ratio", number_or_null(mu / s.in_vitro_viscosity)},
                   {"tube_over_discharge_ratio", number_or_null(fahraeus / s.in_vitro_tube_over_discharge)}};
}

Table steady_table() { return Table({"run", "quantity", "mean", "spread", "change", "window means"}); }

void add_steady_rows(Table& table, const SuspensionRunResult& r, const SteadySuspension& s) {
  for (const Averaged& a : averaged_quantities()) {
    const WindowAverage& w = s[a.name];
    std::string means;
    for (double m : w.window_means) means += (means.empty() ? "" : ", ") + Table::fixed(m * a.scale, 4);
    table.add_row({r.tag, a.name + (a.unit.empty() ? "" : " [" + a.unit + "]"), Table::fixed(w.mean * a.scale, 4),
                   Table::fixed(w.spread, 4), Table::fixed(w.change, 4), means});
  }
}

Table laws_table() {
  return Table({"run", "W [um]", "H_T", "H_D", "mu_rel", "in vitro mu_rel (Pries 1992)", "ratio", "H_T/H_D",
                "in vitro H_T/H_D (Pries 1990)", "ratio", "cell-free layer [um]"});
}

void add_laws_row(Table& table, const SuspensionRunResult& r, const SteadySuspension& s) {
  const double mu = s["relative_viscosity"].mean, fahraeus = s["tube_over_discharge"].mean;
  table.add_row({r.tag, Table::fixed(s.diameter_um, 1), Table::fixed(s["tube_hematocrit"].mean, 3),
                 Table::fixed(s["discharge_hematocrit"].mean, 3), Table::fixed(mu, 3),
                 Table::fixed(s.in_vitro_viscosity, 3), Table::fixed(mu / s.in_vitro_viscosity, 3),
                 Table::fixed(fahraeus, 3), Table::fixed(s.in_vitro_tube_over_discharge, 3),
                 Table::fixed(fahraeus / s.in_vitro_tube_over_discharge, 3),
                 Table::fixed(s["cell_free_layer"].mean * 1e6, 2)});
}

Table suspension_cost_table(const std::vector<SuspensionRunResult>& runs) {
  Table t({"run", "W x L [um]", "cells", "H placed", "particles", "max |area drift|", "max |L/L0 - 1|", "leaked",
           "steps", "wall [s]", "particle-steps/s"});
  for (const SuspensionRunResult& r : runs)
    t.add_row({r.tag, Table::fixed(r.width * 1e6, 1) + " x " + Table::fixed(r.period * 1e6, 1),
               std::to_string(r.cells), Table::fixed(r.hematocrit, 3), std::to_string(r.particles),
               Table::scientific(r.max_area_drift, 2), Table::scientific(r.max_perimeter_drift, 2),
               std::to_string(r.max_leaked), std::to_string(r.steps), Table::fixed(r.wall_time, 1),
               Table::scientific(double(r.particles) * double(r.steps) / r.wall_time, 2)});
  return t;
}

}  // namespace

SuspensionFindings find_steady_suspensions(const std::vector<SuspensionRunResult>& runs,
                                           const std::vector<double>& target_hematocrits, const ParameterSet& p,
                                           Verdict& verdict, nlohmann::json& summary) {
  SuspensionFindings f{{}, steady_table(), laws_table()};
  for (std::size_t k = 0; k < runs.size(); ++k) {
    const SuspensionRunResult& r = runs[k];
    f.steady.push_back(steady_suspension(r, p));
    check_suspension_run(verdict, r, f.steady[k], p.real("spacing"));
    nlohmann::json j = suspension_run_json(r);
    add_steady_json(j, f.steady[k]);
    j["target_hematocrit"] = target_hematocrits.at(k);
    summary["runs"].push_back(j);
    add_steady_rows(f.steady_table, r, f.steady[k]);
    add_laws_row(f.laws_table, r, f.steady[k]);
  }
  return f;
}

void write_suspension_results(const OutputDirectory& out, const Study& study, const ParameterSet& p,
                              const RunContext& context, const std::vector<SuspensionRunResult>& runs,
                              const SuspensionFindings& findings, const std::vector<Check>& checks,
                              nlohmann::json summary, const std::string& what) {
  Hdf5File h5 = results_file(out, study, p, context);
  for (const SuspensionRunResult& r : runs) write_suspension_run(h5, r);
  write_checks(h5, checks);
  h5.close();

  summary["windows"] = p.integer("windows");
  summary["averaging_time_s"] = p.real("averaging_time");
  summary["checks"] = checks_json(checks);
  summary["units"] = {{"time_s", "s"}, {"width_m", "m"}, {"flow_rate_m2_per_s", "m^2/s per unit depth"}};
  out.write_text("summary.json", summary.dump(2) + "\n");
  out.write_table("steady", findings.steady_table, what + ": the averages over the steady windows, their spread and change");
  out.write_table("laws", findings.laws_table, what + ": each run beside the in-vitro laws of a tube of its width");
  out.write_table("cost", suspension_cost_table(runs), what + ": cells, particles, drifts and cost of each run");
  write_checks(out, checks);
}

}  // namespace studies
