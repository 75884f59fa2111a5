#pragma once
// Whether two times name the same sample of a run with time step dt: times a run writes are
// multiples of dt, so anything within a hundredth of a step is the same step, whatever rounding
// the study file's decimal times or the step count carried.
#include <cmath>

namespace brittle {

inline bool same_sample_time(double a, double b, double dt) { return std::abs(a - b) <= 0.01 * dt; }

}  // namespace brittle
