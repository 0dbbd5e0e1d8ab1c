// The finite-element and SUNDIALS studies end to end: bad input refused with exit code
// 2 and nothing written; probes written as probes.csv; one and two MPI ranks give the same
// probes; the quick studies reach their accuracy.
#include <gtest/gtest.h>
#include <sys/wait.h>
#include <vtkInformation.h>
#include <vtkPointData.h>
#include <vtkSmartPointer.h>
#include <vtkStreamingDemandDrivenPipeline.h>
#include <vtkUnstructuredGrid.h>
#include <vtkXMLUnstructuredGridReader.h>

#include <array>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>
#include <vector>

#include "tests/studies/harness/rbc_study_command.h"

namespace fs = std::filesystem;

namespace {

using namespace rbc_study_test;

std::string write_file(const std::string& name, const std::string& content) {
  const std::string path = (fs::path(::testing::TempDir()) / name).string();
  std::ofstream(path) << content;
  return path;
}

std::vector<std::array<double, 5>> read_probes(const std::string& path) {
  std::ifstream in(path);
  std::string line;
  std::getline(in, line);
  EXPECT_EQ(line, "x,y,u,v,p");
  std::vector<std::array<double, 5>> rows;
  while (std::getline(in, line)) {
    std::array<double, 5> row{};
    std::stringstream fields(line);
    std::string field;
    for (double& value : row) {
      std::getline(fields, field, ',');
      value = std::stod(field);
    }
    rows.push_back(row);
  }
  return rows;
}

const std::string probes_in_contraction =
    "x,y\n0,0\n2.5e-5,0\n1e-5,2e-6\n4.5e-5,-7e-6\n1.5e-5,-2.5e-6\n";  // the last on the throat's wall

const std::string contraction = "run contraction-reference --quick ";

INSTANTIATE_TEST_SUITE_P(
    FiniteElementStudies, RefusedInput,
    ::testing::Values(
        BadInput{"zero width", contraction + "--set wide_width=0", {"'wide_width'", "> 0"}},
        BadInput{"negative period", contraction + "--set period=-5e-5", {"'period'", "> 0"}},
        BadInput{"straight channel of zero width", "run channel-reference --set channel_width=0",
                 {"'channel_width'", "> 0"}},
        BadInput{"throat wider than the ends", contraction + "--set throat_width=2e-5",
                 {"throat_width", "wider than the ends"}},
        BadInput{"taper longer than the period", contraction + "--set taper_length=3e-5",
                 {"taper_length", "leaves no throat"}},
        BadInput{"velocity degree below 2", contraction + "--set degree=1", {"'degree'", ">= 2"}},
        BadInput{"negative tolerance", contraction + "--set linear_tolerance=-1e-12", {"'linear_tolerance'", "> 0"}},
        BadInput{"negative CVODE tolerance", "run startup-reference --set relative_tolerance=-1e-10",
                 {"'relative_tolerance'", "> 0"}},
        BadInput{"missing probe file", contraction + "--set probe_points=/nonexistent/probes.csv",
                 {"probe_points", "/nonexistent/probes.csv", "cannot open"}},
        BadInput{"probe file without header", contraction + "--set probe_points=" + write_file("no_header.csv", "0,0\n"),
                 {"probe_points", "header 'x,y'"}},
        BadInput{"malformed probe line", contraction + "--set probe_points=" + write_file("bad_line.csv", "x,y\n0,0\n1e-5;0\n"),
                 {"probe_points", "line 3", "1e-5;0"}},
        BadInput{"probe outside the fluid", contraction + "--set probe_points=" +
                                                write_file("outside.csv", "x,y\n0,0\n2.5e-5,4e-6\n3e-5,-1e-5\n"),
                 {"2 point(s) outside", "line 3", "(2.5e-05, 4e-06)", "line 4"}},
        BadInput{"too short a ladder", "run fem-convergence --set contraction_refinements=0,1",
                 {"contraction_refinements", "three levels"}}),
    bad_input_name);

TEST(FemStudies, ContractionReferenceWritesProbesSummaryAndVtu) {
  const std::string output = fresh_folder("fem_contraction");
  const std::string probes = write_file("probes.csv", probes_in_contraction);
  const Outcome o = rbc_study(contraction + "--set probe_points=" + probes + " --output " + output);
  ASSERT_EQ(o.exit_code, 0) << o.output;
  const auto rows = read_probes(output + "/probes.csv");
  ASSERT_EQ(rows.size(), 5u);
  EXPECT_GT(rows[1][2], rows[0][2]);                // faster in the throat than at the wide end
  EXPECT_NEAR(rows[4][2], 0.0, 1e-12 * rows[1][2]);  // no slip on the wall
  std::ifstream in(output + "/summary.json");
  const auto summary = nlohmann::json::parse(in);
  EXPECT_GT(summary["mean_flow_rate_m2_per_s"].get<double>(), 0.0);
  EXPECT_LT(summary["solver"]["final_newton_residual"].get<double>(), 1e-11);
  for (const char* file : {"results.h5", "vtk/solution.vtu", "vtk/solution.pvd"})
    EXPECT_TRUE(fs::exists(output + "/" + file)) << file;
  // The FE field opens with VTK's own reader (what ParaView uses): velocity and pressure.
  auto reader = vtkSmartPointer<vtkXMLUnstructuredGridReader>::New();
  reader->SetFileName((output + "/vtk/solution.vtu").c_str());
  reader->Update();
  vtkUnstructuredGrid* grid = reader->GetOutput();
  ASSERT_NE(grid, nullptr);
  EXPECT_GT(grid->GetNumberOfCells(), 0);
  ASSERT_NE(grid->GetPointData()->GetArray("velocity"), nullptr);
  EXPECT_EQ(grid->GetPointData()->GetArray("velocity")->GetNumberOfComponents(), 3);
  ASSERT_NE(grid->GetPointData()->GetArray("pressure"), nullptr);
  double range[2];
  grid->GetPointData()->GetArray("velocity")->GetRange(range, 0);
  EXPECT_NEAR(range[1], rows[1][2], 0.05 * rows[1][2]);  // the fastest flow is the throat centre's
  for (const auto& entry : fs::recursive_directory_iterator(output))
    EXPECT_NE(entry.path().extension(), ".part") << entry.path();
}

TEST(FemStudies, OneAndTwoMpiRanksGiveTheSameProbes) {
  const std::string probes = write_file("probes_ranks.csv", probes_in_contraction);
  const std::string one = fresh_folder("fem_one_rank"), two = fresh_folder("fem_two_ranks");
  for (const std::string solver : {"direct", "krylov"}) {
    const std::string arguments = contraction + "--set probe_points=" + probes + " --set solver=" + solver;
    const Outcome a = rbc_study(arguments + " --output " + one);
    ASSERT_EQ(a.exit_code, 0) << a.output;
    const Outcome b = rbc_study_on_two_ranks(arguments + " --output " + two);
    ASSERT_EQ(b.exit_code, 0) << b.output;
    std::ifstream in(two + "/summary.json");
    EXPECT_EQ(nlohmann::json::parse(in)["solver"]["mpi_ranks"].get<int>(), 2);
    const auto p1 = read_probes(one + "/probes.csv"), p2 = read_probes(two + "/probes.csv");
    ASSERT_EQ(p1.size(), p2.size());
    const double u_throat = p1[1][2];
    for (std::size_t i = 0; i < p1.size(); ++i) {
      EXPECT_NEAR(p1[i][2], p2[i][2], 1e-9 * u_throat) << solver << " probe " << i;
      EXPECT_NEAR(p1[i][3], p2[i][3], 1e-9 * u_throat) << solver << " probe " << i;
    }
  }
}

TEST(FemStudies, QuickFemConvergenceHoldsTheStraightChannelExactly) {
  const std::string output = fresh_folder("fem_fem_convergence");
  const Outcome o = rbc_study("run fem-convergence --quick --output " + output);
  ASSERT_EQ(o.exit_code, 0) << o.output;
  std::ifstream in(output + "/summary.json");
  const auto summary = nlohmann::json::parse(in);
  EXPECT_LT(summary["straight"]["max_velocity_error_over_U_max"].get<double>(), 1e-10);
  const auto& levels = summary["contraction"]["levels"];
  ASSERT_EQ(levels.size(), 3u);
  // Each level closer to the finest than the one before.
  EXPECT_LT(levels[1]["flow_rate_difference_to_finest_relative"].get<double>(),
            levels[0]["flow_rate_difference_to_finest_relative"].get<double>());
  for (const char* file : {"tables/straight.md", "tables/contraction.tex", "results.h5", "vtk/contraction_finest.pvd"})
    EXPECT_TRUE(fs::exists(output + "/" + file)) << file;
}

TEST(FemStudies, StartupReferenceMatchesTheSeries) {
  const std::string output = fresh_folder("fem_startup_reference");
  const Outcome o = rbc_study("run startup-reference --output " + output);
  ASSERT_EQ(o.exit_code, 0) << o.output;
  std::ifstream in(output + "/summary.json");
  const auto summary = nlohmann::json::parse(in);
  EXPECT_LT(summary["max_difference_to_series_over_U_ref"].get<double>(), 1e-8);
  for (const auto& c : summary["cases"])
    for (const auto& row : c["comparisons"])
      EXPECT_LT(row["max_difference_over_U_ref"].get<double>(), 1e-8) << c["case"];
  // The deal.II start-ups in the 2D channel: BDF2 at dt = 6.25e-4 s (measured 8.4e-5 and 2.1e-5
  // at the first time, 3e-9 and 5e-9 at t = l^2/nu).
  ASSERT_EQ(summary["finite_element_cases"].size(), 2u);
  for (const auto& c : summary["finite_element_cases"]) {
    EXPECT_LT(c["comparisons"].front()["max_difference_over_U_ref"].get<double>(), 2e-4) << c["case"];
    EXPECT_LT(c["comparisons"].back()["max_difference_over_U_ref"].get<double>(), 1e-7) << c["case"];
  }
  for (const char* file : {"vtk/fem_couette.pvd", "vtk/fem_couette_t4.vtu", "vtk/fem_poiseuille_t0.vtu"})
    EXPECT_TRUE(fs::exists(output + "/" + file)) << file;
  // VTK's reader reports each snapshot's time (its TimeValue): the comparison times, in seconds.
  const auto& couette = summary["finite_element_cases"][0];
  ASSERT_EQ(couette["case"], "fem_couette");
  const double gap = summary["parameters"]["gap"].get<double>();
  const double t_unit = gap * gap / summary["parameters"]["kinematic_viscosity"].get<double>();
  auto reader = vtkSmartPointer<vtkXMLUnstructuredGridReader>::New();
  reader->SetFileName((output + "/vtk/fem_couette_t4.vtu").c_str());
  reader->UpdateInformation();
  vtkInformation* information = reader->GetOutputInformation(0);
  ASSERT_TRUE(information->Has(vtkStreamingDemandDrivenPipeline::TIME_STEPS()));
  EXPECT_NEAR(information->Get(vtkStreamingDemandDrivenPipeline::TIME_STEPS())[0],
              couette["comparisons"][4]["time_over_viscous_time"].get<double>() * t_unit, 1e-12 * t_unit);
}

}  // namespace
