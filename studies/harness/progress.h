// Progress of a study on stderr: a bar with ETA when stderr is a terminal, otherwise one line
// every few seconds (for logs and CI).
#pragma once

#include <algorithm>
#include <chrono>
#include <string>

namespace studies {

class Progress {
 public:
  // total_work in any unit (particle-steps, say); label printed before the bar. Not `shown`: counts
  // and draws nothing (the ranks other than 0 of a study spread over MPI ranks).
  Progress(double total_work, std::string label, bool shown = true);
  // Adds to the work done and redraws when due; `what` says what is running now.
  void advance(double work, const std::string& what);
  // A run whose work was estimated at `estimate` (counted in total_work) begins; revise_run
  // replaces its estimate by its work so far over the fraction of it done (its time over its end
  // time, say; past 1, the work so far), end_run by the work it took, so that a run that ends
  // early or outlives its estimate leaves the total and the ETA right.
  void begin_run(double estimate);
  void revise_run(double fraction_done);
  void end_run();
  void finish();
  // The work done over the total, at most 1.
  double fraction() const { return std::min(1.0, done_ / total_); }

 private:
  void draw(const std::string& what, bool force);
  void set_run_estimate(double estimate);
  using Clock = std::chrono::steady_clock;
  double total_, done_ = 0.0;
  double run_estimate_ = 0.0, run_done_ = 0.0;  // of the run begun
  std::string label_;
  bool terminal_;
  Clock::time_point start_, last_draw_;
  bool shown_ = true, finished_ = false;
};

}  // namespace studies
