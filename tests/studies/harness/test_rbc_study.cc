// The rbc-study command end to end: every bad input of the start-up studies gets exit
// code 2, a message that
// names the parameter, the value and what is allowed, and nothing written; a quick study writes
// its results.
#include <gtest/gtest.h>
#include <sys/stat.h>
#include <sys/wait.h>

#include <array>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <nlohmann/json.hpp>
#include <string>

#include "studies/harness/hdf5_file.h"
#include "tests/studies/harness/rbc_study_command.h"

namespace fs = std::filesystem;

namespace {

using namespace rbc_study_test;

TEST_P(RefusedInput, ExitsWithCodeTwoSaysWhyAndWritesNothing) {
  const BadInput& bad = GetParam();
  const std::string output = fresh_folder("refused_" + identifier(bad.what));
  const Outcome o = rbc_study(bad.arguments + " --output " + output);
  EXPECT_EQ(o.exit_code, 2) << o.output;
  for (const auto& part : bad.message_parts) EXPECT_NE(o.output.find(part), std::string::npos) << o.output;
  EXPECT_FALSE(fs::exists(output)) << "something was written for: " << bad.what;
}

const std::string run = "run poiseuille-convergence --quick ";

INSTANTIATE_TEST_SUITE_P(
    StartupStudies, RefusedInput,
    ::testing::Values(
        BadInput{"negative viscosity", run + "--set kinematic_viscosity=-1e-6",
                 {"'kinematic_viscosity'", "-1e-6", "> 0"}},
        BadInput{"zero viscosity", run + "--set kinematic_viscosity=0", {"'kinematic_viscosity'", "> 0"}},
        BadInput{"zero density", run + "--set density=0", {"'density'", "> 0"}},
        BadInput{"negative sound speed", run + "--set sound_speed=-3", {"'sound_speed'", "-3", ">= 0"}},
        BadInput{"zero spacing (zero width)", run + "--set channel_width=0", {"'channel_width'", "> 0"}},
        BadInput{"fewer than 4 across", run + "--set resolutions=3,20", {"'resolutions'", "'3'", ">= 4"}},
        BadInput{"period below two supports", run + "--set channel_length=1e-4",
                 {"'channel_length'", "0.0001", "allowed: >= 0.0006"}},
        BadInput{"forced time step above the bound", run + "--set time_step=1",
                 {"time_step = 1", "above the stability bound", "allowed: <="}},
        // 6e9 particles at 700 bytes each: 4 TiB, more than any machine this runs on.
        BadInput{"a resolution larger than the memory", run + "--set resolutions=20,100000",
                 {"at 100000 particles across (its resolution)", "would have about 6e+09 particles", "GiB available",
                  "allowed: a scene of at most"}},
        BadInput{"unknown parameter", run + "--set viscosity=1e-6",
                 {"unknown parameter 'viscosity'", "kinematic_viscosity"}},
        BadInput{"unknown study", "run poiseuille-convergance", {"unknown study 'poiseuille-convergance'",
                                                                 "poiseuille-convergence"}},
        BadInput{"malformed number", run + "--set density=1e3kg", {"'density'", "1e3kg", "not a number"}},
        BadInput{"malformed list", run + "--set 'times=0.1;0.2'", {"'times'", "0.1;0.2"}},
        BadInput{"decreasing list", run + "--set resolutions=20,10", {"'resolutions'", "increasing"}},
        BadInput{"unknown kernel", run + "--set kernel=gaussian", {"'kernel'", "one of cubic_spline"}},
        BadInput{"bad thread count", run + "--threads 0", {"--threads", "1 to 1024"}},
        BadInput{"unknown option", run + "--fast", {"unknown option '--fast'"}},
        BadInput{"a joined value refused as a separate one is", run + "--set=density=0", {"'density'", "> 0"}},
        BadInput{"a joined thread count", run + "--threads=0", {"--threads", "'0'", "1 to 1024"}},
        BadInput{"a value joined to a flag", "run poiseuille-convergence --quick=yes",
                 {"--quick", "'yes'", "takes no value"}}),
    bad_input_name);

TEST(RbcStudy, RefusesAnOutputFolderThatCannotBeWritten) {
  const std::string parent = fresh_folder("read_only");
  fs::create_directories(parent);
  fs::permissions(parent, fs::perms::owner_read | fs::perms::owner_exec);
  const std::string output = parent + "/results";
  // Root may write anywhere; a regular file in the way is refused for every user.
  const std::string blocked = fresh_folder("blocked");
  std::ofstream(blocked) << "a file, not a folder";
  const Outcome o = rbc_study(run + "--output " + blocked + "/results");
  EXPECT_EQ(o.exit_code, 2) << o.output;
  EXPECT_NE(o.output.find("cannot be written"), std::string::npos) << o.output;
  if (geteuid() != 0) {
    const Outcome r = rbc_study(run + "--output " + output);
    EXPECT_EQ(r.exit_code, 2) << r.output;
    EXPECT_FALSE(fs::exists(output));
  }
  fs::permissions(parent, fs::perms::owner_all);
}

TEST(RbcStudy, ListsStudiesAndPrintsEveryParameterWithDefaultUnitAndMeaning) {
  const Outcome list = rbc_study("list");
  EXPECT_EQ(list.exit_code, 0);
  EXPECT_NE(list.output.find("poiseuille-convergence"), std::string::npos);
  EXPECT_NE(list.output.find("couette-convergence"), std::string::npos);
  const Outcome params = rbc_study("params couette-convergence");
  EXPECT_EQ(params.exit_code, 0);
  for (const char* name : {"resolutions", "times", "channel_width", "channel_length", "kinematic_viscosity",
                           "density", "sound_speed", "wall_velocity", "kernel", "wall_model", "smoothing_ratio"})
    EXPECT_NE(params.output.find(std::string(name) + " = "), std::string::npos) << name;
  EXPECT_NE(params.output.find("m^2/s"), std::string::npos);
  EXPECT_NE(rbc_study("params poiseuille-convergence").output.find("body_force = 2e-4 m/s^2"), std::string::npos);
}

TEST(RbcStudy, QuickPoiseuilleStudyWritesSummaryTablesHdf5AndVtk) {
  const std::string output = fresh_folder("quick");
  // Options with their values joined (--name=value) as well as apart.
  const Outcome o = rbc_study(run + "--threads=2 --output=" + output);
  ASSERT_EQ(o.exit_code, 0) << o.output;
  EXPECT_NE(o.output.find("results in " + output), std::string::npos);
  std::ifstream in(output + "/summary.json");
  const auto summary = nlohmann::json::parse(in);
  ASSERT_EQ(summary["runs"].size(), 2u);
  for (const auto& r : summary["runs"]) {
    EXPECT_GT(r["steps"].get<double>(), 0);
    EXPECT_GT(r["pair_interactions_per_s"].get<double>(), 0);
    EXPECT_GT(r["particle_steps_per_s"].get<double>(), 0);
    for (const auto& e : r["errors"]) EXPECT_LT(e["L2"].get<double>(), 0.02);
  }
  EXPECT_EQ(summary["observed_orders"].size(), 2u);
  // Every parameter as its type, and where the result came from.
  EXPECT_EQ(summary["parameters"]["resolutions"], nlohmann::json({10, 20}));
  EXPECT_DOUBLE_EQ(summary["parameters"]["kinematic_viscosity"].get<double>(), 1e-6);
  EXPECT_TRUE(summary["parameters"]["snapshots"].get<bool>());
  EXPECT_EQ(summary["parameters"]["kernel"], "quintic_spline");
  const auto& provenance = summary["provenance"];
  EXPECT_EQ(provenance["command"], "rbc-study " + run + "--threads=2 --output=" + output);
  const Outcome version = rbc_study("--version");
  EXPECT_EQ(version.exit_code, 0);
  EXPECT_EQ(version.output, "rbc-study " + provenance["code_version"].get<std::string>() + "\n");
  EXPECT_NE(provenance["code_version"], "unknown");  // built from a git checkout
  EXPECT_NE(provenance["machine"].get<std::string>().find(" core"), std::string::npos) << provenance;
  for (const char* file : {"results.h5", "tables/convergence.txt", "tables/convergence.md",
                           "tables/convergence.tex", "tables/cost.md", "vtk/poiseuille_n010.pvd",
                           "vtk/poiseuille_n020_initial.vtp", "vtk/poiseuille_n020_t1.vtp"})
    EXPECT_TRUE(fs::exists(output + "/" + file)) << file;
  for (const auto& entry : fs::recursive_directory_iterator(output))
    EXPECT_NE(entry.path().extension(), ".part") << entry.path();
  // results.h5 carries the same head as attributes of its root group.
  const studies::Hdf5Reader h5(output + "/results.h5");
  EXPECT_EQ(h5.text_attribute("/", "study"), "poiseuille-convergence");
  EXPECT_EQ(h5.text_attribute("/", "code_version"), provenance["code_version"]);
  EXPECT_EQ(h5.text_attribute("/", "command"), provenance["command"]);
  EXPECT_EQ(h5.text_attribute("/", "machine"), provenance["machine"]);
  EXPECT_EQ(nlohmann::json::parse(h5.text_attribute("/", "parameters")), summary["parameters"]);
  EXPECT_EQ(h5.real_attribute("/", "quick"), 1.0);
  EXPECT_EQ(h5.real_attribute("/", "threads"), 2.0);
  // Every snapshot is in a collection ParaView opens.
  std::string collections;
  for (const auto& entry : fs::directory_iterator(output + "/vtk"))
    if (entry.path().extension() == ".pvd") {
      std::ifstream pvd(entry.path());
      collections += std::string(std::istreambuf_iterator<char>(pvd), {});
    }
  for (const auto& entry : fs::directory_iterator(output + "/vtk")) {
    if (entry.path().extension() != ".vtp") continue;
    EXPECT_NE(collections.find("file=\"" + entry.path().filename().string() + "\""), std::string::npos)
        << entry.path();
  }
}

}  // namespace
