#include "io/progress.hpp"

#include <unistd.h>

#include <cmath>
#include <cstdio>

namespace brittle {

Progress::Progress(std::string name, std::int64_t total_steps, double time_step, bool enabled)
    : name_(std::move(name)), total_(total_steps), dt_(time_step), enabled_(enabled && ::isatty(STDERR_FILENO)),
      start_(Clock::now()), last_(start_) {}

bool Progress::due(std::int64_t step) const {
  if (!enabled_) return false;
  if (step == total_) return true;
  return std::chrono::duration<double>(Clock::now() - last_).count() > 0.25;
}

void Progress::show(std::int64_t step, std::int64_t broken_bonds, double tip_x) {
  if (!enabled_) return;
  last_ = Clock::now();
  const double elapsed = std::chrono::duration<double>(last_ - start_).count();
  const double eta = step > 0 ? elapsed * double(total_ - step) / double(step) : 0.0;
  char tip[32] = "-";
  if (std::isfinite(tip_x)) std::snprintf(tip, sizeof tip, "%.1f mm", tip_x * 1e3);
  std::fprintf(stderr, "\r%s: step %lld/%lld  t = %.2f us  broken bonds %lld  tip x %s  ETA %.0f s   ",
               name_.c_str(), (long long)step, (long long)total_, step * dt_ * 1e6, (long long)broken_bonds, tip,
               eta);
  std::fflush(stderr);
}

void Progress::finish() {
  if (enabled_) std::fprintf(stderr, "\n");
}

}  // namespace brittle
