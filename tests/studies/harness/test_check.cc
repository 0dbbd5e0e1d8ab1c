// The checks of a study (studies/harness/check.h): a bound holds or not, NaN holds none, a bound is a
// parameter check.NAME that --set can tighten, and the verdict's outputs carry every check with
// its value and bound as numbers, the failures first.
#include <gtest/gtest.h>

#include <cmath>
#include <sstream>

#include "studies/harness/check.h"
#include "studies/harness/input_error.h"
#include "studies/harness/table.h"

namespace {

using studies::Bound;
using studies::BoundKind;
using studies::CheckDefinition;

const CheckDefinition upper{"error", "an error", "", BoundKind::at_most, "1e-2", "1e-1", "a reference", "a reason"};
const CheckDefinition lower{"order", "an order", "", BoundKind::at_least, "1.5", "1.5", "a reference", "a reason"};
const CheckDefinition range{"ratio", "a ratio", "", BoundKind::within, "1,1.5", "1,1.5", "a reference", "a reason"};

TEST(Bound, HoldsOnItsSideOnlyAndNeverForNaN) {
  const Bound at_most{BoundKind::at_most, 0.0, 2.0}, at_least{BoundKind::at_least, 1.0, 0.0},
      within{BoundKind::within, 1.0, 1.5};
  EXPECT_TRUE(at_most.holds(2.0));
  EXPECT_FALSE(at_most.holds(2.0000001));
  EXPECT_TRUE(at_least.holds(1.0));
  EXPECT_FALSE(at_least.holds(0.999));
  EXPECT_TRUE(within.holds(1.2));
  EXPECT_FALSE(within.holds(0.99));
  EXPECT_FALSE(within.holds(1.51));
  for (const Bound& b : {at_most, at_least, within}) {
    EXPECT_FALSE(b.holds(std::nan(""))) << b.text();
    EXPECT_FALSE(b.holds(INFINITY)) << b.text();
  }
  EXPECT_EQ(at_most.text(), "<= 2");
  EXPECT_EQ(at_least.text(), ">= 1");
  EXPECT_EQ(within.text(), "in [1, 1.5]");
}

TEST(Verdict, ReadsEachBoundFromItsParameterWithTheVariantsDefault) {
  studies::ParameterSet full, quick;
  for (const CheckDefinition* d : {&upper, &lower, &range}) {
    studies::declare_check(full, *d, false);
    studies::declare_check(quick, *d, true);
  }
  EXPECT_DOUBLE_EQ(studies::bound_of(full, upper).upper, 1e-2);
  EXPECT_DOUBLE_EQ(studies::bound_of(quick, upper).upper, 1e-1);
  // The parameter says what it bounds, against what and why.
  const std::string meaning = full.all().front().meaning;
  for (const char* part : {"upper bound", "an error", "a reference", "a reason"})
    EXPECT_NE(meaning.find(part), std::string::npos) << part;

  full.set("check.error", "1e-3");
  full.set("check.ratio", "0.5,2");
  studies::Verdict verdict(full, "a-study");
  verdict.add(upper, "n = 20", 2e-3, 4.0);  // the bound scaled: 4e-3
  verdict.add(upper, "n = 40", 2e-3);
  verdict.add(lower, "", 1.4);
  verdict.add(range, "", 1.9);
  const auto& checks = verdict.checks();
  ASSERT_EQ(checks.size(), 4u);
  EXPECT_TRUE(checks[0].passed());
  EXPECT_DOUBLE_EQ(checks[0].bound.upper, 4e-3);
  EXPECT_FALSE(checks[1].passed());
  EXPECT_FALSE(checks[2].passed());
  EXPECT_TRUE(checks[3].passed());
  EXPECT_EQ(studies::failures(checks), 2u);
  EXPECT_EQ(checks[1].statement(), "a-study: error [n = 40] = 0.002, bound <= 0.001 (an error)");
}

TEST(Verdict, ARangeIsTwoOrderedNumbers) {
  studies::ParameterSet p;
  studies::declare_check(p, range, false);
  for (const char* bad : {"1", "1.5,1", "1,x", "1,2,3"})
    EXPECT_THROW(p.set("check.ratio", bad), studies::InputError) << bad;
  EXPECT_NO_THROW(p.set("check.ratio", "-1,1"));
}

TEST(Verdict, OutputsCarryTheNumbersAndPutTheFailuresFirst) {
  studies::ParameterSet p;
  studies::declare_check(p, upper, false);
  studies::declare_check(p, range, false);
  studies::Verdict verdict(p, "a-study");
  verdict.add(upper, "passes", 1e-3);
  verdict.add(upper, "fails", 1.0);
  verdict.add(range, "not measured", std::nan(""));
  const nlohmann::json j = studies::checks_json(verdict.checks());
  ASSERT_EQ(j.size(), 3u);
  EXPECT_DOUBLE_EQ(j[0]["value"].get<double>(), 1e-3);
  EXPECT_DOUBLE_EQ(j[0]["upper"].get<double>(), 1e-2);
  EXPECT_FALSE(j[0].contains("lower"));
  EXPECT_TRUE(j[0]["passed"].get<bool>());
  EXPECT_FALSE(j[1]["passed"].get<bool>());
  EXPECT_TRUE(j[2]["value"].is_null());  // JSON has no NaN
  EXPECT_DOUBLE_EQ(j[2]["lower"].get<double>(), 1.0);
  EXPECT_FALSE(j[2]["passed"].get<bool>());

  const std::string markdown = studies::checks_table(verdict.checks()).markdown();
  const auto fails = markdown.find("| fails |"), missing = markdown.find("| not measured |"),
             passes = markdown.find("| passes |");
  ASSERT_NE(passes, std::string::npos);
  EXPECT_LT(fails, passes);
  EXPECT_LT(missing, passes);

  std::ostringstream printed;
  studies::print_verdict(printed, verdict.checks());
  EXPECT_NE(printed.str().find("verdict: FAIL, 2 of 3 checks failed"), std::string::npos) << printed.str();
  EXPECT_NE(printed.str().find("a-study: error [fails] = 1, bound <= 0.01"), std::string::npos) << printed.str();
}

}  // namespace
