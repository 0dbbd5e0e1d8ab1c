// The apparent-viscosity sweep end to end: the quick sweep (two widths, two hematocrits) runs
// every point, passes its checks, the relative viscosity rising with the hematocrit at both widths,
// each point beside the in-vitro laws of its width and the laws' curves written for the plots; a
// sweep point the channel cannot hold is refused naming the sweep's parameters.
#include <gtest/gtest.h>

#include <fstream>
#include <nlohmann/json.hpp>

#include "studies/blood/blood_laws.h"
#include "tests/studies/harness/rbc_study_command.h"

namespace {

using namespace rbc_study_test;

TEST(ApparentViscosity, QuickSweepRisesWithTheHematocritAtEveryWidth) {
  const std::string output = fresh_folder("apparent_viscosity_quick");
  const Outcome o = rbc_study("run apparent-viscosity --quick --no-plots --threads 1 --output " + output);
  ASSERT_EQ(o.exit_code, 0) << o.output;
  std::ifstream in(output + "/summary.json");
  const nlohmann::json s = nlohmann::json::parse(in);
  ASSERT_EQ(s["runs"].size(), 4u);
  int rises = 0;
  for (const auto& c : s["checks"])
    if (c["name"] == "viscosity_rises_with_hematocrit") {
      ++rises;
      EXPECT_TRUE(c["passed"].get<bool>()) << c.dump();
    }
  EXPECT_EQ(rises, 2);
  for (const auto& r : s["runs"]) {
    const double d = r["width_m"].get<double>() * 1e6, h_d = r["in_vitro"]["discharge_hematocrit"];
    EXPECT_NEAR(r["in_vitro"]["relative_viscosity_pries_1992"].get<double>(),
                studies::pries_1992_relative_viscosity(d, h_d), 1e-12);
    EXPECT_GT(r["steady"]["relative_viscosity"]["mean"].get<double>(), 1.0) << r["tag"];
    EXPECT_LT(r["steady"]["tube_over_discharge"]["mean"].get<double>(), 1.0) << r["tag"];
  }
  ASSERT_EQ(s["in_vitro_curves"].size(), 2u);
  const auto& curve = s["in_vitro_curves"][1];
  EXPECT_NEAR(curve["relative_viscosity_pries_1992"].back().get<double>(),
              studies::pries_1992_relative_viscosity(100.0, 0.2), 1e-9);
}

TEST(ApparentViscosity, APointTheChannelCannotHoldIsRefusedNamingTheSweep) {
  const std::string output = fresh_folder("apparent_viscosity_bad");
  const Outcome o = rbc_study("run apparent-viscosity --quick --no-plots --set hematocrits=0.1,0.9 --output " + output);
  EXPECT_EQ(o.exit_code, 2) << o.output;
  EXPECT_NE(o.output.find("hematocrits"), std::string::npos) << o.output;
  const Outcome ge1 = rbc_study("run apparent-viscosity --quick --no-plots --set hematocrits=0.1,1 --output " + output);
  EXPECT_EQ(ge1.exit_code, 2) << ge1.output;
  EXPECT_NE(ge1.output.find("each below 1"), std::string::npos) << ge1.output;
}

}  // namespace
