// The study `verify` end to end (issue 5): the chosen studies' quick variants run into their own
// folders and one report holds their tables, their plots (embedded in the HTML) and what each was
// compared with; bad inputs are refused before anything runs.
#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "rbc_study_command.h"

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
                                  std::string("| startup-comparison | completed |"), std::string("Compared with:"),
                                  std::string("SUNDIALS"), std::string("**errors**")})
    EXPECT_NE(md.find(part), std::string::npos) << part;
  EXPECT_NE(html.find("<h2>startup-comparison</h2>"), std::string::npos);
  EXPECT_NE(html.find("<th>case</th>"), std::string::npos);  // the errors table, as HTML
  if (std::system("/usr/bin/python3 -c 'import matplotlib, h5py' > /dev/null 2>&1") == 0) {
    EXPECT_NE(html.find("<img alt=\"startup-comparison: profiles"), std::string::npos);
    EXPECT_NE(html.find("src=\"data:image/png;base64,iVBORw0KGgo"), std::string::npos);  // a PNG, inline
  }
}

INSTANTIATE_TEST_SUITE_P(
    Issue5Verify, RefusedInput,
    ::testing::Values(BadInput{"verify inside verify", "run verify --set studies=verify", {"'studies'", "itself"}},
                      BadInput{"an unknown study in verify", "run verify --set studies=contraction-flw",
                               {"unknown study 'contraction-flw'", "contraction-flow"}},
                      BadInput{"a repeated study in verify", "run verify --set studies=bench,bench",
                               {"'studies'", "'bench' is repeated"}}),
    bad_input_name);

}  // namespace
