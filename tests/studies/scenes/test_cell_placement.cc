// Red cells placed in a periodic channel (studies/scenes/cell_placement.h): the whole number of
// cells nearest the target hematocrit, every membrane clear of the walls and of every other
// membrane (across the periodic seam too) by the gaps asked for, the same cells from the same
// seed and others from another, and a hematocrit the channel cannot hold refused with the
// largest it can.
#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>
#include <string>

#include "studies/scenes/cell_placement.h"

namespace {

const coupling::EvansFungShape shape;

studies::PlacementRequest request(double width, double length, double hematocrit, unsigned seed = 7) {
  studies::PlacementRequest r;
  r.period = length;
  r.lower_wall = 0.0;
  r.upper_wall = width;
  r.wall_gap = 0.5e-6;
  r.cell_gap = 0.35e-6;
  r.hematocrit = hematocrit;
  r.seed = seed;
  r.membrane_points = shape.particles_for_spacing(0.5e-6);
  return r;
}

void expect_clear(const studies::Placement& p, const studies::PlacementRequest& r) {
  const double relative = 1e-9;  // of a gap: the contours' own rounding
  for (std::size_t a = 0; a < p.cells.size(); ++a) {
    const studies::PlacedCell& c = p.cells[a];
    EXPECT_GE(c.x, 0.0);
    EXPECT_LT(c.x, r.period);
    for (double y : c.contour.y) {
      EXPECT_GE(y, r.lower_wall + r.wall_gap * (1.0 - relative)) << "cell " << a;
      EXPECT_LE(y, r.upper_wall - r.wall_gap * (1.0 - relative)) << "cell " << a;
    }
    EXPECT_NEAR(c.contour.area(), shape.area(), 1e-9 * shape.area());
    for (std::size_t b = a + 1; b < p.cells.size(); ++b)
      for (double shift : {-r.period, 0.0, r.period})
        EXPECT_GE(studies::contour_distance(c.contour, p.cells[b].contour, shift), r.cell_gap * (1.0 - relative))
            << "cells " << a << " and " << b << ", shift " << shift;
    // A cell and its own periodic image: the period is longer than the cell.
    EXPECT_GE(studies::contour_distance(c.contour, c.contour, r.period), r.cell_gap * (1.0 - relative));
  }
}

TEST(CellPlacement, TheNearestWholeNumberOfCellsClearOfWallsAndOfEachOther) {
  for (double width : {10e-6, 20e-6, 40e-6})
    for (double hematocrit : {0.1, 0.3, 0.45}) {
      const double length = 100e-6;
      const studies::PlacementRequest r = request(width, length, hematocrit);
      const studies::Placement p = studies::place_cells(shape, r);
      SCOPED_TRACE("W = " + std::to_string(width) + ", H = " + std::to_string(hematocrit));
      const double target_cells = hematocrit * width * length / shape.area();
      EXPECT_EQ(double(p.cells.size()), std::max(1.0, std::round(target_cells)));
      EXPECT_NEAR(p.hematocrit, hematocrit, 0.5 * shape.area() / (width * length) + 1e-12);
      EXPECT_GE(p.rows * p.columns, int(p.cells.size()));
      expect_clear(p, r);
    }
}

TEST(CellPlacement, TheSameSeedGivesTheSameCellsAndAnotherSeedOthers) {
  const studies::Placement a = studies::place_cells(shape, request(20e-6, 100e-6, 0.2, 7));
  const studies::Placement b = studies::place_cells(shape, request(20e-6, 100e-6, 0.2, 7));
  const studies::Placement c = studies::place_cells(shape, request(20e-6, 100e-6, 0.2, 8));
  ASSERT_EQ(a.cells.size(), b.cells.size());
  ASSERT_EQ(a.cells.size(), c.cells.size());
  std::size_t moved = 0;
  for (std::size_t k = 0; k < a.cells.size(); ++k) {
    EXPECT_EQ(a.cells[k].x, b.cells[k].x);
    EXPECT_EQ(a.cells[k].y, b.cells[k].y);
    EXPECT_EQ(a.cells[k].angle, b.cells[k].angle);
    if (std::hypot(a.cells[k].x - c.cells[k].x, a.cells[k].y - c.cells[k].y) > 0.1e-6) ++moved;
  }
  EXPECT_GT(moved, a.cells.size() / 2) << "another seed places the cells elsewhere";
  // At this hematocrit the slots leave room to turn: the orientations vary.
  double lowest = a.cells[0].angle, highest = lowest;
  for (const auto& cell : a.cells) {
    lowest = std::min(lowest, cell.angle);
    highest = std::max(highest, cell.angle);
  }
  EXPECT_GT(highest - lowest, 10.0 * M_PI / 180.0);
}

TEST(CellPlacement, AHematocritTheChannelCannotHoldIsRefusedWithTheLargestItCan) {
  const studies::PlacementRequest fits = request(5e-6, 40e-6, 0.2);
  const double largest = studies::place_cells(shape, fits).largest_hematocrit;
  ASSERT_GT(largest, 0.0);
  ASSERT_LT(largest, 0.45) << "a 5 um channel holds cells in one file only";
  // Just below the largest, the cells fit; one cell more, they do not.
  studies::PlacementRequest r = fits;
  r.hematocrit = largest;
  expect_clear(studies::place_cells(shape, r), r);
  r.hematocrit = largest + shape.area() / (5e-6 * 40e-6);
  try {
    studies::place_cells(shape, r);
    FAIL() << "hematocrit " << r.hematocrit << " was placed in a channel that holds " << largest;
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("allowed: hematocrit <= "), std::string::npos) << e.what();
  }
  r = request(2e-6, 40e-6, 0.1);  // narrower than a cell is thick
  EXPECT_THROW(studies::place_cells(shape, r), std::invalid_argument);
}

}  // namespace
