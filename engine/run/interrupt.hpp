#pragma once
// SIGINT / SIGTERM during a run: the handler only sets a flag; the step loop sees it after
// the current step, writes a checkpoint and stops (so no state is ever half-written).
namespace brittle {

class InterruptGuard {
 public:
  InterruptGuard();   // installs the handlers
  ~InterruptGuard();  // restores the previous ones
  InterruptGuard(const InterruptGuard&) = delete;
  InterruptGuard& operator=(const InterruptGuard&) = delete;
  static bool requested();
  static int signal_number();
};

}  // namespace brittle
