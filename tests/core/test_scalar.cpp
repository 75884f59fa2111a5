// The five arithmetics are what their names say on this platform.
#include "core/scalar.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>

using brittle::DoubleDouble;
using brittle::float128;

TEST(Scalar, MantissaBits) {
  EXPECT_EQ(std::numeric_limits<float>::digits, 24);   // IEEE binary32
  EXPECT_EQ(std::numeric_limits<double>::digits, 53);  // IEEE binary64
  EXPECT_EQ(std::numeric_limits<float128>::digits, 113);  // IEEE binary128 (libquadmath)
  EXPECT_EQ(brittle::ScalarTraits<float128>::mantissa_bits, std::numeric_limits<float128>::digits);
}

// The run-time kind gives its type's significand (the audit's reference rule reads it).
TEST(Scalar, MantissaBitsOfEachKindAreItsTypes) {
  using brittle::ScalarKind;
  EXPECT_EQ(brittle::mantissa_bits(ScalarKind::Float), std::numeric_limits<float>::digits);
  EXPECT_EQ(brittle::mantissa_bits(ScalarKind::Double), std::numeric_limits<double>::digits);
  EXPECT_EQ(brittle::mantissa_bits(ScalarKind::LongDouble), std::numeric_limits<long double>::digits);
  EXPECT_EQ(brittle::mantissa_bits(ScalarKind::Float128), std::numeric_limits<float128>::digits);
  EXPECT_EQ(brittle::mantissa_bits(ScalarKind::DoubleDouble), 2 * std::numeric_limits<double>::digits);  // hi + lo
}

TEST(Scalar, LongDoubleIsX87Extended) {
#if defined(__x86_64__) || defined(__i386__)
  // x86: the 80-bit extended format, 64-bit mantissa with explicit integer bit.
  EXPECT_EQ(std::numeric_limits<long double>::digits, 64);
  EXPECT_EQ(brittle::ScalarTraits<long double>::mantissa_bits, 64);
#else
  GTEST_SKIP() << "long double is not the x87 extended format on this platform; its mantissa has "
               << std::numeric_limits<long double>::digits << " bits";
#endif
}

TEST(Scalar, LongDoubleArithmeticUsesAllBits) {
  // 1 + 2^-63 is representable with a 64-bit mantissa and not with 53.
  volatile long double one = 1.0L;
  const long double x = one + std::numeric_limits<long double>::epsilon();
  EXPECT_GT(x, one);
  EXPECT_EQ(std::numeric_limits<long double>::epsilon(), 0x1p-63L);
}

TEST(Scalar, ValueBytesExcludeLongDoublePadding) {
  // Two long doubles with the same value but different padding bytes hash the same.
  long double a = 1.5L, b;
  unsigned char raw[sizeof(long double)];
  std::memcpy(raw, &a, sizeof raw);
  for (size_t i = brittle::ScalarTraits<long double>::significant_bytes; i < sizeof raw; ++i) raw[i] = 0xAB;
  std::memcpy(&b, raw, sizeof raw);
  std::vector<std::uint8_t> ba, bb;
  brittle::append_value_bytes(ba, a);
  brittle::append_value_bytes(bb, b);
  EXPECT_EQ(ba, bb);
  EXPECT_EQ(ba.size(), 10u);
}

TEST(Scalar, DoubleDoubleHasAbout106BitsAndHashesBoth) {
  // 1 + 2^-100 needs 101 bits: double-double holds it (in lo), double does not.
  const DoubleDouble x = DoubleDouble(1.0) + DoubleDouble(std::ldexp(1.0, -100));
  EXPECT_GT(x, DoubleDouble(1.0));
  EXPECT_EQ(x.lo, std::ldexp(1.0, -100));
  EXPECT_EQ(brittle::to_float128(x) - float128(1), float128(std::ldexp(1.0, -100)));
  // The hash takes both doubles: values that differ only in lo give different bytes.
  std::vector<std::uint8_t> a, b;
  brittle::append_value_bytes(a, x);
  brittle::append_value_bytes(b, DoubleDouble(1.0));
  EXPECT_EQ(a.size(), 16u);
  EXPECT_NE(a, b);
  // Its epsilon is 2^-104 (core/double_double.hpp), as QD's is.
  EXPECT_EQ(double(std::numeric_limits<DoubleDouble>::epsilon()), std::ldexp(1.0, -104));
  brittle::ScalarKind kind;
  ASSERT_TRUE(brittle::parse_scalar("double-double", kind));
  EXPECT_EQ(kind, brittle::ScalarKind::DoubleDouble);
  EXPECT_STREQ(brittle::scalar_name(kind), "double-double");
}
