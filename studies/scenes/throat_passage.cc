#include "studies/scenes/throat_passage.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "studies/scenes/cell_run.h"

namespace studies {

namespace {
const double not_a_number = std::numeric_limits<double>::quiet_NaN();

double larger(double a, double b) { return std::isnan(a) ? b : std::max(a, b); }
}  // namespace

ThroatPassage throat_passage(const std::vector<CellDiagnostics>& history, double entry, double exit) {
  ThroatPassage t;
  t.passed = !history.empty() && history.back().centroid_x >= exit;
  t.front_in = crossing_time(history, &CellDiagnostics::front_x, entry);
  t.rear_in = crossing_time(history, &CellDiagnostics::rear_x, entry);
  t.entry_delay = t.rear_in - t.front_in;
  t.centroid_in = crossing_time(history, &CellDiagnostics::centroid_x, entry);
  t.centroid_out = crossing_time(history, &CellDiagnostics::centroid_x, exit);
  t.transit = t.passed ? t.centroid_out - t.centroid_in : not_a_number;
  t.max_strain = t.max_bending_measure = not_a_number;
  for (const CellDiagnostics& d : history)
    if (d.front_x >= entry && d.rear_x <= exit) {
      t.max_strain = larger(t.max_strain, d.max_strain);
      t.max_bending_measure = larger(t.max_bending_measure, d.bending_measure);
    }
  return t;
}

bool blocked_in_throat(const CellDiagnostics& last, const std::vector<CellDiagnostics>& history, double entry,
                       double window, double distance) {
  if (last.front_x < entry) return false;
  for (auto it = history.rbegin(); it != history.rend(); ++it)
    if (it->time <= last.time - window * (1.0 - 1e-9))
      return it->front_x >= entry && last.centroid_x - it->centroid_x < distance;
  return false;  // not yet `window` of diagnostics
}

}  // namespace studies
