// The verdict of every study end to end: each study but bench declares checks for its full and
// quick variant, each bound a parameter with its reason; a wrong answer (a smoothing length too
// short for the kernel, a resolution too coarse, a cell whose springs alone let it stretch) and a
// bound set below the measured value each end a run with exit code 4, after every result is
// written, naming the failed check, its value and its bound.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>

#include "tests/studies/harness/rbc_study_command.h"
#include "studies/harness/hdf5_file.h"
#include "studies/harness/study.h"

namespace fs = std::filesystem;

namespace {

using namespace rbc_study_test;

nlohmann::json summary_of(const std::string& folder) {
  std::ifstream in(folder + "/summary.json");
  return nlohmann::json::parse(in);
}

// The failed checks of a summary.json, by name.
std::vector<std::string> failed_checks(const nlohmann::json& summary) {
  std::vector<std::string> names;
  for (const auto& check : summary["checks"])
    if (!check["passed"].get<bool>()) names.push_back(check["name"].get<std::string>());
  return names;
}

TEST(Verdicts, EveryStudyButBenchDeclaresChecksForBothVariantsEachWithItsReason) {
  for (const auto& study : studies::all_studies()) {
    for (bool quick : {false, true}) {
      studies::ParameterSet p;
      study->declare_parameters(p, quick);
      std::size_t checks = 0;
      for (const auto& parameter : p.all())
        if (parameter.name.rfind("check.", 0) == 0) {
          ++checks;
          EXPECT_NE(parameter.meaning.find("; why: "), std::string::npos) << study->name() << " " << parameter.name;
          EXPECT_NE(parameter.meaning.find(", against "), std::string::npos) << study->name() << " " << parameter.name;
        }
      if (study->name() == "bench" || study->name() == "verify")
        EXPECT_EQ(checks, 0u) << study->name();  // verify holds its studies' as STUDY.check.NAME
      else
        EXPECT_GT(checks, 0u) << study->name() << (quick ? " (quick)" : "");
    }
  }
}

TEST(Verdicts, ParamsListsEachBoundWithItsDefaultAndReason) {
  const Outcome o = rbc_study("params poiseuille-convergence --quick");
  ASSERT_EQ(o.exit_code, 0) << o.output;
  for (const char* part : {"check.L2 = 0.02", "upper bound of the check on L2 error / U_ref",
                           "the series solution (Morris, Fox & Zhu 1997", "factor 40/n", "check.L2_order = 1.5"})
    EXPECT_NE(o.output.find(part), std::string::npos) << part;
}

TEST(Verdicts, ABoundSetBelowTheMeasuredValueFailsTheRunWithCodeFourAfterEveryResult) {
  const std::string folder = fresh_folder("verdict_tightened");
  const Outcome o = rbc_study("run channel-reference --quick --set check.exact_error=1e-20 --output " + folder);
  EXPECT_EQ(o.exit_code, 4) << o.output;
  EXPECT_NE(o.output.find("1 of 2 checks failed"), std::string::npos) << o.output;
  EXPECT_NE(o.output.find("channel-reference: exact_error = "), std::string::npos) << o.output;
  EXPECT_NE(o.output.find(", bound <= 1e-20"), std::string::npos) << o.output;
  // Every result was written, the verdict with them.
  for (const char* file : {"summary.json", "results.h5", "tables/checks.md", "tables/checks.tex", "vtk/solution.pvd"})
    EXPECT_TRUE(fs::exists(folder + "/" + file)) << file;
  const nlohmann::json s = summary_of(folder);
  EXPECT_EQ(failed_checks(s), std::vector<std::string>{"exact_error"});
  EXPECT_DOUBLE_EQ(s["checks"][0]["upper"].get<double>(), 1e-20);
  EXPECT_GT(s["checks"][0]["value"].get<double>(), 1e-20);
  const studies::Hdf5Reader h5(folder + "/results.h5");
  EXPECT_EQ(h5.text_attribute("checks/0", "name"), "exact_error");
  EXPECT_EQ(h5.real_attribute("checks/0", "passed"), 0.0);
  EXPECT_EQ(h5.real_attribute("checks/0", "upper"), 1e-20);
  EXPECT_EQ(h5.real_attribute("checks/1", "passed"), 1.0);
  // The same run on its defaults passes.
  const std::string passing = fresh_folder("verdict_default");
  const Outcome ok = rbc_study("run channel-reference --quick --output " + passing);
  EXPECT_EQ(ok.exit_code, 0) << ok.output;
  EXPECT_NE(ok.output.find("verdict: PASS, all 2 checks"), std::string::npos) << ok.output;
}

TEST(Verdicts, ASmoothingLengthTooShortForTheKernelIsAWrongAnswerCaught) {
  // h = 0.6 dx: the quintic spline sees too few neighbours and the start-up is tens of per cent off.
  const std::string folder = fresh_folder("verdict_smoothing");
  const Outcome o = rbc_study("run poiseuille-convergence --quick --set smoothing_ratio=0.6 --no-plots --output " +
                              folder);
  EXPECT_EQ(o.exit_code, 4) << o.output;
  EXPECT_NE(o.output.find("poiseuille-convergence: L2 [n = 20"), std::string::npos) << o.output;
  const std::vector<std::string> failed = failed_checks(summary_of(folder));
  EXPECT_NE(std::find(failed.begin(), failed.end(), "L2"), failed.end());
}

TEST(Verdicts, AResolutionTooCoarseForTheBoundIsCaught) {
  // The full study's bounds are those of its finest resolution, 80 across (L2 0.15% of U_ref once
  // developed); a ladder that stops at 20 across is too coarse for them.
  const std::string folder = fresh_folder("verdict_coarse");
  const Outcome o = rbc_study("run poiseuille-convergence --set resolutions=10,20 --set times=0.0225,0.225 "
                              "--no-plots --output " + folder);
  EXPECT_EQ(o.exit_code, 4) << o.output;
  EXPECT_NE(o.output.find("poiseuille-convergence: L2_developed [n = 20, t = 0.225 s]"), std::string::npos)
      << o.output;
  EXPECT_NE(o.output.find("bound <= 0.0015"), std::string::npos) << o.output;
}

TEST(Verdicts, ACellWhoseSpringsAloneLetItStretchFailsItsPerimeterCheck) {
  // The thesis's linear springs without the perimeter penalty stretch by 2.3% in the throat of the
  // quick contraction, beyond the 1% a red cell's membrane allows.
  const std::string folder = fresh_folder("verdict_springs_alone");
  const Outcome o = rbc_study("run contraction --quick --set thesis.perimeter_modulus=0 --no-plots --output " + folder);
  EXPECT_EQ(o.exit_code, 4) << o.output;
  EXPECT_NE(o.output.find("contraction: perimeter_drift [thesis_Es0.004_reference]"), std::string::npos) << o.output;
  EXPECT_EQ(failed_checks(summary_of(folder)), std::vector<std::string>{"perimeter_drift"});
  EXPECT_TRUE(fs::exists(folder + "/tables/transit.md"));
}

}  // namespace
