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
#include "studies/harness/parameters.h"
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

// Adds the run's checks to the verdict, where = the run's tag.
void check_suspension_run(Verdict& verdict, const SuspensionRunResult& run, const SteadySuspension& steady,
                          double spacing);

// summary.json's "steady" (each average with its spread, change and window means) and "in_vitro".
void add_steady_json(nlohmann::json& run_json, const SteadySuspension& steady);

// The tables: each average of each run with its windows; each run beside the laws.
Table steady_table();
void add_steady_rows(Table& table, const SuspensionRunResult& run, const SteadySuspension& steady);
Table laws_table();
void add_laws_row(Table& table, const SuspensionRunResult& run, const SteadySuspension& steady);
Table suspension_cost_table(const std::vector<SuspensionRunResult>& runs);

}  // namespace studies
