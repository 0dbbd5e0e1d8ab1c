// A results table written as aligned text, Markdown and LaTeX (the three forms of deal.II's
// ConvergenceTable, without pulling deal.II into SPH-only studies).
#pragma once

#include <string>
#include <vector>

namespace studies {

class Table {
 public:
  explicit Table(std::vector<std::string> headers) : headers_(std::move(headers)) {}
  // One cell per header, already formatted.
  void add_row(std::vector<std::string> cells);

  std::string text() const;
  // A pipe table (GitHub's): a `|` in a cell is written `\|`, so every row has as many cells as
  // the rule under the header.
  std::string markdown() const;
  // A table environment to \input into a LaTeX document (no package needed); every character
  // LaTeX reads as a command is escaped.
  std::string latex(const std::string& caption) const;
  // The cells of one row of a pipe table, trimmed, `\|` read back as `|`.
  static std::vector<std::string> markdown_cells(const std::string& line);

  static std::string scientific(double value, int digits = 3);
  static std::string fixed(double value, int digits = 2);

 private:
  std::vector<std::string> headers_;
  std::vector<std::vector<std::string>> rows_;
};

}  // namespace studies
