#include "study/draw_statistics.hpp"

#include <boost/math/distributions/beta.hpp>
#include <boost/math/distributions/chi_squared.hpp>

#include <algorithm>
#include <cmath>
#include <limits>

namespace brittle {

ProbabilityBounds clopper_pearson(int k, int n, double confidence) {
  ProbabilityBounds b;
  const double alpha = 1 - confidence;
  if (k > 0) b.lower = boost::math::quantile(boost::math::beta_distribution<double>(k, n - k + 1), alpha);
  if (k < n) b.upper = boost::math::quantile(boost::math::beta_distribution<double>(k + 1, n - k), 1 - alpha);
  return b;
}

SignificantDigits significant_digits(const std::vector<double>& draws, double confidence) {
  SignificantDigits d;
  d.n = int(draws.size());
  if (d.n < 2) return d;
  double sum = 0;
  for (double x : draws) sum += x;
  d.mean = sum / d.n;
  double squares = 0;
  for (double x : draws) squares += (x - d.mean) * (x - d.mean);
  d.sd = std::sqrt(squares / (d.n - 1));
  d.min = *std::min_element(draws.begin(), draws.end());
  d.max = *std::max_element(draws.begin(), draws.end());
  d.probability = std::pow(1 - confidence, 1.0 / d.n);
  d.exact = d.min == d.max;
  if (d.exact || d.mean == 0) return d;
  const double mu = std::abs(d.mean);
  d.cnh = -std::log10(d.sd / mu);
  const double chi2 = boost::math::quantile(boost::math::chi_squared_distribution<double>(d.n - 1), 1 - confidence);
  d.cnh_lower = -std::log10(d.sd * std::sqrt((d.n - 1) / chi2) / mu);
  double worst = 0;
  for (double x : draws) worst = std::max(worst, std::abs(x - d.mean));
  d.bernoulli = -std::log10(worst / mu);
  return d;
}

}  // namespace brittle
