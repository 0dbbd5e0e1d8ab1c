// A cell's passage through a throat, read from its diagnostics (docs/physics.md section 3,
// "Stiffness screen"): when its front, centroid and rear cross the throat's entry and exit, the
// transit and the entry delay, the membrane's largest strain and bending while it touches the
// throat, and whether it passed or was blocked.
#pragma once

#include <vector>

#include "studies/scenes/cell_scene.h"

namespace studies {

struct ThroatPassage {
  bool passed = false;  // the centroid reached the exit; otherwise blocked (or not there yet)
  // NaN where the crossing did not happen.
  double front_in = 0.0, rear_in = 0.0;        // the cell's front and rear past the entry
  double entry_delay = 0.0;                    // rear_in - front_in
  double centroid_in = 0.0, centroid_out = 0.0;  // the centroid past the entry and the exit
  double transit = 0.0;                        // centroid_out - centroid_in, NaN unless passed
  // The largest over the diagnostics at which the cell touches the throat (its front past the
  // entry, its rear before the exit); NaN if it never does.
  double max_strain = 0.0, max_bending_measure = 0.0;
};

ThroatPassage throat_passage(const std::vector<CellDiagnostics>& history, double entry, double exit);

// A cell blocked in the throat: its front past the entry at `last` and at the diagnostics `window`
// earlier, and its centroid advanced less than `distance` between them. `history` holds the
// diagnostics before `last`, in time order.
bool blocked_in_throat(const CellDiagnostics& last, const std::vector<CellDiagnostics>& history, double entry,
                       double window, double distance);

}  // namespace studies
