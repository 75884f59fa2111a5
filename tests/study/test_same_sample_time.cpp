// Two times are the same sample within a hundredth of the time step.
#include "study/same_sample_time.hpp"

#include <gtest/gtest.h>

namespace brittle {
namespace {

constexpr double kDt = 2.5e-8;  // the paper's time step, 25 ns (Sec. 2.1)

TEST(SameSampleTime, AStepCountsRoundOffIsTheSameSample) {
  // 36 us written in a study file against 1440 steps of dt, which differ in the last bits.
  EXPECT_TRUE(same_sample_time(36e-6, 1440 * kDt, kDt));
  EXPECT_TRUE(same_sample_time(1e-6, 1e-6 + 0.005 * kDt, kDt));  // half the tolerance
}

TEST(SameSampleTime, TheNeighbouringStepIsNot) {
  EXPECT_FALSE(same_sample_time(1440 * kDt, 1441 * kDt, kDt));
  EXPECT_FALSE(same_sample_time(1e-6, 1e-6 + 0.02 * kDt, kDt));  // twice the tolerance
}

}  // namespace
}  // namespace brittle
