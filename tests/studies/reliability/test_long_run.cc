// The study `long-run` (the million steps are a benchmark run, docs/verification/reliability.md): its quick
// variant takes exactly its steps, keeps the fluid's volume and its cross-channel momentum at
// round-off, ends at the series' steady momentum to within the discretisation error, conserves the
// periodic box's momentum to round-off, and reports its memory; bad inputs are refused.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>

#include "tests/studies/harness/hdf5_read.h"
#include "tests/studies/harness/rbc_study_command.h"

namespace {

using namespace rbc_study_test;

TEST(LongRunStudy, QuickVariantConservesWhatItMustAndReportsMemory) {
  const std::string folder = fresh_folder("long_run");
  const Outcome o = rbc_study("run long-run --quick --output " + folder);
  ASSERT_EQ(o.exit_code, 0) << o.output;
  std::ifstream in(folder + "/summary.json");
  const nlohmann::json s = nlohmann::json::parse(in);
  EXPECT_EQ(s["steps"], 20000);  // exactly: the compensated clock lands on every sample
  // Measured: volume drift 9.0e-5, steady momentum 5.3e-3 off the series', L2 3.5e-3 at the end;
  // the bounds twice those (the discretisation error at the quick resolution).
  EXPECT_LT(s["volume_drift"].get<double>(), 1.8e-4);
  EXPECT_LT(s["cross_momentum_over_momentum"].get<double>(), 1e-12);
  EXPECT_LT(std::abs(s["momentum_against_steady_series"].get<double>()), 1.1e-2);
  EXPECT_LT(s["L2_end"].get<double>(), 7e-3);
  EXPECT_LT(s["box"]["momentum_drift"].get<double>(), 1e-14);
  EXPECT_EQ(s["box"]["steps"], 20000);
  EXPECT_GT(s["resident_kB_end"].get<double>(), 0.0);
  EXPECT_EQ(read_dataset(folder + "/results.h5", "poiseuille/momentum_x").size(), 21u);
  EXPECT_EQ(read_dataset(folder + "/box.h5", "box/momentum_drift").size(), 21u);
  EXPECT_TRUE(std::filesystem::exists(folder + "/plots/long_run.png"));
}

TEST(LongRunStudy, BadInputsAreRefused) {
  for (const auto& [arguments, part] : std::vector<std::pair<std::string, std::string>>{
           {"--set samples=200 --set steps=100", "allowed: samples <= steps"},
           {"--set steps=10", "steps"},
           {"--set resolution=2", "resolution"}}) {
    const std::string folder = fresh_folder("long_run_bad");
    const Outcome o = rbc_study("run long-run --quick " + arguments + " --output " + folder);
    EXPECT_EQ(o.exit_code, 2) << arguments << "\n" << o.output;
    EXPECT_NE(o.output.find(part), std::string::npos) << o.output;
    EXPECT_FALSE(std::filesystem::exists(folder)) << arguments;
  }
}

}  // namespace
