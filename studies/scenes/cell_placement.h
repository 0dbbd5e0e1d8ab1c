// Red cells placed in a straight periodic channel at a target hematocrit, without overlap
// (docs/physics.md section 3, "Suspensions"). The channel is cut into equal slots, rows across and
// columns along the flow, as few as hold the cells and as large as possible; each cell takes a
// slot chosen at random, its long axis along or across the flow (whichever leaves more room)
// turned by a random angle as far as the slot allows, and its centre placed at random within
// what the slot leaves; each row of slots is shifted along the flow by a random amount. Every
// membrane stays at least `wall_gap` from the walls and `cell_gap` from every other membrane
// (across the periodic seam too). Everything random comes from the seed: the same request gives
// the same cells.
#pragma once

#include <vector>

#include "coupling/red_cell_shape.h"
#include "sph/contour.h"

namespace studies {

struct PlacementRequest {
  double period = 0.0;                   // L, m
  double lower_wall = 0.0, upper_wall = 0.0;  // y of the walls, m
  double wall_gap = 0.0;                 // least distance of a membrane to a wall, m
  double cell_gap = 0.0;                 // least distance between two membranes, m
  double hematocrit = 0.0;               // target: the cells' area over the channel's, 0 < H < 1
  unsigned seed = 1;
  int membrane_points = 0;               // vertices of each cell's contour
};

struct PlacedCell {
  double x = 0.0, y = 0.0;  // centre, m (x in [0, L))
  double angle = 0.0;       // of the long axis from the flow direction, rad
  sph::Contour contour;     // counterclockwise, unwrapped about x
};

struct Placement {
  std::vector<PlacedCell> cells;
  double hematocrit = 0.0;  // reached: N A0 / (W L), the nearest to the target a whole number of cells gives
  int rows = 0, columns = 0;
  double largest_hematocrit = 0.0;  // that the slots of this channel could hold
};

// Throws std::invalid_argument, naming the largest hematocrit that fits, when the cells cannot be
// placed (too many for the channel, or a channel too narrow for one cell).
Placement place_cells(const coupling::EvansFungShape& shape, const PlacementRequest& request);

// The least distance between two contours (vertices to edges both ways), the second shifted by
// `shift_x` along x.
double contour_distance(const sph::Contour& a, const sph::Contour& b, double shift_x = 0.0);

}  // namespace studies
