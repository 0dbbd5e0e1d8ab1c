// The study `startup-comparison` end to end: SPH against the SUNDIALS-integrated start-up
// flows, including the pulsatile force and the two fluid layers, converging with resolution; the
// series and SUNDIALS agree where there is a series; bad inputs are refused naming the parameter.
#include <gtest/gtest.h>

#include <cmath>
#include <cmath>
#include <fstream>
#include <map>
#include <nlohmann/json.hpp>

#include "tests/studies/harness/rbc_study_command.h"

namespace {

using namespace rbc_study_test;

TEST(StartupComparisonStudy, SphConvergesToEverySundialsReference) {
  const std::string output = fresh_folder("startup_comparison");
  const Outcome o = rbc_study("run startup-comparison --quick --no-plots --output " + output);
  ASSERT_EQ(o.exit_code, 0) << o.output;
  std::ifstream in(output + "/summary.json");
  const nlohmann::json s = nlohmann::json::parse(in);
  ASSERT_EQ(s["runs"].size(), 8u);  // four cases at 10 and 20 across
  for (std::size_t r = 0; r < 8; r += 2) {
    const auto& coarse = s["runs"][r];
    const auto& fine = s["runs"][r + 1];
    const std::string c = coarse["case"];
    ASSERT_EQ(fine["case"], c);
    ASSERT_EQ(fine["errors"].size(), 2u);
    // Measured at 40 across, the larger of the two times: Couette 2.4e-4, Poiseuille 4.4e-4,
    // pulsatile 5.6e-4, two layers 7.3e-4; the bounds twice those, and second order 20 -> 40.
    const std::map<std::string, double> measured{
        {"couette", 2.40e-4}, {"poiseuille", 4.42e-4}, {"pulsatile", 5.62e-4}, {"two_layer", 7.30e-4}};
    ASSERT_EQ(measured.count(c), 1u) << c;
    for (std::size_t k = 0; k < 2; ++k) {
      const double e_coarse = coarse["errors"][k]["L2"], e_fine = fine["errors"][k]["L2"];
      EXPECT_GE(std::log2(e_coarse / e_fine), 1.5) << c << " at t" << k << ": " << e_coarse << " -> " << e_fine;
      EXPECT_LT(e_fine, 2.0 * measured.at(c)) << c << " at t" << k;
      if (c == "couette" || c == "poiseuille") {
        EXPECT_LT(fine["errors"][k]["series_minus_sundials_over_U_ref"].get<double>(), 1e-8) << c;
      }
    }
  }
  EXPECT_NE(s["references"]["two_layer"]["problem"].get<std::string>().find("2 fluid layers"), std::string::npos)
      << s["references"]["two_layer"]["problem"];
}

const std::string comparison = "run startup-comparison --quick ";

INSTANTIATE_TEST_SUITE_P(
    StartupComparison, RefusedInput,
    ::testing::Values(BadInput{"an unknown case", comparison + "--set cases=poiseuille,womersley",
                               {"'cases'", "'womersley'", "couette, poiseuille, pulsatile, two_layer"}},
                      BadInput{"a lower layer filling the gap", comparison + "--set lower_layer_fraction=1",
                               {"'lower_layer_fraction'", "< 1"}},
                      BadInput{"a summation density for two layers",
                               comparison + "--set two_layer_density_form=summation",
                               {"'two_layer_density_form'", "number_density, continuity"}}),
    bad_input_name);

}  // namespace
