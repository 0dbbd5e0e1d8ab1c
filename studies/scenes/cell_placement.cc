#include "studies/scenes/cell_placement.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numeric>
#include <random>
#include <sstream>
#include <stdexcept>

namespace studies {

namespace {

// The bounding box of the cell turned by an angle, about its centre.
struct Box {
  double x_lo = 0.0, x_hi = 0.0, y_lo = 0.0, y_hi = 0.0;
  double width() const { return x_hi - x_lo; }
  double height() const { return y_hi - y_lo; }
};

Box box_at(const coupling::EvansFungShape& shape, int points, double angle) {
  const sph::Contour c = shape.contour(points, 0.0, 0.0, angle);
  const auto [x_lo, x_hi] = std::minmax_element(c.x.begin(), c.x.end());
  const auto [y_lo, y_hi] = std::minmax_element(c.y.begin(), c.y.end());
  return {*x_lo, *x_hi, *y_lo, *y_hi};
}

double point_to_segment(double px, double py, double ax, double ay, double bx, double by) {
  const double ex = bx - ax, ey = by - ay, l2 = ex * ex + ey * ey;
  const double t = l2 > 0.0 ? std::clamp(((px - ax) * ex + (py - ay) * ey) / l2, 0.0, 1.0) : 0.0;
  return std::hypot(px - ax - t * ex, py - ay - t * ey);
}

// The least distance of a's vertices to b's edges, b shifted by shift_x.
double vertices_to_edges(const sph::Contour& a, const sph::Contour& b, double shift_x) {
  double d = std::numeric_limits<double>::infinity();
  const std::size_t n = b.size();
  for (std::size_t i = 0; i < a.size(); ++i)
    for (std::size_t k = 0; k < n; ++k) {
      const std::size_t l = (k + 1) % n;
      d = std::min(d, point_to_segment(a.x[i], a.y[i], b.x[k] + shift_x, b.y[k], b.x[l] + shift_x, b.y[l]));
    }
  return d;
}

}  // namespace

double contour_distance(const sph::Contour& a, const sph::Contour& b, double shift_x) {
  sph::Contour unshifted_a = a;
  for (double& x : unshifted_a.x) x -= shift_x;
  return std::min(vertices_to_edges(a, b, shift_x), vertices_to_edges(b, unshifted_a, 0.0));
}

Placement place_cells(const coupling::EvansFungShape& shape, const PlacementRequest& r) {
  const double width = r.upper_wall - r.lower_wall, period = r.period;
  if (!(period > 0.0) || !(width > 0.0) || !(r.wall_gap >= 0.0) || !(r.cell_gap >= 0.0) || r.membrane_points < 3)
    throw std::invalid_argument("cell placement: a channel of positive length and width, gaps >= 0 and at least 3 "
                                "membrane points are needed");
  if (!(r.hematocrit > 0.0 && r.hematocrit < 1.0)) {
    std::ostringstream m;
    m << "hematocrit " << r.hematocrit << " is not allowed; allowed: 0 < H < 1";
    throw std::invalid_argument(m.str());
  }
  const double cell_area = shape.area();
  const int cells = std::max(1, static_cast<int>(std::lround(r.hematocrit * width * period / cell_area)));
  const double band = width - 2.0 * r.wall_gap;  // where the membranes may be

  // The slots: the fewest that hold the cells, with the most room left around a cell in its best
  // orientation (long axis along the flow, 0, or across it, pi/2).
  const Box orientations[2] = {box_at(shape, r.membrane_points, 0.0), box_at(shape, r.membrane_points, 0.5 * M_PI)};
  double best_room = -1.0, largest = 0.0;
  int rows = 0, columns = 0, orientation = 0;
  for (int o = 0; o < 2; ++o) {
    const Box& b = orientations[o];
    for (int n_rows = 1;; ++n_rows) {
      const double inner_height = (band + r.cell_gap) / n_rows - r.cell_gap;
      if (inner_height < b.height()) break;
      const int most_columns = static_cast<int>(std::floor(period / (b.width() + r.cell_gap)));
      largest = std::max(largest, double(n_rows) * most_columns);
      const int n_columns = (cells + n_rows - 1) / n_rows;
      const double inner_width = period / n_columns - r.cell_gap;
      if (inner_width < b.width()) continue;
      const double room = std::min(inner_width - b.width(), inner_height - b.height());
      if (room > best_room) {
        best_room = room;
        rows = n_rows;
        columns = n_columns;
        orientation = o;
      }
    }
  }
  Placement placement;
  placement.largest_hematocrit = largest * cell_area / (width * period);
  if (rows == 0) {
    std::ostringstream m;
    m << "hematocrit " << r.hematocrit << " needs " << cells << " cells of area " << cell_area << " m^2 in the "
      << width << " m x " << period << " m channel; with the gaps (" << r.wall_gap << " m to the walls, " << r.cell_gap
      << " m between cells) at most " << largest << " fit; allowed: hematocrit <= " << placement.largest_hematocrit
      << " here (a longer or wider channel holds more)";
    throw std::invalid_argument(m.str());
  }
  placement.rows = rows;
  placement.columns = columns;
  placement.hematocrit = cells * cell_area / (width * period);

  const double slot_width = period / columns, slot_height = (band + r.cell_gap) / rows;
  const double inner_width = slot_width - r.cell_gap, inner_height = slot_height - r.cell_gap;
  const double base = orientation == 0 ? 0.0 : 0.5 * M_PI;
  // The largest turn (whole degrees) from the base orientation that still fits the slot; the shape
  // is symmetric about both axes, so a turn either way needs the same room.
  double largest_turn = 0.0;
  for (int degrees = 1; degrees <= 90; ++degrees) {
    const Box b = box_at(shape, r.membrane_points, base + degrees * M_PI / 180.0);
    if (b.width() > inner_width || b.height() > inner_height) break;
    largest_turn = degrees * M_PI / 180.0;
  }

  std::mt19937 random(r.seed);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  std::vector<double> row_shift(rows);
  for (double& s : row_shift) s = slot_width * unit(random);
  std::vector<int> slots(rows * columns);
  std::iota(slots.begin(), slots.end(), 0);
  std::shuffle(slots.begin(), slots.end(), random);
  slots.resize(cells);
  std::sort(slots.begin(), slots.end());  // the cells in slot order: row by row along the flow
  for (int slot : slots) {
    const int row = slot / columns, column = slot % columns;
    PlacedCell c;
    c.angle = base + largest_turn * (2.0 * unit(random) - 1.0);
    const Box b = box_at(shape, r.membrane_points, c.angle);
    const double x0 = row_shift[row] + column * slot_width + 0.5 * r.cell_gap;
    const double y0 = r.lower_wall + r.wall_gap + row * slot_height;
    c.x = x0 - b.x_lo + (inner_width - b.width()) * unit(random);
    c.y = y0 - b.y_lo + (inner_height - b.height()) * unit(random);
    c.x -= period * std::floor(c.x / period);
    c.contour = shape.contour(r.membrane_points, c.x, c.y, c.angle);
    placement.cells.push_back(std::move(c));
  }
  return placement;
}

}  // namespace studies
