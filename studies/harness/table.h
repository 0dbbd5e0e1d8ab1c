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
  std::string markdown() const;
  std::string latex(const std::string& caption) const;

  static std::string scientific(double value, int digits = 3);
  static std::string fixed(double value, int digits = 2);

 private:
  std::vector<std::string> headers_;
  std::vector<std::vector<std::string>> rows_;
};

}  // namespace studies
