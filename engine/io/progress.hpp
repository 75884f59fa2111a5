#pragma once
// One status line on a terminal (stderr), redrawn at most a few times a second:
// step, simulated time, broken bonds, crack-tip x, ETA. Silent when stderr is not a terminal.
#include <chrono>
#include <cstdint>
#include <string>

namespace brittle {

class Progress {
 public:
  Progress(std::string name, std::int64_t total_steps, double time_step, bool enabled);
  bool due(std::int64_t step) const;  // cheap: is it time to redraw?
  void show(std::int64_t step, std::int64_t broken_bonds, double tip_x);
  void finish();

 private:
  using Clock = std::chrono::steady_clock;
  std::string name_;
  std::int64_t total_;
  double dt_;
  bool enabled_;
  Clock::time_point start_, last_;
};

}  // namespace brittle
