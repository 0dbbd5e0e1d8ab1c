// A cell's passage through a throat from its diagnostics (studies/scenes/throat_passage.h): a
// cell moving at a constant speed crosses the entry and exit when the lines say, its entry delay
// is its length over its speed, its strain is taken only while it touches the throat; a cell that
// stops in the throat is blocked (no transit) once it has stood still for the window, not before,
// and not while it is still approaching.
#include <gtest/gtest.h>

#include <cmath>

#include "studies/scenes/throat_passage.h"

namespace {

using studies::CellDiagnostics;

constexpr double entry = 15e-6, exit_x = 35e-6, length = 3e-6;  // the cell's length along the flow

// A cell of `length` whose centroid moves at `speed` from x0, until `stop_x` (it stays there).
std::vector<CellDiagnostics> moving(double x0, double speed, double stop_x, double end, double interval) {
  std::vector<CellDiagnostics> history;
  for (int k = 0; k * interval <= end * (1.0 + 1e-12); ++k) {
    CellDiagnostics d;
    d.time = k * interval;
    d.centroid_x = std::min(x0 + speed * d.time, stop_x);
    d.rear_x = d.centroid_x - 0.5 * length;
    d.front_x = d.centroid_x + 0.5 * length;
    d.max_strain = d.time;  // grows with time: the largest is the last in the throat
    d.bending_measure = 2.0 * d.time;
    history.push_back(d);
  }
  return history;
}

TEST(ThroatPassage, ACellAtConstantSpeedCrossesWhenTheLinesSay) {
  const double speed = 1e-2, x0 = 8e-6;  // m/s, m
  const auto history = moving(x0, speed, 1.0, 5e-3, 1e-5);
  const studies::ThroatPassage t = studies::throat_passage(history, entry, exit_x);
  ASSERT_TRUE(t.passed);
  EXPECT_NEAR(t.centroid_in, (entry - x0) / speed, 1e-12);
  EXPECT_NEAR(t.centroid_out, (exit_x - x0) / speed, 1e-12);
  EXPECT_NEAR(t.transit, (exit_x - entry) / speed, 1e-12);
  EXPECT_NEAR(t.front_in, (entry - 0.5 * length - x0) / speed, 1e-12);
  EXPECT_NEAR(t.entry_delay, length / speed, 1e-12);
  // In the throat (front past the entry, rear before the exit) until the rear reaches the exit.
  const double last_inside = std::floor((exit_x + 0.5 * length - x0) / speed / 1e-5 + 1e-9) * 1e-5;
  EXPECT_NEAR(t.max_strain, last_inside, 1e-12);
  EXPECT_NEAR(t.max_bending_measure, 2.0 * last_inside, 1e-12);
}

TEST(ThroatPassage, ACellThatStopsInTheThroatIsBlockedWithoutATransit) {
  const auto history = moving(8e-6, 1e-2, 20e-6, 5e-3, 1e-5);  // stops at 1.2 ms, centroid 20 um
  const studies::ThroatPassage t = studies::throat_passage(history, entry, exit_x);
  EXPECT_FALSE(t.passed);
  EXPECT_TRUE(std::isnan(t.transit));
  EXPECT_TRUE(std::isnan(t.centroid_out));
  EXPECT_FALSE(std::isnan(t.centroid_in));
  EXPECT_FALSE(std::isnan(t.entry_delay));

  // Blocked once it has stood (within 0.5 um) for a whole millisecond, and not before.
  auto blocked_at = [&](double time) {
    const std::size_t k = static_cast<std::size_t>(std::lround(time / 1e-5));
    const std::vector<CellDiagnostics> before(history.begin(), history.begin() + k);
    return studies::blocked_in_throat(history[k], before, entry, 1e-3, 0.5e-6);
  };
  EXPECT_FALSE(blocked_at(1.2e-3));  // still moving a millisecond earlier
  EXPECT_FALSE(blocked_at(2.1e-3));  // 1 um since 1.1 ms
  EXPECT_TRUE(blocked_at(2.3e-3));
  EXPECT_TRUE(blocked_at(4e-3));
}

TEST(ThroatPassage, ASlowCellApproachingTheThroatIsNotBlocked) {
  // 0.1 mm/s: 0.1 um per millisecond, everywhere before the entry.
  const auto history = moving(8e-6, 1e-4, 1.0, 5e-3, 1e-5);
  for (std::size_t k = 1; k < history.size(); ++k) {
    const std::vector<CellDiagnostics> before(history.begin(), history.begin() + k);
    EXPECT_FALSE(studies::blocked_in_throat(history[k], before, entry, 1e-3, 0.5e-6)) << history[k].time;
  }
  const studies::ThroatPassage t = studies::throat_passage(history, entry, exit_x);
  EXPECT_FALSE(t.passed);
  EXPECT_TRUE(std::isnan(t.front_in));
  EXPECT_TRUE(std::isnan(t.max_strain));  // it never touched the throat
}

}  // namespace
