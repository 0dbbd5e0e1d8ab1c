// The suspension study end to end: the quick suspension passes its checks, with every membrane a
// closed polyline of its own in the VTK snapshots (the cell as cell data), the time series in
// results.h5 and the laws beside the channel's values in summary.json; bad windows are refused
// naming the parameter.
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
#include "tests/studies/harness/hdf5_read.h"
#include "tests/studies/harness/rbc_study_command.h"

namespace {

using namespace rbc_study_test;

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
