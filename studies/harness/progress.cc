#include "studies/harness/progress.h"

#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <cstdio>

namespace studies {

namespace {
std::string duration(double seconds) {
  if (!std::isfinite(seconds) || seconds < 0) return "--:--";
  const long s = std::lround(seconds);
  char buffer[32];
  std::snprintf(buffer, sizeof buffer, "%ld:%02ld", s / 60, s % 60);
  return buffer;
}
}  // namespace

Progress::Progress(double total_work, std::string label, bool shown)
    : total_(total_work > 0 ? total_work : 1.0),
      label_(std::move(label)),
      terminal_(::isatty(STDERR_FILENO) == 1),
      start_(Clock::now()),
      last_draw_(start_),
      shown_(shown) {}

void Progress::advance(double work, const std::string& what) {
  done_ += work;
  run_done_ += work;
  draw(what, false);
}

void Progress::begin_run(double estimate) {
  run_estimate_ = estimate;
  run_done_ = 0.0;
}

void Progress::revise_run(double fraction_done) {
  if (!(fraction_done > 0.0)) return;
  set_run_estimate(run_done_ / std::min(1.0, fraction_done));
}

void Progress::end_run() {
  set_run_estimate(run_done_);
  run_estimate_ = run_done_ = 0.0;
}

void Progress::set_run_estimate(double estimate) {
  total_ = std::max(total_ + estimate - run_estimate_, done_);
  run_estimate_ = estimate;
}

void Progress::draw(const std::string& what, bool force) {
  if (!shown_) return;
  const auto now = Clock::now();
  const double since_draw = std::chrono::duration<double>(now - last_draw_).count();
  if (!force && since_draw < (terminal_ ? 0.2 : 5.0)) return;
  last_draw_ = now;
  const double elapsed = std::chrono::duration<double>(now - start_).count();
  const double fraction = this->fraction();
  const double eta = fraction > 0 ? elapsed * (1.0 - fraction) / fraction : NAN;
  if (terminal_) {
    const int width = 30, filled = static_cast<int>(fraction * width);
    std::fprintf(stderr, "\r%s [%.*s%*s] %3.0f%%  elapsed %s  ETA %s  %-30.30s", label_.c_str(), filled,
                 "##############################", width - filled, "", 100.0 * fraction,
                 duration(elapsed).c_str(), duration(eta).c_str(), what.c_str());
  } else {
    std::fprintf(stderr, "%s: %3.0f%% elapsed %s ETA %s (%s)\n", label_.c_str(), 100.0 * fraction,
                 duration(elapsed).c_str(), duration(eta).c_str(), what.c_str());
  }
  std::fflush(stderr);
}

void Progress::finish() {
  if (finished_) return;
  finished_ = true;
  done_ = total_;
  draw("done", true);
  if (terminal_ && shown_) std::fprintf(stderr, "\n");
}

}  // namespace studies
