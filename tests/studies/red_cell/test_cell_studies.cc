// The cell studies end to end: the quick parachute run, both parameter sets, leaks no
// particle and keeps its area within 0.5% and its perimeter within 1%, writes its summary,
// results.h5 series and VTK snapshots with the membrane; the quick contraction run (thesis set)
// crosses the throat, with a transit time, no leak and its area and perimeter kept; every bad input of the cell
// scenes gets exit code 2, a message that names it, and nothing written.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>

#include "tests/studies/harness/rbc_study_command.h"

namespace fs = std::filesystem;

namespace {

using namespace rbc_study_test;

TEST(ParachuteStudy, QuickRunLeaksNothingKeepsAreaAndPerimeterAndWritesItsResults) {
  const std::string output = fresh_folder("parachute_quick");
  const Outcome o = rbc_study("run parachute --quick --output " + output);
  ASSERT_EQ(o.exit_code, 0) << o.output;
  std::ifstream in(output + "/summary.json");
  const nlohmann::json summary = nlohmann::json::parse(in);
  ASSERT_EQ(summary["runs"].size(), 2u);
  for (const auto& run : summary["runs"]) {
    const std::string set = run["parameter_set"];
    EXPECT_EQ(run["max_leaked_particles"].get<int>(), 0) << set;
    EXPECT_LE(run["max_abs_area_drift"].get<double>(), 0.005) << set;
    EXPECT_LE(run["max_abs_perimeter_drift"].get<double>(), 0.01) << set;
    // Carried downstream faster than the mean flow and no faster than its centreline, 1.5 U_mean
    // (a cell in the middle of the channel; the study's own check).
    const double ratio = run["final"]["velocity_ratio"].get<double>();
    EXPECT_GE(ratio, 1.0) << set;
    EXPECT_LE(ratio, 1.5) << set;
    EXPECT_GT(run["final"]["centroid_x_m"].get<double>(), 6e-6) << set;
    EXPECT_GT(run["particle_steps_per_s"].get<double>(), 0.0) << set;
  }
  for (const std::string file : {"results.h5", "tables/shapes.md", "tables/outcome.txt", "tables/groups.tex",
                                 "vtk/thesis.pvd", "vtk/thesis_membrane.pvd", "vtk/physiological_t2.vtp",
                                 "vtk/physiological_t2_membrane.vtp"})
    EXPECT_TRUE(fs::exists(output + "/" + file)) << file;
}

TEST(ContractionStudy, QuickThesisRunCrossesTheThroatWithoutLeaksAndKeepsItsAreaAndPerimeter) {
  const std::string output = fresh_folder("contraction_quick");
  const Outcome o = rbc_study("run contraction --quick --set parameter_sets=thesis --output " + output);
  ASSERT_EQ(o.exit_code, 0) << o.output;
  std::ifstream in(output + "/summary.json");
  const nlohmann::json summary = nlohmann::json::parse(in);
  ASSERT_EQ(summary["runs"].size(), 1u);
  const auto& run = summary["runs"][0];
  ASSERT_FALSE(run["transit_time_s"].is_null()) << "the cell did not cross the throat in the quick run";
  const double entry = run["entry_time_s"], exit = run["exit_time_s"], transit = run["transit_time_s"];
  EXPECT_GT(entry, 0.0);
  EXPECT_NEAR(transit, exit - entry, 1e-15);
  // The throat is 20 um long. The cell crosses it no faster than the unobstructed throat's
  // centreline speed (channel_velocity_m_per_s, 15.1 mm/s), and not below half of it: measured
  // 0.63 of it (9.5 mm/s, the cell slows the flow it blocks); a cell that stalls in the throat
  // falls below.
  const double throat_centreline = run["channel_velocity_m_per_s"];
  EXPECT_LE(20e-6 / transit, throat_centreline);
  EXPECT_GE(20e-6 / transit, 0.5 * throat_centreline);
  EXPECT_EQ(run["max_leaked_particles"].get<int>(), 0);
  EXPECT_LE(run["max_abs_area_drift"].get<double>(), 0.005);
  EXPECT_LE(run["max_abs_perimeter_drift"].get<double>(), 0.01);  // the perimeter penalty the scene keeps
  EXPECT_NEAR(run["groups"]["perimeter_number"].get<double>(), 1e-2 / 4e-3, 1e-12);  // kL / E_s, reported
  EXPECT_TRUE(fs::exists(output + "/tables/transit.md"));
}

const std::string parachute = "run parachute --quick ";

INSTANTIATE_TEST_SUITE_P(
    CellStudies, RefusedInput,
    ::testing::Values(
        BadInput{"cell wider than the channel", parachute + "--set channel_width=8e-6",
                 {"'cell_y_offset'", "does not fit the channel", "overlaps a wall"}},
        BadInput{"cell on a wall", parachute + "--set cell_y_offset=3e-6", {"overlaps a wall"}},
        // 4e8 lattice points at 2000 bytes each: 750 GiB, more than any machine this runs on.
        BadInput{"a scene larger than the memory", parachute + "--set spacing=1e-9",
                 {"'spacing' = 1e-09", "would have about 4e+08 particles", "GiB available", "allowed: a scene of at most"}},
        BadInput{"fewer than 16 membrane particles", parachute + "--set membrane_particles=12",
                 {"'membrane_particles'", "12 particles", "at least 16"}},
        BadInput{"spacing too coarse for 16", parachute + "--set spacing=2e-6 --set channel_width=10e-6",
                 {"'spacing'", "at least 16"}},
        BadInput{"negative modulus", parachute + "--set thesis.membrane_modulus=-4e-3",
                 {"'thesis.membrane_modulus'", "-4e-3", "> 0"}},
        BadInput{"negative bending modulus", parachute + "--set physiological.bending_modulus=-1",
                 {"'physiological.bending_modulus'", ">= 0"}},
        BadInput{"zero density ratio", parachute + "--set thesis.density_ratio=0", {"'thesis.density_ratio'", "> 0"}},
        BadInput{"zero viscosity ratio", parachute + "--set physiological.viscosity_ratio=0",
                 {"'physiological.viscosity_ratio'", "> 0"}},
        BadInput{"negative viscosity ratio", parachute + "--set thesis.viscosity_ratio=-2",
                 {"'thesis.viscosity_ratio'", "> 0"}},
        BadInput{"cell outside the period", parachute + "--set cell_x=40e-6", {"'cell_x'", "outside the period"}},
        BadInput{"unknown parameter set", parachute + "--set parameter_sets=thesis,healthy",
                 {"'parameter_sets'", "healthy", "thesis, physiological"}},
        BadInput{"snapshot after the end", parachute + "--set snapshot_times=0.001,0.01",
                 {"'snapshot_times'", "after end_time"}},
        BadInput{"spacing not dividing the width", parachute + "--set spacing=0.3e-6",
                 {"'spacing'", "does not divide"}},
        BadInput{"cell in the taper", "run contraction --quick --set cell_x=12e-6", {"'cell_x'", "does not fit"}},
        BadInput{"malformed variant", "run contraction --quick --set thesis.variants=reference,lambda",
                 {"'thesis.variants'", "'lambda'", "NAME=VALUE"}},
        BadInput{"variant of an unknown parameter", "run contraction --quick --set thesis.variants=stiffness=2",
                 {"'thesis.variants'", "stiffness"}},
        BadInput{"contraction negative modulus", "run contraction --quick --set physiological.moduli=-5e-6",
                 {"'physiological.moduli'", "-5e-6"}}),
    bad_input_name);

}  // namespace
