// How a particle loop is split over the threads of a team: one contiguous range each, sized by
// the threads' measured speeds (docs/architecture.md, "The SPH core, shaped for speed").
//
// An equal split (schedule(static)) ends a loop when its slowest thread ends. The cores of a
// shared machine do not always run alike: on this VM the same one-thread work took 382-391 ns per
// particle-step on one core and 562-584 on the other, for minutes at a time
// (docs/verification/cost-and-performance.md), and then two threads split equally give at most 2 x 382 / 580 = 1.32 times one.
// Here every thread times its own range, and every few loops (`window`) the ranges are moved
// halfway toward sizes in proportion to the threads' speeds (items per second over the team's, the
// median over the window, so that one preempted loop does not move them): the threads then end together, and
// the most two unequal cores can give, 1 + 382 / 580 = 1.66, is within reach. A thread keeps a
// range that moves little from loop to loop, so its particles stay in its core's cache, which
// dynamic scheduling scatters (dynamic,64 was slower than static at 1216 particles).
//
// Which thread computes an item does not change what is computed: a loop whose items are
// independent (each particle's own sums) gives the same bits however it is split.
#pragma once

#include <omp.h>

#include <atomic>
#include <chrono>
#include <cstddef>
#include <vector>

namespace sph {

class WorkPartition {
 public:
  static constexpr int window = 8;  // loops between two rebalances

  // measured = false: equal ranges always (as schedule(static)), nothing timed.
  explicit WorkPartition(bool measured = true) : measured_(measured) {}
  // A copy starts from the same split, with nothing measured yet.
  WorkPartition(const WorkPartition& other) { *this = other; }
  WorkPartition& operator=(const WorkPartition& other) {
    measured_ = other.measured_;
    bounds_ = other.bounds_;
    loop_rates_.assign(bounds_.empty() ? 0 : bounds_.size() - 1, 0.0);
    share_.assign(loop_rates_.size(), 0.0);
    rates_.clear();
    rates_.reserve(window * loop_rates_.size());
    samples_.reserve(window);
    loops_ = 0;
    return *this;
  }

  // body(i) for every i in [0, n): called by every thread of a parallel region (each runs its
  // range), or outside one (all of it). The last thread to finish may move the bounds after the
  // others have left: two calls of one partition must have a barrier between them (the end of a
  // parallel region is one).
  template <class Body>
  void for_each(std::size_t n, Body&& body);

  // The split's bounds as fractions of the items, 0 = b_0 < b_1 < ... < b_T = 1 for a team of T
  // threads: empty before a team of more than one thread has run a loop, equal after its first
  // loop, moved every `window` loops from then on.
  const std::vector<double>& bounds() const { return bounds_; }

 private:
  // After every thread of the team has run its range (the last to finish calls it): keep the
  // threads' speeds, and every `window` loops move the bounds toward them (or start equal
  // bounds for a new team size).
  void finish_loop(int threads);
  bool move_bounds(int threads);

  bool measured_ = true;
  std::vector<double> bounds_;
  std::vector<double> rates_;           // window x threads speeds (items/s), loop by loop
  std::vector<double> loop_rates_;      // this loop's, by thread
  std::vector<double> samples_, share_;  // scratch of move_bounds (nothing allocated in a step)
  std::atomic<int> finished_{0};        // threads of this loop done
  int loops_ = 0;                       // loops in the window so far
};

template <class Body>
void WorkPartition::for_each(std::size_t n, Body&& body) {
  const int threads = omp_get_num_threads();
  if (threads == 1) {
    for (std::size_t i = 0; i < n; ++i) body(i);
    return;
  }
  const int t = omp_get_thread_num();
  // A split made for another team size is not used: the range is equal, and the last thread to
  // finish starts equal bounds for this one.
  const bool timed = measured_ && static_cast<int>(bounds_.size()) == threads + 1;
  const double lo = timed ? bounds_[t] : double(t) / threads;
  const double hi = timed ? bounds_[t + 1] : double(t + 1) / threads;
  const std::size_t begin = static_cast<std::size_t>(lo * double(n));
  const std::size_t end = t + 1 == threads ? n : static_cast<std::size_t>(hi * double(n));
  const auto start = timed ? std::chrono::steady_clock::now() : std::chrono::steady_clock::time_point{};
  for (std::size_t i = begin; i < end; ++i) body(i);
  if (timed) {
    const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    loop_rates_[t] = seconds > 0.0 && end > begin ? double(end - begin) / seconds : 0.0;
  }
  if (!measured_) return;
  // Every thread has read the bounds and written its speed before the last one moves them.
  if (finished_.fetch_add(1, std::memory_order_acq_rel) == threads - 1) {
    finished_.store(0, std::memory_order_relaxed);
    finish_loop(threads);
  }
}

}  // namespace sph
