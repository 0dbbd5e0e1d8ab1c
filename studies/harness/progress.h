// Progress of a study on stderr: a bar with ETA when stderr is a terminal, otherwise one line
// every few seconds (for logs and CI).
#pragma once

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
  void finish();

 private:
  void draw(const std::string& what, bool force);
  using Clock = std::chrono::steady_clock;
  double total_, done_ = 0.0;
  std::string label_;
  bool terminal_;
  Clock::time_point start_, last_draw_;
  bool shown_ = true, finished_ = false;
};

}  // namespace studies
