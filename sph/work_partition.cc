#include "work_partition.h"

#include <algorithm>

namespace sph {

void WorkPartition::finish_loop(int threads) {
  if (static_cast<int>(bounds_.size()) != threads + 1) {
    bounds_.resize(threads + 1);
    for (int t = 0; t <= threads; ++t) bounds_[t] = double(t) / threads;
    loop_rates_.assign(threads, 0.0);
    rates_.clear();
    loops_ = 0;
    return;
  }
  rates_.insert(rates_.end(), loop_rates_.begin(), loop_rates_.end());
  if (++loops_ < window) return;

  // Each thread's speed: the median over the window's loops (a thread preempted in one loop is
  // slow in that loop only).
  std::vector<double> speed(threads), samples(window);
  for (int t = 0; t < threads; ++t) {
    for (int k = 0; k < window; ++k) samples[k] = rates_[k * threads + t];
    std::nth_element(samples.begin(), samples.begin() + window / 2, samples.end());
    speed[t] = samples[window / 2];
  }
  rates_.clear();
  loops_ = 0;
  if (*std::min_element(speed.begin(), speed.end()) <= 0.0) return;  // a range too small to time

  // Sizes in proportion to the speeds end the threads together (for items of equal cost; for
  // others the next windows go on toward it); halfway there, and no range below a quarter of an
  // equal share, so that one unlucky window cannot starve a thread.
  double total = 0.0;
  for (double s : speed) total += s;
  const double floor_share = 0.25 / threads;
  std::vector<double> share(threads);
  double shares = 0.0;
  for (int t = 0; t < threads; ++t) {
    const double now = bounds_[t + 1] - bounds_[t];
    share[t] = std::max(floor_share, now + 0.5 * (speed[t] / total - now));
    shares += share[t];
  }
  for (int t = 0; t < threads; ++t) bounds_[t + 1] = bounds_[t] + share[t] / shares;
  bounds_[threads] = 1.0;
}

}  // namespace sph
