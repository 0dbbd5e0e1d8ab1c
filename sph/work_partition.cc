#include "work_partition.h"

#include <algorithm>

namespace sph {

void WorkPartition::finish_loop(int threads) {
  if (static_cast<int>(bounds_.size()) != threads + 1) {
    bounds_.resize(threads + 1);
    for (int t = 0; t <= threads; ++t) bounds_[t] = double(t) / threads;
    loop_rates_.assign(threads, 0.0);
    rates_.clear();
    rates_.reserve(static_cast<std::size_t>(window) * threads);
    samples_.reserve(window);
    share_.resize(threads);
    loops_ = 0;
    return;
  }
  rates_.insert(rates_.end(), loop_rates_.begin(), loop_rates_.end());
  if (++loops_ < window) return;
  loops_ = 0;
  if (move_bounds(threads)) {
    double shares = 0.0;
    for (int t = 0; t < threads; ++t) shares += share_[t];
    for (int t = 0; t < threads; ++t) bounds_[t + 1] = bounds_[t] + share_[t] / shares;
    bounds_[threads] = 1.0;
  }
  rates_.clear();
}

// Each thread's share of the team's speed: the median over the window's loops of its speed over
// the team's in that loop (a thread preempted in one loop is slow in that loop only; and loops of
// different cost, as a step's with and without its viscous sum, compare alike), leaving out loops
// in which a range was too small to time. Sizes in proportion to the shares end the threads
// together (for items of equal cost; for others the next windows go on toward it): each range
// goes halfway there, and none below a quarter of an equal share, so that one unlucky window
// cannot starve a thread. Returns false (nothing to move) if fewer than half the loops were timed.
bool WorkPartition::move_bounds(int threads) {
  const double floor_share = 0.25 / threads;
  for (int t = 0; t < threads; ++t) {
    samples_.clear();
    for (int k = 0; k < window; ++k) {
      const double* loop = &rates_[static_cast<std::size_t>(k) * threads];
      double team = 0.0;
      bool timed = true;
      for (int q = 0; q < threads; ++q) {
        team += loop[q];
        timed = timed && loop[q] > 0.0;
      }
      if (timed) samples_.push_back(loop[t] / team);
    }
    if (2 * samples_.size() < static_cast<std::size_t>(window)) return false;
    std::nth_element(samples_.begin(), samples_.begin() + samples_.size() / 2, samples_.end());
    const double speed_share = samples_[samples_.size() / 2];
    const double now = bounds_[t + 1] - bounds_[t];
    share_[t] = std::max(floor_share, now + 0.5 * (speed_share - now));
  }
  return true;
}

}  // namespace sph
