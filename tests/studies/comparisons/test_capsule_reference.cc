// Study `capsule-reference` end to end: a short run of the immersed-boundary
// capsule on two meshes writes its summary, results.h5, contours for ParaView and its table; the
// coarse mesh's shape is within a fraction of a micrometre of the finer one's and the capsule keeps
// its area to the leak measured; bad inputs are refused with exit code 2 and nothing written.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <string>
#include <utility>
#include <vector>

#include "tests/studies/harness/hdf5_read.h"
#include "tests/studies/harness/rbc_study_command.h"

namespace {

using namespace rbc_study_test;

const std::string short_run =
    "run capsule-reference --quick --set mesh_cells_across=6,8 --set end_time=0.004 "
    "--set snapshot_times=0.002,0.004 --set diagnostics_interval=1e-3 --no-plots --output ";

TEST(CapsuleReferenceStudy, AShortRunOnTwoMeshesWritesItsResultsAndConverges) {
  const std::string folder = fresh_folder("capsule_reference");
  const Outcome o = rbc_study(short_run + folder);
  ASSERT_EQ(o.exit_code, 0) << o.output;
  std::ifstream in(folder + "/summary.json");
  const nlohmann::json s = nlohmann::json::parse(in);
  ASSERT_EQ(s["runs"].size(), 2u);
  const auto& coarse = s["runs"][0];
  const auto& fine = s["runs"][1];
  EXPECT_EQ(coarse["set"], "physiological");
  EXPECT_LT(coarse["markers"].get<int>(), fine["markers"].get<int>());
  EXPECT_LT(fine["to_finest"]["hausdorff_m"].get<double>(), 1e-15) << "the finest is its own reference";
  const double distance = coarse["to_finest"]["hausdorff_m"].get<double>();
  EXPECT_GT(distance, 0.0);
  EXPECT_LT(distance, 0.25e-6);
  for (const auto& run : s["runs"]) {
    EXPECT_LT(run["max_area_drift"].get<double>(), 0.02) << run.dump();
    EXPECT_GT(run["u_cell_m_per_s"].get<double>(), 0.0);
    // The cell outruns the mean flow of its own channel (U_cell / U_mean 1.22-1.23 at 0.05 s).
    EXPECT_GT(run["velocity_ratio"].get<double>(), 1.0) << run.dump();
    EXPECT_LT(run["velocity_ratio"].get<double>(), 1.5) << run.dump();
  }
  EXPECT_EQ(read_dataset(folder + "/results.h5", "physiological/c8/time").size(), 5u);
  EXPECT_FALSE(read_dataset(folder + "/results.h5", "physiological/c8/t1/x").empty());
  EXPECT_TRUE(std::filesystem::exists(folder + "/vtk/physiological_c8.pvd"));
  EXPECT_TRUE(std::filesystem::exists(folder + "/tables/capsule.md"));
}

TEST(CapsuleReferenceStudy, BadInputsAreRefused) {
  for (const auto& [arguments, part] : std::vector<std::pair<std::string, std::string>>{
           {"--set mesh_cells_across=8", "at least two meshes"},
           {"--set mesh_cells_across=8,6", "increasing"},
           {"--set end_time=0.004 --set snapshot_times=0.002,0.005", "after the end time"},
           {"--set marker_spacing_ratio=2", "'marker_spacing_ratio'"}}) {
    const std::string folder = fresh_folder("capsule_reference_bad");
    const Outcome o = rbc_study("run capsule-reference --quick " + arguments + " --output " + folder);
    EXPECT_EQ(o.exit_code, 2) << arguments << "\n" << o.output;
    EXPECT_NE(o.output.find(part), std::string::npos) << o.output;
    EXPECT_FALSE(std::filesystem::exists(folder)) << arguments;
  }
}

}  // namespace
