#include "convergence_table.h"

#include <deal.II/base/convergence_table.h>

#include <algorithm>
#include <set>
#include <sstream>

namespace reference_fem {

namespace {

// Column names go into LaTeX as they are: escape what TeX reads as commands.
std::string latex_escape(const std::string& text) {
  std::string out;
  for (char c : text) {
    if (c == '_' || c == '%' || c == '&' || c == '#') out += '\\';
    if (c == '^') {
      out += "\\^{}";
      continue;
    }
    if (c == '|') {
      out += "$|$";
      continue;
    }
    out += c;
  }
  return out;
}

}  // namespace

struct ConvergenceTable::Implementation {
  dealii::ConvergenceTable table;
  std::set<std::string> known;
  void first_value(const std::string& column) {
    if (known.insert(column).second) table.set_tex_caption(column, latex_escape(column));
  }
};

ConvergenceTable::ConvergenceTable() : implementation_(std::make_unique<Implementation>()) {}
ConvergenceTable::~ConvergenceTable() = default;

void ConvergenceTable::add_value(const std::string& column, double value, int precision, bool scientific) {
  const bool first = implementation_->known.count(column) == 0;
  implementation_->table.add_value(column, value);
  implementation_->first_value(column);
  if (first) {
    implementation_->table.set_precision(column, precision);
    implementation_->table.set_scientific(column, scientific);
  }
}

void ConvergenceTable::add_value(const std::string& column, unsigned long long value) {
  implementation_->table.add_value(column, value);
  implementation_->first_value(column);
}

void ConvergenceTable::add_value(const std::string& column, const std::string& value) {
  implementation_->table.add_value(column, value);
  implementation_->first_value(column);
}

void ConvergenceTable::evaluate_rates(const std::string& column) {
  implementation_->table.evaluate_convergence_rates(column, dealii::ConvergenceTable::reduction_rate_log2);
  implementation_->table.set_precision(column + "red.rate.log2", 2);
}

std::string ConvergenceTable::text() const {
  std::ostringstream out;
  implementation_->table.write_text(out, dealii::TableHandler::table_with_headers);
  return out.str();
}

std::string ConvergenceTable::markdown() const {
  // Org mode writes "| a | b |" rows (column names must not hold '|'); Markdown also wants a
  // rule "| --- | --- |" under the header.
  std::ostringstream org;
  implementation_->table.write_text(org, dealii::TableHandler::org_mode_table);
  std::istringstream lines(org.str());
  std::ostringstream out;
  std::string line;
  for (bool header = true; std::getline(lines, line); header = false) {
    out << line << "\n";
    if (header) {
      const auto columns = std::count(line.begin(), line.end(), '|') - 1;
      out << "|";
      for (long k = 0; k < columns; ++k) out << " --- |";
      out << "\n";
    }
  }
  return out.str();
}

std::string ConvergenceTable::latex(const std::string& caption) const {
  dealii::ConvergenceTable copy = implementation_->table;
  copy.set_tex_table_caption(latex_escape(caption));
  std::ostringstream out;
  copy.write_tex(out, false);  // the table alone, to \input into a document as the others are
  // deal.II places it [H], which needs the float package; the others need none.
  std::string tex = out.str();
  const std::string here = "\\begin{table}[H]";
  for (std::size_t at = tex.find(here); at != std::string::npos; at = tex.find(here, at))
    tex.replace(at, here.size(), "\\begin{table}[htbp]");
  return tex;
}

}  // namespace reference_fem
