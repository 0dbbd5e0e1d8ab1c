// The window averages of a suspension run (studies/scenes/suspension_run.h): the means of the
// samples in each window, their spread and change, none for a run shorter than the windows.
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "studies/scenes/suspension_run.h"

namespace {

TEST(WindowAverage, IsTheMeanOfEachWindowAndTheirSpreadAndChange) {
  // Samples every 1 ms to 10 ms of q = t (in ms); two windows over the last 4 ms: [6, 8] holds
  // 6, 7, 8 and [8, 10] holds 8, 9, 10, so the window means are 7 and 9.
  std::vector<studies::SuspensionDiagnostics> history;
  for (int k = 0; k <= 10; ++k) {
    studies::SuspensionDiagnostics d;
    d.time = k * 1e-3;
    d.relative_viscosity = k;
    history.push_back(d);
  }
  auto q = [](const studies::SuspensionDiagnostics& d) { return d.relative_viscosity; };
  const studies::WindowAverage a = studies::window_average(history, q, 4e-3, 2);
  ASSERT_EQ(a.window_means.size(), 2u);
  EXPECT_DOUBLE_EQ(a.window_means[0], 7.0);
  EXPECT_DOUBLE_EQ(a.window_means[1], 9.0);
  EXPECT_DOUBLE_EQ(a.mean, 8.0);
  EXPECT_DOUBLE_EQ(a.spread, 0.25);
  EXPECT_DOUBLE_EQ(a.change, 0.25);
  EXPECT_NEAR(a.start, 6e-3, 1e-15);
  // A steady quantity has neither spread nor change; a run shorter than the span, no average.
  auto one = [](const studies::SuspensionDiagnostics&) { return 2.0; };
  const studies::WindowAverage steady = studies::window_average(history, one, 8e-3, 4);
  EXPECT_DOUBLE_EQ(steady.mean, 2.0);
  EXPECT_DOUBLE_EQ(steady.spread, 0.0);
  EXPECT_DOUBLE_EQ(steady.change, 0.0);
  EXPECT_TRUE(std::isnan(studies::window_average(history, q, 11e-3, 2).mean));
}

}  // namespace
