#include <gtest/gtest.h>

#include <sstream>
#include <string>
#include <vector>

#include "studies/harness/table.h"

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
  // What LaTeX reads as commands is escaped: a check's bound, a unit with a power, a bar.
  studies::Table bound({"bound [m^2/s]", "|u|"});
  bound.add_row({"<= 0.01", "a > b, {c}, $d, ~e, \\f"});
  const std::string escaped = bound.latex("checks");
  EXPECT_NE(escaped.find("bound [m\\^{}2/s] & \\textbar{}u\\textbar{} \\\\"), std::string::npos) << escaped;
  EXPECT_NE(escaped.find("\\textless{}= 0.01 & a \\textgreater{} b, \\{c\\}, \\$d, \\textasciitilde{}e, "
                         "\\textbackslash{}f"),
            std::string::npos)
      << escaped;
  EXPECT_THROW(t.add_row({"1"}), std::logic_error);
}

// A bar in a cell (|u|, a check's |Q - Q_FE| / Q_FE) is escaped, so that every row has the rule's
// cells (GitHub's pipe tables), and read back as it was.
TEST(Table, EscapesBarsInMarkdownCells) {
  studies::Table t({"run", "max |area drift|"});
  t.add_row({"a|b", "|x|"});
  const std::string md = t.markdown();
  EXPECT_EQ(md, "| run | max \\|area drift\\| |\n| ---: | ---: |\n| a\\|b | \\|x\\| |\n");
  std::istringstream lines(md);
  std::vector<std::vector<std::string>> rows;
  for (std::string line; std::getline(lines, line);) rows.push_back(studies::Table::markdown_cells(line));
  ASSERT_EQ(rows.size(), 3u);
  EXPECT_EQ(rows[0], (std::vector<std::string>{"run", "max |area drift|"}));
  EXPECT_EQ(rows[1].size(), 2u);
  EXPECT_EQ(rows[2], (std::vector<std::string>{"a|b", "|x|"}));
  EXPECT_EQ(studies::Table::markdown_cells("| a | b"), (std::vector<std::string>{"a", "b"}));  // no closing bar
}

}  // namespace
