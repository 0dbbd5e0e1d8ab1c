// The suspension study and what it stands on: the in-vitro laws give their published values; the
// window averages are the means of the samples in each window, their spread and change; the quick
// suspension passes its checks, with every membrane a closed polyline of its own in the VTK
// snapshots (the cell as cell data), the time series in results.h5 and the laws beside the
// channel's values in summary.json; bad windows are refused naming the parameter.
#include <gtest/gtest.h>
#include <vtkCellData.h>
#include <vtkIdTypeArray.h>
#include <vtkPolyData.h>
#include <vtkSmartPointer.h>
#include <vtkXMLPolyDataReader.h>

#include <cmath>
#include <fstream>
#include <nlohmann/json.hpp>

#include "studies/blood/blood_laws.h"
#include "studies/scenes/suspension_run.h"
#include "tests/studies/harness/hdf5_read.h"
#include "tests/studies/harness/rbc_study_command.h"

namespace {

using namespace rbc_study_test;

TEST(BloodLaws, InVitroLawsGiveTheirPublishedValues) {
  // Pries et al. 1992 at H_D = 0.45: 1.47 (5 um), 1.33 (10 um), 1.59 (20 um); 1 without cells.
  EXPECT_NEAR(studies::pries_1992_relative_viscosity(5.0, 0.45), 1.47, 0.005);
  EXPECT_NEAR(studies::pries_1992_relative_viscosity(10.0, 0.45), 1.33, 0.005);
  EXPECT_NEAR(studies::pries_1992_relative_viscosity(20.0, 0.45), 1.59, 0.005);
  EXPECT_DOUBLE_EQ(studies::pries_1992_relative_viscosity(20.0, 0.0), 1.0);
  EXPECT_GT(studies::pries_1992_relative_viscosity(20.0, 0.3), studies::pries_1992_relative_viscosity(20.0, 0.1));
  // Pries et al. 1990 at 10 um: 0.54, 0.59, 0.72 at H_D = 0.1, 0.2, 0.45.
  EXPECT_NEAR(studies::pries_1990_tube_over_discharge(10.0, 0.1), 0.54, 0.005);
  EXPECT_NEAR(studies::pries_1990_tube_over_discharge(10.0, 0.2), 0.59, 0.005);
  EXPECT_NEAR(studies::pries_1990_tube_over_discharge(10.0, 0.45), 0.72, 0.005);
}

TEST(WindowAverage, IsTheMeanOfEachWindowAndTheirSpreadAndChange) {
  // Samples every 1 ms to 10 ms of q = t (in ms); two windows over the last 4 ms: [6, 8] holds
  // 6, 7, 8 and [8, 10] holds 8, 9, 10, so the window means are 7 and 9.
  std::vector<studies::SuspensionDiagnostics> history;
  for (int k = 0; k <= 10; ++k) {
    studies::SuspensionDiagnostics d;
    d.time = k * 1e-3;
    d.relative_viscosity = k;
    history.push_back(d);
  }
  auto q = [](const studies::SuspensionDiagnostics& d) { return d.relative_viscosity; };
  const studies::WindowAverage a = studies::window_average(history, q, 4e-3, 2);
  ASSERT_EQ(a.window_means.size(), 2u);
  EXPECT_DOUBLE_EQ(a.window_means[0], 7.0);
  EXPECT_DOUBLE_EQ(a.window_means[1], 9.0);
  EXPECT_DOUBLE_EQ(a.mean, 8.0);
  EXPECT_DOUBLE_EQ(a.spread, 0.25);
  EXPECT_DOUBLE_EQ(a.change, 0.25);
  EXPECT_NEAR(a.start, 6e-3, 1e-15);
  // A steady quantity has neither spread nor change; a run shorter than the span, no average.
  auto one = [](const studies::SuspensionDiagnostics&) { return 2.0; };
  const studies::WindowAverage steady = studies::window_average(history, one, 8e-3, 4);
  EXPECT_DOUBLE_EQ(steady.mean, 2.0);
  EXPECT_DOUBLE_EQ(steady.spread, 0.0);
  EXPECT_DOUBLE_EQ(steady.change, 0.0);
  EXPECT_TRUE(std::isnan(studies::window_average(history, q, 11e-3, 2).mean));
}

vtkSmartPointer<vtkPolyData> read_poly_data(const std::string& path) {
  auto reader = vtkSmartPointer<vtkXMLPolyDataReader>::New();
  reader->SetFileName(path.c_str());
  reader->Update();
  return reader->GetOutput();
}

TEST(Suspension, QuickSuspensionPassesItsChecksWithEveryMembraneInTheSnapshots) {
  const std::string output = fresh_folder("suspension_quick");
  const Outcome o = rbc_study("run suspension --quick --no-plots --threads 1 --output " + output);
  ASSERT_EQ(o.exit_code, 0) << o.output;
  std::ifstream in(output + "/summary.json");
  const nlohmann::json s = nlohmann::json::parse(in);
  ASSERT_EQ(s["runs"].size(), 1u);
  const nlohmann::json& run = s["runs"][0];
  const std::size_t cells = run["cells"];
  EXPECT_GE(cells, 2u);
  EXPECT_NEAR(run["hematocrit"].get<double>(), 0.2, 0.1);
  const nlohmann::json& mu = run["steady"]["relative_viscosity"];
  ASSERT_EQ(mu["window_means"].size(), 2u);
  EXPECT_GT(mu["mean"].get<double>(), 1.0);
  EXPECT_NEAR(run["in_vitro"]["relative_viscosity_ratio"].get<double>(),
              mu["mean"].get<double>() / run["in_vitro"]["relative_viscosity_pries_1992"].get<double>(), 1e-12);
  EXPECT_NEAR(run["in_vitro"]["relative_viscosity_pries_1992"].get<double>(),
              studies::pries_1992_relative_viscosity(10.0, run["in_vitro"]["discharge_hematocrit"].get<double>()),
              1e-12);

  // Every membrane a closed polyline of its own, its cell index as cell data.
  const auto membranes = read_poly_data(output + "/vtk/physiological_t0_membranes.vtp");
  ASSERT_EQ(std::size_t(membranes->GetNumberOfLines()), cells);
  auto* cell = vtkIdTypeArray::SafeDownCast(membranes->GetCellData()->GetArray("cell"));
  ASSERT_NE(cell, nullptr);
  for (vtkIdType c = 0; c < vtkIdType(cells); ++c) EXPECT_EQ(cell->GetValue(c), c);
  EXPECT_EQ(std::size_t(membranes->GetNumberOfPoints()), std::size_t(run["membrane_particles"]));

  // The time series in results.h5, one sample per diagnostics interval from t = 0.
  const auto datasets = all_datasets(output + "/results.h5");
  ASSERT_TRUE(datasets.count("physiological/diagnostics/relative_viscosity"));
  const std::size_t samples = datasets.at("physiological/diagnostics/time").size();
  EXPECT_EQ(samples, std::size_t(std::lround(5e-3 / 5e-5)) + 1);
}

TEST(Suspension, WindowsThatCannotBeAveragedAreRefused) {
  for (const std::string bad : {"--set averaging_time=1", "--set windows=1", "--set windows=100"}) {
    const std::string output = fresh_folder("suspension_bad");
    const Outcome o = rbc_study("run suspension --quick --no-plots " + bad + " --output " + output);
    EXPECT_EQ(o.exit_code, 2) << bad << "\n" << o.output;
    EXPECT_NE(o.output.find(bad.substr(6, bad.find('=') - 6)), std::string::npos) << bad << "\n" << o.output;
  }
}

}  // namespace
