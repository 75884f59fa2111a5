// What N draws say (study/draw_statistics.hpp): Clopper-Pearson bounds against the binomial
// tails they are defined by, summed term by term, and Sohier et al.'s digit estimators on draws
// whose mean, deviation and largest distance are known by construction.
#include "study/draw_statistics.hpp"

#include <gtest/gtest.h>

#include <cmath>

namespace brittle {
namespace {

// P(X >= k) for X binomial(n, p), by the sum of its terms.
double upper_tail(int k, int n, double p) {
  double sum = 0;
  for (int j = k; j <= n; ++j) sum += std::exp(std::lgamma(n + 1.0) - std::lgamma(j + 1.0) - std::lgamma(n - j + 1.0)) *
                                      std::pow(p, j) * std::pow(1 - p, n - j);
  return sum;
}

TEST(DrawStatistics, ClopperPearsonBoundsAreTheBinomialTails) {
  const double alpha = 0.05;
  for (int n : {6, 29, 100})
    for (int k = 0; k <= n; ++k) {
      const ProbabilityBounds b = clopper_pearson(k, n, 1 - alpha);
      // The lower bound: P(X >= k | lower) = alpha; the upper: P(X <= k | upper) = alpha.
      if (k > 0) EXPECT_NEAR(upper_tail(k, n, b.lower), alpha, 1e-9) << k << " of " << n;
      else EXPECT_EQ(b.lower, 0);
      if (k < n) EXPECT_NEAR(1 - upper_tail(k + 1, n, b.upper), alpha, 1e-9) << k << " of " << n;
      else EXPECT_EQ(b.upper, 1);
    }
  // None of 29: the closed form 1 - alpha^(1/29) = 0.0981.
  EXPECT_NEAR(clopper_pearson(0, 29, 0.95).upper, 1 - std::pow(0.05, 1.0 / 29), 1e-12);
}

TEST(DrawStatistics, SignificantDigitsOfKnownDraws) {
  // 1 - 1e-6, 1, 1 + 1e-6: mean 1, sample sd 1e-6, largest distance 1e-6: six digits both ways.
  const SignificantDigits d = significant_digits({1 - 1e-6, 1.0, 1 + 1e-6}, 0.95);
  EXPECT_EQ(d.n, 3);
  EXPECT_NEAR(d.mean, 1, 1e-15);
  EXPECT_NEAR(d.cnh, 6, 1e-9);
  EXPECT_NEAR(d.bernoulli, 6, 1e-9);
  // The chi-square quantile of 2 degrees of freedom is -2 ln(1 - q): at q = 0.05, 0.102587; the sd's
  // bound is sd sqrt(2 / 0.102587), so the digits' bound is 6 - log10(sqrt(2 / 0.102587)) = 5.355.
  EXPECT_NEAR(d.cnh_lower, 6 - std::log10(std::sqrt(2 / (-2 * std::log(0.95)))), 1e-9);
  // 29 draws: a draw has s_B digits with probability at least 0.05^(1/29) = 0.902.
  std::vector<double> many(29, 2.0);
  many[3] = 2.002;
  const SignificantDigits m = significant_digits(many, 0.95);
  EXPECT_NEAR(m.probability, std::pow(0.05, 1.0 / 29), 1e-12);
  EXPECT_FALSE(m.exact);
  EXPECT_NEAR(m.bernoulli, -std::log10((2.002 - m.mean) / m.mean), 1e-12);
  EXPECT_TRUE(significant_digits(std::vector<double>(5, 3.0), 0.95).exact);
}

}  // namespace
}  // namespace brittle
