#include "sph/work_partition.h"

#include <gtest/gtest.h>
#include <omp.h>

#include <algorithm>
#include <atomic>
#include <vector>

namespace {

// Two threads for a test, the thread count it found after it.
struct TwoThreads {
  int before = omp_get_max_threads();
  TwoThreads() { omp_set_num_threads(2); }
  ~TwoThreads() { omp_set_num_threads(before); }
};

// Work whose time is in proportion to `units`: a chain of multiply-adds that goes on from the
// thread's previous item (a chain per item would let the core overlap short items, and make them
// cheaper than their units say).
double work(int units) {
  thread_local double x = 1.0;
  for (int k = 0; k < 50 * units; ++k) x = x * 0.9999999 + 1e-7;
  return x;
}

// The items of the test loops: the first half four times as costly as the second. The split that
// ends two threads together puts 4 x 0.5 + 0.5 = 2.5 units in halves of 1.25: the bound at
// 1.25 / 4 = 0.3125 of the items.
int units_of(std::size_t i, std::size_t n) { return i < n / 2 ? 4 : 1; }

TEST(WorkPartition, RunsEveryItemOnceWhileTheSplitMoves) {
  const std::size_t n = 2000;
  sph::WorkPartition partition;
  std::vector<double> sink(n);
  std::vector<std::atomic<int>> visits(n);
  const TwoThreads two_threads;
  for (int loop = 0; loop < 10 * sph::WorkPartition::window; ++loop) {
#pragma omp parallel
    partition.for_each(n, [&](std::size_t i) {
      visits[i].fetch_add(1, std::memory_order_relaxed);
      sink[i] = work(units_of(i, n));
    });
  }
  for (std::size_t i = 0; i < n; ++i) ASSERT_EQ(visits[i].load(), 10 * sph::WorkPartition::window) << "item " << i;
  ASSERT_EQ(partition.bounds().size(), 3u);
  EXPECT_EQ(partition.bounds().front(), 0.0);
  EXPECT_EQ(partition.bounds().back(), 1.0);
  EXPECT_NE(partition.bounds()[1], 0.5);  // it did move: the items are not of equal cost
}

TEST(WorkPartition, MovesItsBoundToWhereTheThreadsEndTogether) {
  const std::size_t n = 2000;
  sph::WorkPartition partition;
  std::vector<double> sink(n);
  const TwoThreads two_threads;
  std::vector<double> bound;  // after each window
  for (int loop = 0; loop < 40 * sph::WorkPartition::window; ++loop) {
#pragma omp parallel
    partition.for_each(n, [&](std::size_t i) { sink[i] = work(units_of(i, n)); });
    if ((loop + 1) % sph::WorkPartition::window == 0 && partition.bounds().size() == 3)
      bound.push_back(partition.bounds()[1]);
  }
  // The median over the last 20 windows: one window on a shared machine can be disturbed.
  ASSERT_GE(bound.size(), 20u);
  std::vector<double> last(bound.end() - 20, bound.end());
  std::nth_element(last.begin(), last.begin() + 10, last.end());
  EXPECT_NEAR(last[10], 0.3125, 0.05);
}

// A copy (a simulation moved or copied holds its loops' partitions) starts from the same split
// and goes on measuring.
TEST(WorkPartition, ACopyKeepsTheSplitAndGoesOn) {
  const std::size_t n = 2000;
  sph::WorkPartition partition;
  std::vector<double> sink(n);
  const TwoThreads two_threads;
  auto loops = [&](sph::WorkPartition& q, int count) {
    for (int loop = 0; loop < count; ++loop) {
#pragma omp parallel
      q.for_each(n, [&](std::size_t i) { sink[i] = work(units_of(i, n)); });
    }
  };
  loops(partition, 4 * sph::WorkPartition::window);
  sph::WorkPartition copy(partition);
  EXPECT_EQ(copy.bounds(), partition.bounds());
  std::vector<int> visits(n, 0);
  for (int loop = 0; loop < 4 * sph::WorkPartition::window; ++loop) {
#pragma omp parallel
    copy.for_each(n, [&](std::size_t i) {
      ++visits[i];
      sink[i] = work(units_of(i, n));
    });
  }
  EXPECT_EQ(std::count(visits.begin(), visits.end(), 4 * sph::WorkPartition::window), static_cast<long>(n));
  EXPECT_NEAR(copy.bounds()[1], 0.3125, 0.1);
}

TEST(WorkPartition, EqualSplitGivesEachThreadItsStaticRange) {
  const std::size_t n = 1001;
  sph::WorkPartition partition(false);
  std::vector<int> thread_of(n, -1);
  std::vector<double> sink(n);
  const TwoThreads two_threads;
  for (int loop = 0; loop < 3 * sph::WorkPartition::window; ++loop) {
#pragma omp parallel
    partition.for_each(n, [&](std::size_t i) {
      thread_of[i] = omp_get_thread_num();
      sink[i] = work(units_of(i, n));
    });
  }
  for (std::size_t i = 0; i < n; ++i) ASSERT_EQ(thread_of[i], i < 500 ? 0 : 1) << "item " << i;
  EXPECT_TRUE(partition.bounds().empty());
}

TEST(WorkPartition, OutsideAParallelRegionRunsEverything) {
  sph::WorkPartition partition;
  std::vector<int> visits(37, 0);
  partition.for_each(visits.size(), [&](std::size_t i) { ++visits[i]; });
  EXPECT_EQ(std::count(visits.begin(), visits.end(), 1), 37);
  EXPECT_TRUE(partition.bounds().empty());
}

}  // namespace
