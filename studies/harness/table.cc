#include "studies/harness/table.h"

#include <algorithm>
#include <cmath>
#include <iomanip>
#include <sstream>
#include <stdexcept>

namespace studies {

void Table::add_row(std::vector<std::string> cells) {
  if (cells.size() != headers_.size()) throw std::logic_error("Table: row size differs from headers");
  rows_.push_back(std::move(cells));
}

std::string Table::scientific(double value, int digits) {
  if (!std::isfinite(value)) return "-";
  std::ostringstream s;
  s << std::scientific << std::setprecision(digits) << value;
  return s.str();
}

std::string Table::fixed(double value, int digits) {
  if (!std::isfinite(value)) return "-";
  std::ostringstream s;
  s << std::fixed << std::setprecision(digits) << value;
  return s.str();
}

std::string Table::text() const {
  std::vector<std::size_t> width(headers_.size());
  for (std::size_t c = 0; c < headers_.size(); ++c) {
    width[c] = headers_[c].size();
    for (const auto& row : rows_) width[c] = std::max(width[c], row[c].size());
  }
  std::ostringstream out;
  auto line = [&](const std::vector<std::string>& cells) {
    for (std::size_t c = 0; c < cells.size(); ++c)
      out << (c ? "  " : "") << std::setw(static_cast<int>(width[c])) << cells[c];
    out << "\n";
  };
  line(headers_);
  for (const auto& row : rows_) line(row);
  return out.str();
}

std::string Table::markdown() const {
  std::ostringstream out;
  auto line = [&](const std::vector<std::string>& cells) {
    out << "|";
    for (const auto& cell : cells) {
      out << " ";
      for (char ch : cell) out << (ch == '|' ? "\\|" : std::string(1, ch));
      out << " |";
    }
    out << "\n";
  };
  line(headers_);
  out << "|";
  for (std::size_t c = 0; c < headers_.size(); ++c) out << " ---: |";
  out << "\n";
  for (const auto& row : rows_) line(row);
  return out.str();
}

std::vector<std::string> Table::markdown_cells(const std::string& line) {
  std::vector<std::string> cells;
  const std::size_t first = line.find('|');
  if (first == std::string::npos) return cells;
  std::string cell;
  auto close_cell = [&] {
    const auto a = cell.find_first_not_of(' '), b = cell.find_last_not_of(' ');
    cells.push_back(a == std::string::npos ? "" : cell.substr(a, b - a + 1));
    cell.clear();
  };
  for (std::size_t k = first + 1; k < line.size(); ++k) {
    if (line[k] == '\\' && k + 1 < line.size() && line[k + 1] == '|')
      cell += '|', ++k;
    else if (line[k] == '|')
      close_cell();
    else
      cell += line[k];
  }
  if (cell.find_first_not_of(' ') != std::string::npos) close_cell();  // a last cell without its closing bar
  return cells;
}

std::string Table::latex(const std::string& caption) const {
  // Every character LaTeX reads as a command, in text mode.
  auto escape = [](const std::string& s) {
    std::string r;
    for (char ch : s) {
      switch (ch) {
        case '_': case '%': case '&': case '#': case '$': case '{': case '}': r += '\\', r += ch; break;
        case '^': r += "\\^{}"; break;
        case '~': r += "\\textasciitilde{}"; break;
        case '|': r += "\\textbar{}"; break;
        case '<': r += "\\textless{}"; break;
        case '>': r += "\\textgreater{}"; break;
        case '\\': r += "\\textbackslash{}"; break;
        default: r += ch;
      }
    }
    return r;
  };
  std::ostringstream out;
  out << "\\begin{table}\n\\centering\n\\begin{tabular}{" << std::string(headers_.size(), 'r') << "}\n\\hline\n";
  for (std::size_t c = 0; c < headers_.size(); ++c) out << (c ? " & " : "") << escape(headers_[c]);
  out << " \\\\\n\\hline\n";
  for (const auto& row : rows_) {
    for (std::size_t c = 0; c < row.size(); ++c) out << (c ? " & " : "") << escape(row[c]);
    out << " \\\\\n";
  }
  out << "\\hline\n\\end{tabular}\n\\caption{" << escape(caption) << "}\n\\end{table}\n";
  return out.str();
}

}  // namespace studies
