// deal.II's ConvergenceTable behind a header without deal.II (the mesh-convergence
// tables as text, Markdown and LaTeX, with the rates deal.II computes), so that the study
// drivers that fill it compile in seconds.
#pragma once

#include <memory>
#include <string>

namespace reference_fem {

class ConvergenceTable {
 public:
  ConvergenceTable();
  ~ConvergenceTable();

  // A row is complete when every column has a value for it (deal.II's add_value semantics).
  void add_value(const std::string& column, double value, int precision = 3, bool scientific = true);
  void add_value(const std::string& column, unsigned long long value);  // counts
  void add_value(const std::string& column, const std::string& value);
  // The observed order between successive rows: log2(e_(k-1) / e_k), one refinement per row
  // (ConvergenceTable::reduction_rate_log2).
  void evaluate_rates(const std::string& column);

  std::string text() const;
  std::string markdown() const;  // from deal.II's org-mode table
  std::string latex(const std::string& caption) const;

 private:
  struct Implementation;
  std::unique_ptr<Implementation> implementation_;
};

}  // namespace reference_fem
