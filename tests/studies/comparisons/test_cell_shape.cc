// Study `cell-shape` end to end: a short run, SPH at two spacings against the
// immersed-boundary capsule, writes its summary, tables, results.h5 and contours; the SPH contours
// lie within one spacing of the capsule's and the finer one closer; bad inputs are refused with
// exit code 2 and nothing written.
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

TEST(CellShapeStudy, AShortRunComparesTwoSpacingsWithTheCapsule) {
  // Measured (2 ms, capsule at 6 cells across): Hausdorff to the capsule 0.101 um at 0.625 um
  // spacing and 0.124 um at 1 um; U_cell 6% and 1.6% above the capsule's.
  const std::string folder = fresh_folder("cell_shape");
  const Outcome o = rbc_study("run cell-shape --quick --set end_time=0.002 --set snapshot_times=0.001,0.002 "
                              "--set capsule_cells_across=6 --no-plots --output " + folder);
  ASSERT_EQ(o.exit_code, 0) << o.output;
  std::ifstream in(folder + "/summary.json");
  const nlohmann::json s = nlohmann::json::parse(in);
  ASSERT_EQ(s["sets"].size(), 1u);
  const auto& set = s["sets"][0];
  EXPECT_EQ(set["set"], "physiological");
  EXPECT_EQ(set["capsule"]["viscosity_ratio"].get<double>(), 5.0);
  EXPECT_GT(set["capsule"]["velocity_ratio"].get<double>(), 1.0);
  EXPECT_LT(set["capsule"]["velocity_ratio"].get<double>(), 1.5);
  ASSERT_EQ(set["runs"].size(), 2u);
  const auto& fine = set["runs"][0];
  const auto& coarse = set["runs"][1];
  EXPECT_DOUBLE_EQ(fine["spacing_m"].get<double>(), 0.625e-6);
  // The coarse run's contour within 2.9e-7 m of the finest (measured; the bound twice that, under
  // a third of the coarse spacing).
  EXPECT_GT(coarse["to_finest"]["hausdorff_m"].get<double>(), 0.0);
  EXPECT_LT(coarse["to_finest"]["hausdorff_m"].get<double>(), 5.8e-7);
  const double d_fine = fine["to_capsule"]["hausdorff_m"].get<double>();
  const double d_coarse = coarse["to_capsule"]["hausdorff_m"].get<double>();
  EXPECT_GT(d_fine, 0.0);
  EXPECT_LT(d_fine, 0.625e-6);
  EXPECT_LT(d_fine, d_coarse);
  EXPECT_LT(d_coarse, 1e-6);
  EXPECT_DOUBLE_EQ(fine["hausdorff_to_capsule_in_spacings"].get<double>(), d_fine / 0.625e-6);
  for (const auto& run : set["runs"]) {
    EXPECT_EQ(run["max_leaked_particles"].get<int>(), 0) << run.dump();
    EXPECT_LT(std::abs(run["to_capsule"]["u_cell_relative_difference"].get<double>()), 0.1) << run.dump();
  }
  const std::string h5 = folder + "/results.h5";
  EXPECT_EQ(read_dataset(h5, "comparison/physiological_dx1000nm/hausdorff_to_capsule").size(), 2u);
  EXPECT_EQ(read_dataset(h5, "capsule/physiological_c6/t1/x").size(), set["capsule"]["markers"].get<std::size_t>());
  EXPECT_FALSE(read_dataset(h5, "physiological_dx625nm/contours/t1/x").empty());
  EXPECT_TRUE(std::filesystem::exists(folder + "/vtk/physiological_c6.pvd"));
  EXPECT_TRUE(std::filesystem::exists(folder + "/tables/comparison.md"));
}

TEST(CellShapeStudy, BadInputsAreRefused) {
  for (const auto& [arguments, part] : std::vector<std::pair<std::string, std::string>>{
           {"--set spacings=1e-6", "at least two spacings"},
           {"--set spacings=1e-6,0.625e-6", "'spacings'"},
           {"--set end_time=0.004 --set snapshot_times=0.002,0.003", "must be the end time"},
           {"--set capsule_cells_across=1", "'capsule_cells_across'"},
           {"--set viscosity_band=0.1", "'viscosity_band'"},
           {"--set spacings=0.625e-6,20e-6", "spacing 2e-05 m"}}) {
    const std::string folder = fresh_folder("cell_shape_bad");
    const Outcome o = rbc_study("run cell-shape --quick " + arguments + " --output " + folder);
    EXPECT_EQ(o.exit_code, 2) << arguments << "\n" << o.output;
    EXPECT_NE(o.output.find(part), std::string::npos) << o.output;
    EXPECT_FALSE(std::filesystem::exists(folder)) << arguments;
  }
}

}  // namespace
