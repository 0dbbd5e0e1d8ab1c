// The progress of a study: its fraction done when a run ends before or after its estimate.
#include "studies/harness/progress.h"

#include <gtest/gtest.h>

namespace {

using studies::Progress;

TEST(Progress, ARunEndingEarlyLeavesTheFractionOfTheRunsStillToCome) {
  Progress progress(300.0, "sweep", false);  // three runs estimated at 100 each
  progress.begin_run(100.0);
  progress.advance(40.0, "first");
  progress.end_run();  // ended after 40: two runs of 100 remain
  EXPECT_DOUBLE_EQ(progress.fraction(), 40.0 / 240.0);
  progress.begin_run(100.0);
  progress.advance(100.0, "second");
  progress.end_run();
  EXPECT_DOUBLE_EQ(progress.fraction(), 140.0 / 240.0);
}

TEST(Progress, ARunOutlivingItsEstimateIsExtrapolatedInsteadOfShowingDone) {
  Progress progress(200.0, "sweep", false);
  progress.begin_run(100.0);
  progress.advance(150.0, "slow");  // past its estimate: without a revision the sweep would look 75% done
  progress.revise_run(0.25);        // a quarter of its time after 150: 600 in all
  EXPECT_DOUBLE_EQ(progress.fraction(), 150.0 / 700.0);
  progress.advance(450.0, "slow");
  progress.end_run();
  EXPECT_DOUBLE_EQ(progress.fraction(), 600.0 / 700.0);
  progress.begin_run(100.0);  // the last run
  progress.advance(50.0, "last");
  progress.revise_run(0.625);  // 50 of 80
  EXPECT_DOUBLE_EQ(progress.fraction(), 650.0 / 680.0);
  // Past its end time the run has nothing left: its estimate is the work done.
  progress.revise_run(5.0);
  EXPECT_DOUBLE_EQ(progress.fraction(), 1.0);
  progress.advance(30.0, "last");
  EXPECT_DOUBLE_EQ(progress.fraction(), 1.0);
  progress.end_run();
  progress.finish();
  EXPECT_DOUBLE_EQ(progress.fraction(), 1.0);
}

}  // namespace
