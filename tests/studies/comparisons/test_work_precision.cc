// The study `work-precision` end to end: every flow x scheme x resolution runs once (a
// scheme equal to a flow's defaults only as its reference), the Pareto front is the set of runs
// no other run beats in both time and error, each error level names the fastest run reaching it,
// an unstable scheme is recorded with its check instead of ending the study; bad inputs get exit
// code 2, a message that names them, nothing written.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>

#include "tests/studies/harness/rbc_study_command.h"

namespace fs = std::filesystem;

namespace {

using namespace rbc_study_test;

// The study's summary; `exit_code` is what the run must end with (4: a check of the reference scheme
// fails, every result written).
nlohmann::json run_summary(const std::string& name, const std::string& arguments, int exit_code = 0) {
  const std::string output = fresh_folder(name);
  const Outcome o = rbc_study("run work-precision --quick --no-plots " + arguments + " --output " + output);
  EXPECT_EQ(o.exit_code, exit_code) << o.output;
  std::ifstream in(output + "/summary.json");
  return in ? nlohmann::json::parse(in) : nlohmann::json();
}

TEST(WorkPrecisionStudy, NamesTheParetoFrontAndTheFastestRunForEachErrorLevel) {
  // The quick schemes (reference, kernel=wendland_c2, wall_model=adami, wall_model=morris) at 10 and
  // 20 across the plates and 4 and 5 across the throat.
  // The contraction's ladder stops at 5 across the throat, coarser than the quick variant's 10 its
  // bound is stated at: that check fails, and the study writes every result.
  const nlohmann::json s = run_summary("work_precision", "--set contraction_resolutions=4,5", 4);
  ASSERT_TRUE(s.contains("flows"));
  for (const auto& check : s["checks"])
    EXPECT_EQ(check["passed"].get<bool>(), check["where"] != "contraction, n = 5") << check.dump();
  for (const std::string flow : {"poiseuille", "contraction"}) {
    const nlohmann::json& runs = s["flows"][flow]["runs"];
    // Morris walls are Poiseuille's default and Adami walls the contraction's: each runs there as
    // the reference only, so 3 schemes x 2 resolutions on each flow.
    ASSERT_EQ(runs.size(), 6u) << flow;
    for (const auto& r : runs) {
      ASSERT_TRUE(r["stable"].get<bool>()) << flow << " " << r["scheme"];
      EXPECT_NE(r["scheme"].get<std::string>(), flow == "poiseuille" ? "wall_model=morris" : "wall_model=adami");
      EXPECT_GT(r["errors"]["L2"].get<double>(), 0.0);
      EXPECT_GT(r["wall_time_s"].get<double>(), 0.0);
    }
    // On the front exactly the runs that no other run beats in both wall time and error.
    for (const auto& a : runs) {
      bool dominated = false;
      for (const auto& b : runs)
        dominated |= b["wall_time_s"].get<double>() <= a["wall_time_s"].get<double>() &&
                     b["errors"]["L2"].get<double>() < a["errors"]["L2"].get<double>() &&
                     (b["wall_time_s"].get<double>() < a["wall_time_s"].get<double>() ||
                      b["errors"]["L2"].get<double>() < a["errors"]["L2"].get<double>());
      EXPECT_EQ(a["pareto"].get<bool>(), !dominated) << flow << " " << a["scheme"] << " " << a["resolution"];
    }
    // Each level: the named run reaches it, and no run that reaches it is faster.
    ASSERT_FALSE(s["flows"][flow]["fastest_for_error_level"].empty()) << flow;
    for (const auto& level : s["flows"][flow]["fastest_for_error_level"]) {
      const double bound = level["L2_at_most"].get<double>();
      EXPECT_LE(level["L2"].get<double>(), bound);
      for (const auto& r : runs) {
        if (r["errors"]["L2"].get<double>() <= bound) {
          EXPECT_GE(r["wall_time_s"].get<double>(), level["wall_time_s"].get<double>()) << flow << " " << bound;
        }
      }
    }
  }
}

TEST(WorkPrecisionStudy, RecordsAnUnstableSchemeWithItsCheckAndGoesOn) {
  const nlohmann::json s = run_summary("work_precision_unstable", "--set flows=poiseuille --set poiseuille_time=0.5 "
                                       "--set schemes=reference,time_step_factor=10");
  ASSERT_TRUE(s.contains("flows"));
  const nlohmann::json& runs = s["flows"]["poiseuille"]["runs"];
  ASSERT_EQ(runs.size(), 4u);
  for (const auto& r : runs) {
    if (r["scheme"] == "reference") {
      EXPECT_TRUE(r["stable"].get<bool>());
      continue;
    }
    EXPECT_FALSE(r["stable"].get<bool>());
    EXPECT_NE(r["instability"].get<std::string>().find("speed"), std::string::npos) << r["instability"];
    EXPECT_FALSE(r["pareto"].get<bool>());
  }
}

const std::string work_precision = "run work-precision --quick ";

INSTANTIATE_TEST_SUITE_P(
    WorkPrecision, RefusedInput,
    ::testing::Values(
        BadInput{"a scheme without a value", work_precision + "--set schemes=reference,kernel",
                 {"'schemes'", "'kernel' is not NAME=VALUE"}},
        BadInput{"a scheme with an unknown kernel", work_precision + "--set schemes=kernel=gaussian",
                 {"'schemes'", "kernel=gaussian", "'kernel'", "cubic_spline, quintic_spline, wendland_c2"}},
        BadInput{"a scheme with an unknown parameter", work_precision + "--set schemes=viscosity=2",
                 {"'schemes'", "unknown parameter 'viscosity'"}},
        BadInput{"a repeated scheme", work_precision + "--set schemes=reference,reference", {"'reference' is repeated"}},
        BadInput{"an unknown flow", work_precision + "--set flows=poiseuille,couette", {"'flows'", "'couette'"}},
        BadInput{"a scheme that changes the flow", work_precision + "--set schemes=reference,body_force=50",
                 {"'schemes'", "body_force=50", "defines the flow"}},
        BadInput{"a scheme whose support exceeds the period", work_precision + "--set schemes=smoothing_ratio=2",
                 {"'schemes'", "smoothing_ratio=2", "poiseuille", "10 across", "channel_length"}}),
    bad_input_name);

}  // namespace
