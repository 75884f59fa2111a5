#pragma once
// What N independent draws of a number say (stochastic rounding's runs of one scene: each run is
// one draw of round-off). The estimators are those of Sohier, Castro, Fevotte, Lathuiliere,
// Petit and Jamond, "Confidence intervals for stochastic arithmetic", ACM TOMS 47 (2021), in
// decimal digits, with the draws' mean as the reference value:
//
// * Centred normal hypothesis (CNH): s = -log10(sigma / |mu|) for normal draws, from the sample
//   standard deviation; at confidence c it is at least -log10(sigma_c / |mu|), sigma_c the upper
//   bound of sigma from the chi-square distribution with N - 1 degrees of freedom.
// * Bernoulli (no hypothesis on the distribution): s_B, the digits that every draw shares with
//   the mean, min over the draws of -log10(|x - mu| / |mu|). With N >= ln(1 - c) / ln(p) draws,
//   at confidence c a draw has at least s_B digits with probability at least p (N = 29 gives
//   p = 0.9 at c = 0.95).
//
// And for pass/fail outcomes (a run's cracks visibly asymmetric or not) the exact binomial
// (Clopper-Pearson) bounds of the probability.
#include <vector>

namespace brittle {

struct ProbabilityBounds {
  double lower = 0, upper = 1;  // each a one-sided bound at the confidence asked
};
// k successes in n trials: P >= lower and P <= upper, each at `confidence`.
ProbabilityBounds clopper_pearson(int k, int n, double confidence);

struct SignificantDigits {
  int n = 0;
  double mean = 0, sd = 0, min = 0, max = 0;
  double cnh = 0, cnh_lower = 0;  // CNH digits and their bound at the confidence asked
  double bernoulli = 0;           // digits every draw shares with the mean
  bool exact = false;             // every draw the same: as many digits as the format has
  double probability = 0;         // the p of the Bernoulli estimate at that confidence: (1 - c)^(1/n)
};
// Of finite draws (at least 2; the mean not 0).
SignificantDigits significant_digits(const std::vector<double>& draws, double confidence);

}  // namespace brittle
