// The build must not let the compiler reorder or fuse floating-point work (DEVELOPERS.md:
// no -ffast-math, no FMA contraction). These tests are compiled with the project's own flags.
#include "core/build_info.hpp"

#include <gtest/gtest.h>

#include <string>

namespace {

// Opaque to the optimizer, so the product below is computed at run time with the build's flags.
volatile double g_a = 1.0 + 0x1p-30;
volatile double g_c = -(1.0 + 0x1p-29);

TEST(BuildFlags, FastMathIsOff) {
#ifdef __FAST_MATH__
  FAIL() << "__FAST_MATH__ is defined: the build uses -ffast-math";
#endif
#ifdef __FINITE_MATH_ONLY__
  EXPECT_EQ(__FINITE_MATH_ONLY__, 0) << "-ffinite-math-only changes NaN/Inf handling";
#endif
}

TEST(BuildFlags, NoFmaContraction) {
  // a*a = 1 + 2^-29 + 2^-60 exactly; rounded to double it is 1 + 2^-29, so a*a + c is 0.
  // A fused multiply-add keeps the 2^-60 and returns 2^-60 instead.
  const double a = g_a, c = g_c;
  const double r = a * a + c;
  EXPECT_EQ(r, 0.0) << "a*a + c was contracted into an FMA (got " << r << ")";
}

TEST(BuildFlags, ProvenanceRecordsTheFlags) {
  const std::string flags = brittle::build::flags;
  EXPECT_NE(flags.find("-ffp-contract=off"), std::string::npos) << flags;
  const std::string padded = " " + flags + " ";
  EXPECT_EQ(padded.find(" -ffast-math "), std::string::npos) << flags;
  EXPECT_EQ(padded.find(" -Ofast "), std::string::npos) << flags;
}

}  // namespace
