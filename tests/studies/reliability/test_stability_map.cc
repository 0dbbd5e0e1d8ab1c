// The study `stability-map`: its quick variant maps every sweep, finds both
// stable and unstable points, names the check of every unstable one, and states each value's
// largest stable time-step factor as defined (every smaller factor of the list stable); it
// writes its tables, results.h5 and plot; its bad inputs are refused.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <set>

#include "tests/studies/harness/hdf5_read.h"
#include "tests/studies/harness/rbc_study_command.h"

namespace {

using namespace rbc_study_test;

TEST(StabilityMapStudy, QuickVariantMapsEverySweepAndStatesItsBoundaries) {
  const std::string folder = fresh_folder("stability_map");
  const Outcome o = rbc_study("run stability-map --quick --output " + folder);
  ASSERT_EQ(o.exit_code, 0) << o.output;
  std::ifstream in(folder + "/summary.json");
  const nlohmann::json s = nlohmann::json::parse(in);
  std::set<std::string> sweeps;
  std::size_t stable = 0, unstable = 0;
  const std::set<std::string> checks = {"non-finite", "speed", "density", "out of domain", "membrane crossing", "leak"};
  for (const auto& sweep : s["sweeps"]) {
    sweeps.insert(sweep["flow"].get<std::string>() + "/" + sweep["axis"].get<std::string>());
    for (const auto& point : sweep["points"]) {
      if (point["stable"]) {
        ++stable;
        EXPECT_EQ(point["check"], "stable");
      } else {
        ++unstable;
        EXPECT_TRUE(checks.count(point["check"].get<std::string>())) << point.dump();
        EXPECT_NE(point["message"].get<std::string>().find("unstable: "), std::string::npos) << point.dump();
      }
    }
    // The largest stable factor of each value: every factor up to it stable, the next one not.
    for (const auto& boundary : sweep["largest_stable_factor"]) {
      const double value = boundary["value"], largest = boundary["factor"];
      bool all_below_stable = true;
      double first_unstable = 1e300;
      for (const auto& point : sweep["points"]) {
        if (point["value"] != value) continue;
        const double f = point["time_step_factor"];
        if (f <= largest && !point["stable"]) all_below_stable = false;
        if (!point["stable"]) first_unstable = std::min(first_unstable, f);
      }
      EXPECT_TRUE(all_below_stable) << sweep["axis"] << " = " << value;
      EXPECT_GT(first_unstable, largest) << sweep["axis"] << " = " << value;
    }
  }
  EXPECT_EQ(sweeps, (std::set<std::string>{"poiseuille/mach", "poiseuille/reynolds", "poiseuille/resolution",
                                            "parachute/mach", "parachute/spring_constant", "parachute/reynolds",
                                            "parachute/spacing"}));
  EXPECT_GT(stable, 0u);
  EXPECT_GT(unstable, 0u) << "4x the explicit viscous bound must break the Poiseuille start-up";
  // Poiseuille's step is bound by viscosity: 1x is stable at every Mach number, 4x at none.
  for (const auto& sweep : s["sweeps"])
    if (sweep["flow"] == "poiseuille" && sweep["axis"] == "mach")
      for (const auto& point : sweep["points"]) {
        if (point["time_step_factor"] == 1.0) {
          EXPECT_TRUE(point["stable"]) << point.dump();
        }
        if (point["time_step_factor"] == 4.0) {
          EXPECT_FALSE(point["stable"]) << point.dump();
        }
      }
  EXPECT_EQ(read_dataset(folder + "/results.h5", "poiseuille/mach/values").size(), 2u);
  EXPECT_EQ(read_dataset(folder + "/results.h5", "poiseuille/mach/stable").size(), 2u * 3u);
  EXPECT_TRUE(std::filesystem::exists(folder + "/tables/parachute_spring_constant.md"));
  EXPECT_TRUE(std::filesystem::exists(folder + "/plots/stability_map.png"));
}

TEST(StabilityMapStudy, BadInputsAreRefused) {
  for (const auto& [arguments, part] : std::vector<std::pair<std::string, std::string>>{
           {"--set time_step_factors=1,12", "allowed: 0 < factor <= 10"},
           {"--set flows=poiseuille,couette", "allowed: poiseuille, parachute"},
           {"--set mach_numbers=0.1,1.5", "allowed: 0 < Ma < 1"},
           {"--set steps=5", "steps"}}) {
    const std::string folder = fresh_folder("stability_map_bad");
    const Outcome o = rbc_study("run stability-map --quick " + arguments + " --output " + folder);
    EXPECT_EQ(o.exit_code, 2) << arguments << "\n" << o.output;
    EXPECT_NE(o.output.find(part), std::string::npos) << o.output;
    EXPECT_FALSE(std::filesystem::exists(folder)) << arguments;
  }
}

}  // namespace
