// The study `verify` end to end: the chosen studies' quick variants run into their own folders and
// one report opens with the verdict of every check, then holds their tables, their plots (embedded
// in the HTML) and what each was compared with; junit.xml holds one test case per check; a failed
// check of any study makes verify exit with code 4 after the report; bad inputs are refused before
// anything runs.
#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>

#include "tests/studies/harness/rbc_study_command.h"

namespace fs = std::filesystem;

namespace {

using namespace rbc_study_test;

std::string contents(const std::string& path) {
  std::ifstream in(path);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

TEST(VerifyStudy, RunsEachQuickVariantAndWritesOneReport) {
  const std::string output = fresh_folder("verify");
  const Outcome o = rbc_study("run verify --set studies=startup-comparison,channel-reference --output " + output);
  ASSERT_EQ(o.exit_code, 0) << o.output;
  EXPECT_TRUE(fs::exists(output + "/startup-comparison/summary.json"));
  EXPECT_TRUE(fs::exists(output + "/channel-reference/summary.json"));
  const std::string md = contents(output + "/report.md"), html = contents(output + "/report.html");
  for (const std::string& part : {std::string("## startup-comparison"), std::string("## channel-reference"),
                                  std::string("| startup-comparison | PASS ("), std::string("Compared with:"),
                                  std::string("SUNDIALS"), std::string("**errors**"),
                                  std::string("| channel-reference | exact_error |")})
    EXPECT_NE(md.find(part), std::string::npos) << part;
  // The report opens with the verdict, before the first study's section.
  EXPECT_LT(md.find("**Verdict: PASS"), md.find("## startup-comparison"));
  EXPECT_NE(html.find("Verdict: PASS"), std::string::npos);
  const std::string junit = contents(output + "/junit.xml");
  EXPECT_NE(junit.find("<testsuites name=\"verify\""), std::string::npos) << junit;
  EXPECT_NE(junit.find("failures=\"0\" errors=\"0\""), std::string::npos) << junit;
  EXPECT_NE(junit.find("<testcase classname=\"channel-reference\" name=\"exact_error\"/>"), std::string::npos)
      << junit;
  std::ifstream in(output + "/summary.json");
  const nlohmann::json summary = nlohmann::json::parse(in);
  ASSERT_EQ(summary["studies"].size(), 2u);
  EXPECT_EQ(summary["studies"][1]["study"], "channel-reference");
  EXPECT_EQ(summary["studies"][1]["failed_checks"].get<int>(), 0);
  EXPECT_EQ(summary["checks"].size(), summary["studies"][0]["checks"].get<std::size_t>() + 2);
  EXPECT_NE(html.find("<h2>startup-comparison</h2>"), std::string::npos);
  EXPECT_NE(html.find("<th>case</th>"), std::string::npos);  // the errors table, as HTML
  if (std::system("/usr/bin/python3 -c 'import matplotlib, h5py' > /dev/null 2>&1") == 0) {
    EXPECT_NE(html.find("<img alt=\"startup-comparison: profiles"), std::string::npos);
    EXPECT_NE(html.find("src=\"data:image/png;base64,iVBORw0KGgo"), std::string::npos);  // a PNG, inline
  }
}

TEST(VerifyStudy, AFailedCheckOfOneStudyFailsVerifyAfterTheReport) {
  const std::string output = fresh_folder("verify_failed");
  const Outcome o = rbc_study("run verify --set studies=channel-reference,contraction-reference "
                              "--set channel-reference.check.exact_flow_rate=1e-20 --output " + output);
  EXPECT_EQ(o.exit_code, 4) << o.output;
  EXPECT_NE(o.output.find("channel-reference: exact_flow_rate"), std::string::npos) << o.output;
  EXPECT_NE(o.output.find("bound <= 1e-20"), std::string::npos) << o.output;
  // The other study ran, and every file was written.
  EXPECT_TRUE(fs::exists(output + "/contraction-reference/summary.json"));
  const std::string md = contents(output + "/report.md");
  EXPECT_NE(md.find("**Verdict: FAIL: 2 of 3 checks passed, 1 failed.**"), std::string::npos) << md;
  // The failure is the verdict table's first row.
  const auto first_row = md.find("| ---: |");
  ASSERT_NE(first_row, std::string::npos);
  EXPECT_EQ(md.find("| channel-reference | exact_flow_rate |", first_row),
            md.find("| channel-reference |", first_row)) << md;
  EXPECT_NE(md.find("| FAIL |", first_row), std::string::npos);
  EXPECT_NE(md.find("| channel-reference | FAIL (1 of 2 checks) |"), std::string::npos) << md;
  const std::string junit = contents(output + "/junit.xml");
  EXPECT_NE(junit.find("tests=\"3\" failures=\"1\" errors=\"0\""), std::string::npos) << junit;
  EXPECT_NE(junit.find("name=\"exact_flow_rate\"><failure message="), std::string::npos) << junit;
}

INSTANTIATE_TEST_SUITE_P(
    Verify, RefusedInput,
    ::testing::Values(BadInput{"verify inside verify", "run verify --set studies=verify", {"'studies'", "itself"}},
                      BadInput{"an unknown study in verify", "run verify --set studies=contraction-flw",
                               {"unknown study 'contraction-flw'", "contraction-flow"}},
                      BadInput{"a repeated study in verify", "run verify --set studies=bench,bench",
                               {"'studies'", "'bench' is repeated"}},
                      BadInput{"a study's check bound that is not a number",
                               "run verify --set channel-reference.check.exact_error=small",
                               {"'channel-reference.check.exact_error'", "not a number"}}),
    bad_input_name);

}  // namespace
