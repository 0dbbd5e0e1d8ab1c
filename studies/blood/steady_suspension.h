// What a suspension run found once steady (docs/physics.md section 3, "Suspensions"), shared by
// the suspension studies: each quantity averaged over the windows at the end of the run
// (studies/scenes/suspension_run.h), the in-vitro laws at a tube of the channel's width and the
// run's discharge hematocrit (studies/blood/blood_laws.h), the checks every suspension run makes,
// and their tables.
#pragma once

#include <map>
#include <nlohmann/json.hpp>
#include <string>

#include "studies/harness/check.h"
#include "studies/harness/output_directory.h"
#include "studies/harness/parameters.h"
#include "studies/harness/study.h"
#include "studies/harness/table.h"
#include "studies/scenes/suspension_run.h"

namespace studies {

// Declares windows and averaging_time, and the checks of every suspension run: those of the cell
// model (studies/scenes/cell_run.h) and the relative viscosity above 1, H_T / H_D below 1, a
// cell-free layer of a spacing, the viscosity's spread and change over the windows.
void declare_suspension_averaging(ParameterSet& parameters, bool quick);
// Refuses windows that hold fewer than two diagnostics, or span more than the run.
void validate_suspension_averaging(const ParameterSet& parameters);

struct SteadySuspension {
  // relative_viscosity, tube_over_discharge, tube_hematocrit, discharge_hematocrit,
  // cell_free_layer (m), flow_rate (m^2/s)
  std::map<std::string, WindowAverage> averages;
  double diameter_um = 0.0, in_vitro_viscosity = 0.0, in_vitro_tube_over_discharge = 0.0;
  const WindowAverage& operator[](const std::string& name) const { return averages.at(name); }
};
SteadySuspension steady_suspension(const SuspensionRunResult& run, const ParameterSet& parameters);

// Every run of a suspension study found steady: each run's averages, its checks added to the
// verdict, its entry in summary["runs"] with the hematocrit it was asked for, and the tables of
// the averages and of the runs beside the laws.
struct SuspensionFindings {
  std::vector<SteadySuspension> steady;  // of each run, in order
  Table steady_table, laws_table;
};
SuspensionFindings find_steady_suspensions(const std::vector<SuspensionRunResult>& runs,
                                           const std::vector<double>& target_hematocrits,
                                           const ParameterSet& parameters, Verdict& verdict, nlohmann::json& summary);

// Writes results.h5 (every run and the checks), summary.json (with the averaging and the checks)
// and tables/ (steady, laws, cost, checks), each table's caption beginning with `what`.
void write_suspension_results(const OutputDirectory& out, const Study& study, const ParameterSet& parameters,
                              const RunContext& context, const std::vector<SuspensionRunResult>& runs,
                              const SuspensionFindings& findings, const std::vector<Check>& checks,
                              nlohmann::json summary, const std::string& what);

}  // namespace studies
