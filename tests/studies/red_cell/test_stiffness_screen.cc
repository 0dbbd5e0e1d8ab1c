// The stiffness screen end to end: the quick screen (thesis set, the 5 um throat, factors 1 and
// 10) passes every cell with a transit, an entry delay
// and a strain, and states the sensitivity; every throat is driven to the same centreline
// velocity, the sound speed grown as the square root of the force, and a run without an answer by
// its end time fails its check; a cell held to be blocked is reported as blocked, with no transit
// and no sensitivity; every bad input of the screen gets exit code 2 and a message that names it.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>

#include "tests/studies/harness/rbc_study_command.h"

namespace fs = std::filesystem;

namespace {

using namespace rbc_study_test;

const std::string quick = "run stiffness-screen --quick --no-plots ";

nlohmann::json summary_of(const std::string& output) {
  std::ifstream in(output + "/summary.json");
  return nlohmann::json::parse(in);
}

TEST(StiffnessScreen, QuickScreenPassesEveryCellWithATransitAndStatesTheSensitivity) {
  const std::string output = fresh_folder("stiffness_screen_quick");
  const Outcome o = rbc_study(quick + "--output " + output);
  ASSERT_EQ(o.exit_code, 0) << o.output;
  const nlohmann::json s = summary_of(output);
  ASSERT_EQ(s["runs"].size(), 2u);  // factors 1 and 10
  const double entry = s["throat"]["entry_x_m"], exit = s["throat"]["exit_x_m"];
  for (const auto& run : s["runs"]) {
    const std::string tag = run["tag"];
    ASSERT_EQ(run["outcome"], "passed") << tag;
    ASSERT_FALSE(run["transit_time_s"].is_null()) << tag;
    const double transit = run["transit_time_s"];
    // Through the throat no faster than its centreline without the cell, and not below a fifth of it.
    EXPECT_LE((exit - entry) / transit, 1.5e-2) << tag;
    EXPECT_GE((exit - entry) / transit, 0.2 * 1.5e-2) << tag;
    // The front enters before the rear, the rear before the centroid leaves.
    const double front = run["front_entry_time_s"], rear = run["rear_entry_time_s"];
    EXPECT_GT(rear, front) << tag;
    EXPECT_NEAR(run["entry_delay_s"].get<double>(), rear - front, 1e-15) << tag;
    EXPECT_LT(rear, run["exit_time_s"].get<double>()) << tag;
    EXPECT_GT(run["max_strain_in_throat"].get<double>(), 0.0) << tag;
    EXPECT_GT(run["max_bending_measure_in_throat_per_m"].get<double>(), 0.0) << tag;
    EXPECT_EQ(run["max_leaked_particles"].get<int>(), 0) << tag;
    // Through the 5 um throat without stretching past lysis (the perimeter law holds 1%).
    EXPECT_FALSE(run["stretched_past_lysis"].get<bool>()) << tag;
    EXPECT_LE(run["max_abs_perimeter_drift"].get<double>(), 0.01) << tag;
    // The bending modulus stiffened with E_s (stiffen_bending).
    EXPECT_NEAR(run["bending_modulus_J"].get<double>(), 2e-19 * run["stiffness_factor"].get<double>(), 1e-30) << tag;
  }
  ASSERT_EQ(s["sensitivity"].size(), 1u);
  const auto& x = s["sensitivity"][0];
  EXPECT_TRUE(x["passes_every_factor"].get<bool>());
  ASSERT_FALSE(x["slope"].is_null());
  EXPECT_NEAR(x["slope"].get<double>(), std::log1p(x["contrast"].get<double>()) / std::log(10.0), 1e-12);
  for (const std::string file : {"results.h5", "tables/screen.md", "tables/sensitivity.txt", "tables/checks.md"})
    EXPECT_TRUE(fs::exists(output + "/" + file)) << file;
}

TEST(StiffnessScreen, EveryThroatIsDrivenAlikeAndARunWithoutAnAnswerFailsItsCheck) {
  // Two throats and the springs alone at the reference one, ended long before the cell reaches
  // either: the decided check fails (exit code 4) with every result written, each run
  // unfinished, neither passed nor blocked.
  const std::string output = fresh_folder("stiffness_screen_drive");
  const Outcome o = rbc_study(quick + "--set throat_widths=4e-6,5e-6 --set reference_throat_models=springs_alone "
                              "--set end_time=2e-4 --set snapshot_times=1e-4 --output " + output);
  ASSERT_EQ(o.exit_code, 4) << o.output;
  const nlohmann::json s = summary_of(output);
  ASSERT_EQ(s["runs"].size(), 6u);
  double force_5 = 0.0, force_4 = 0.0, sound_5 = 0.0, sound_4 = 0.0;
  int springs_alone = 0;
  for (const auto& run : s["runs"]) {
    const std::string tag = run["tag"];
    // Every throat at the screen's centreline velocity without the cell (lubrication theory, as
    // the scene reports its channel velocity).
    EXPECT_NEAR(run["channel_velocity_m_per_s"].get<double>(), 1.5e-2, 1.5e-2 * 1e-9) << tag;
    const double width = run["throat_width_m"];
    (width > 4.5e-6 ? force_5 : force_4) = run["body_force_m_per_s2"];
    (width > 4.5e-6 ? sound_5 : sound_4) = run["sound_speed_m_per_s"];
    EXPECT_EQ(run["outcome"], "unfinished") << tag;
    EXPECT_TRUE(run["transit_time_s"].is_null()) << tag;
    if (run["model"] == "springs_alone") {  // the thesis's membrane: no bending, area or perimeter law
      ++springs_alone;
      EXPECT_EQ(run["bending_modulus_J"].get<double>(), 0.0) << tag;
      EXPECT_EQ(run["groups"]["perimeter_number"].get<double>(), 0.0) << tag;
      EXPECT_EQ(run["groups"]["bending_number"].get<double>(), 0.0) << tag;
    }
  }
  EXPECT_EQ(springs_alone, 2);
  // A narrower throat needs a larger force, about (5/4)^2 where the throat dominates the
  // channel's resistance; the sound speed follows its square root, 3 m/s at the reference.
  EXPECT_GT(force_4 / force_5, 1.3);
  EXPECT_LT(force_4 / force_5, 2.0);
  EXPECT_NEAR(sound_5, 3.0, 1e-12);
  EXPECT_NEAR(sound_4 / sound_5, std::sqrt(force_4 / force_5), 1e-9);
  bool decided_failed = false;
  for (const auto& c : s["checks"])
    if (c["name"] == "decided") decided_failed = !c["passed"].get<bool>() && c["value"].get<double>() == 6.0;
  EXPECT_TRUE(decided_failed) << o.output;
}

TEST(StiffnessScreen, ABlockedCellIsReportedAsBlockedWithoutATransit) {
  // A blocking speed of 1e6 throat velocities holds every cell whose front has been in the throat
  // for the window to be blocked: none reaches the exit, none has a transit or a sensitivity, and
  // none is unfinished (blocked is an answer).
  const std::string output = fresh_folder("stiffness_screen_blocked");
  const Outcome o = rbc_study(quick + "--set blocked_speed=1e6 --set blocked_window=2e-4 --output " + output);
  ASSERT_EQ(o.exit_code, 0) << o.output;
  const nlohmann::json s = summary_of(output);
  for (const auto& run : s["runs"]) {
    EXPECT_EQ(run["outcome"], "blocked") << run["tag"];
    EXPECT_TRUE(run["transit_time_s"].is_null()) << run["tag"];
    EXPECT_FALSE(run["front_entry_time_s"].is_null()) << run["tag"];
    // Stopped a window after its front entered, long before the end time.
    EXPECT_LT(run["final"]["time_s"].get<double>(), run["front_entry_time_s"].get<double>() + 2e-4 + 2.1e-5);
  }
  for (const auto& x : s["sensitivity"]) {
    EXPECT_FALSE(x["passes_every_factor"].get<bool>());
    EXPECT_TRUE(x["slope"].is_null());
  }
  EXPECT_TRUE(s["stiffness_shows"]["thesis"]["widest_width_with_contrast_m"].is_null());
}

const std::string screen = "run stiffness-screen --quick ";

INSTANTIATE_TEST_SUITE_P(
    StiffnessScreenInput, RefusedInput,
    ::testing::Values(
        BadInput{"sensitivity factor not screened", screen + "--set sensitivity_factors=1,3",
                 {"'sensitivity_factors'", "3", "not among stiffness_factors"}},
        BadInput{"one sensitivity factor", screen + "--set sensitivity_factors=10", {"'sensitivity_factors'", "two"}},
        BadInput{"reference throat not screened", screen + "--set throat_widths=3e-6,4e-6",
                 {"'throat_widths'", "reference throat", "throat_width"}},
        BadInput{"throat wider than the ends", screen + "--set throat_widths=5e-6,2e-5",
                 {"'throat_widths'", "wider than wide_width"}},
        BadInput{"unknown membrane model", screen + "--set reference_throat_models=springs",
                 {"'reference_throat_models'", "'springs'", "springs_alone, thesis_numerics"}},
        BadInput{"spacing not dividing a throat", screen + "--set spacings=0.4e-6,1e-6",
                 {"'spacing'", "does not divide"}},
        BadInput{"unknown drive", screen + "--set drive=same_flow_rate", {"'drive'", "same_flow_rate"}}),
    bad_input_name);

}  // namespace
