#include <gtest/gtest.h>

#include "studies/table.h"

namespace {

TEST(Table, WritesTextMarkdownAndLatex) {
  studies::Table t({"n across", "L2_rel"});
  t.add_row({"20", studies::Table::scientific(2.9551e-3)});
  t.add_row({"40", studies::Table::scientific(5.8e-4)});
  EXPECT_EQ(t.text(), "n across     L2_rel\n      20  2.955e-03\n      40  5.800e-04\n");
  EXPECT_EQ(t.markdown(), "| n across | L2_rel |\n| ---: | ---: |\n| 20 | 2.955e-03 |\n| 40 | 5.800e-04 |\n");
  const std::string latex = t.latex("errors, 100%");
  EXPECT_NE(latex.find("\\begin{tabular}{rr}"), std::string::npos);
  EXPECT_NE(latex.find("n across & L2\\_rel \\\\"), std::string::npos);
  EXPECT_NE(latex.find("\\caption{errors, 100\\%}"), std::string::npos);
  EXPECT_THROW(t.add_row({"1"}), std::logic_error);
}

}  // namespace
