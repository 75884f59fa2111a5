// The error against a float128 reference is computed from each run's own stored type, widened
// to float128: a difference below double's resolution (one long double ulp) must still show.
#include "io/hdf5_file.hpp"
#include "run/runner.hpp"
#include "study/reference_error.hpp"
#include "support/test_support.hpp"

#include <gtest/gtest.h>

#include <fstream>
#include <limits>

namespace brittle {
namespace {

using json = nlohmann::json;

TEST(RelativeL2Difference, KnownDifference) {
  // u - ref = (3, 4, 0, ...): ||.|| = 5; ref = (0, 0, 12, 5): ||ref|| = 13 (Pythagorean triples, exact).
  const std::vector<float128> ref{0, 0, 12, 5};
  const std::vector<float128> u{3, 4, 12, 5};
  EXPECT_EQ(relative_l2_difference(u, ref), 5.0 / 13.0);
  EXPECT_EQ(relative_l2_difference(ref, ref), 0.0);
  EXPECT_EQ(relative_l2_difference({0, 0}, {0, 0}), 0.0);
  EXPECT_EQ(relative_l2_difference({1, 0}, {0, 0}), std::numeric_limits<double>::infinity());
  EXPECT_THROW(relative_l2_difference({1}, {1, 2}), std::invalid_argument);
}

// A finished run as the study code reads it: a summary with what RunOutputs needs and an HDF5
// file with one displacement snapshot in the run's own type, plus the `_f64` viewer copy that
// wider runs carry (which the error must not use).
template <class S>
void fake_run(const std::string& dir, const std::string& name, const char* scalar, const std::vector<S>& displacement) {
  const RunPaths paths = run_paths(dir, name);
  const double dt = 2.5e-8, t = 5e-6;
  json summary = {{"name", name}, {"scalar", scalar}, {"nx", 2}, {"ny", 1}, {"derived", {{"dx", 0.05}, {"delta", 0.2}}},
                  {"scene", {{"numerics", {{"time_step", dt}}}, {"outputs", {{"snapshots", {t}}}}}}};
  std::ofstream(paths.summary) << summary.dump();
  H5File file(paths.h5, H5File::Mode::Create);
  file.write<double>("/snapshots/0/time", {t}, {1});
  file.write("/snapshots/0/displacement", displacement, {1, 2, 2});
  std::vector<double> narrow(displacement.begin(), displacement.end());
  file.write("/snapshots/0/displacement_f64", narrow, {1, 2, 2});
  file.save(paths.h5);
}

TEST(ReferenceError, SeesALongDoubleUlpThatDoubleCannotHold) {
  test::TempDir dir;
  // Reference: (1, 2, 3, 4) m in float128. Run: the same in long double with 1 + 2^-63 as the
  // first value (one long double ulp of 1, x87's 64-bit mantissa): rounded to double it is 1.
  const long double one_up = 1.0L + std::numeric_limits<long double>::epsilon();
  ASSERT_EQ(double(one_up), 1.0) << "the perturbation must be invisible in double for this test to mean anything";
  fake_run<float128>(dir.path(), "ref", "float128", {1, 2, 3, 4});
  fake_run<long double>(dir.path(), "run", "long double", {one_up, 2, 3, 4});
  const RunOutputs ref(dir.path(), "ref"), run(dir.path(), "run");
  // Expected: 2^-63 / sqrt(1 + 4 + 9 + 16) = 2^-63 / sqrt(30).
  const double expected = static_cast<double>(float128(std::numeric_limits<long double>::epsilon()) / sqrt(float128(30)));
  EXPECT_DOUBLE_EQ(reference_error(run, ref, 5e-6), expected);
  EXPECT_GT(reference_error(run, ref, 5e-6), 0.0);
}

TEST(ReferenceError, FloatRunIsWidenedExactly) {
  test::TempDir dir;
  // float 0.1f is not 0.1: the error is |0.1f - 0.1| / 0.1 computed without any rounding to float.
  fake_run<float128>(dir.path(), "ref", "float128", {float128(1) / 10, 0, 0, 0});
  fake_run<float>(dir.path(), "run", "float", {0.1f, 0, 0, 0});
  const RunOutputs ref(dir.path(), "ref"), run(dir.path(), "run");
  const float128 tenth = float128(1) / 10;
  const double expected = static_cast<double>(abs(float128(0.1f) - tenth) / tenth);
  EXPECT_DOUBLE_EQ(reference_error(run, ref, 5e-6), expected);
}

}  // namespace
}  // namespace brittle
