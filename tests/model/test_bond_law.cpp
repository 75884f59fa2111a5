// The bond law of model/bond_law.hpp: the two stretch forms against a float128 reference:
// the stable form removes the difference form's cancellation at small strain, by the factor
// the rounding-error bounds predict; and its division-free break test decides as the quotient
// would except in a window of 2 u around s_crit.
#include "core/scalar.hpp"
#include "discretization/grid.hpp"
#include "discretization/stencil.hpp"
#include "model/bond_law.hpp"
#include "model/fracture_effects.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <limits>
#include <random>
#include <string>
#include <type_traits>
#include <utility>
#include <vector>

namespace brittle {
namespace {

// ---------------------------------------------------------------------------------------------
// Error bounds, first order in u = 2^-24 (float's unit roundoff), with fl(a op b) = (a op b)(1 + d),
// |d| <= u, for float inputs xi = (xi_x, xi_y) and eta = (ex, ey), r = xi + eta, |xi| computed
// as the family does it, sqrt(xi_x xi_x + xi_y xi_y) (relative error <= 2u: the sum of squares
// 2u, halved by the square root, plus its rounding).
//
// difference, s = (|r| - |xi|) / |xi|: |r| has relative error <= 3u (r's components u, squares
// and sum 2u more, halved by the square root, plus its rounding), |xi| 2u. |r| and |xi| agree
// in most bits at small s, so their subtraction is exact (Sterbenz) and passes on their absolute
// errors, about (3u |r| + 2u |xi|) ~ 5u |xi|, to a difference of size |s| |xi|: relative error up
// to ~5u / |s| = 5 eps |xi| / | |r| - |xi| |, the cancellation (for a bond stretched along
// itself |eta| ~ |s| |xi|, so eps |xi| / |eta|). These are bounds; the typical error is set by
// the roundings of the two square roots, each uniform within half an ulp (an ulp is between u
// and 2u relative), so its root mean square is at least u / sqrt(12) ~ 0.29 u / |s|. The test
// takes k = 0.1 of u / |s| as its lower estimate of the difference form's RMS error (a margin
// of about 3 for the statistics of a finite sample).
//
// stable, s = num / den with num = (d + d) + (ex ex + ey ey), d = xi_x ex + xi_y ey, and
// den = |xi| (|r| + |xi|): d carries an absolute error <= 2u P, P = |xi_x ex| + |xi_y ey|
// <= |xi| |eta|, d + d is exact, ex ex + ey ey has <= 2u ee (ee = |eta|^2), the final sum u |num|;
// den has <= 7u relative (|xi| 2u, |r| + |xi| 3u + u, the product u); the quotient u. So
//   |s~ - s| / |s| <= 9u + (4 P + 2 ee) u / |num|,  num = s den,
// which for a bond stretched along itself (P = |xi||eta|, |eta| = |s||xi|, den ~ 2 |xi|^2) is
// about 11u: a few eps, whatever |s|. The test checks this bound bond by bond.
//
// The factor: the difference form's RMS error over the stable form's is then at least
// k RMS(u / |s|) / max(stable bound) within a decade of |s|: at least 0.1 / (12 |s|) at the
// decade's top; on this sample about 400 for |s| in 1e-5 .. 1e-4 and 4000 in 1e-6 .. 1e-5 (the
// test prints them with the measured ratios, 2.7e4 and 2.6e5).
// ---------------------------------------------------------------------------------------------

constexpr double kUnit = 0x1p-24;  // float's unit roundoff u = 2^-24
constexpr double kRmsShare = 0.1;  // k above: lower estimate of the difference form's RMS error, in u / |s|

struct BondSample {
  float xi_x, xi_y, ex, ey;
};

struct Errors {
  double difference = 0, stable = 0;  // relative errors against float128
  double s = 0;                       // the reference stretch
  double stable_bound = 0;            // the first-order bound above, relative
};

// A field of small strains like the paper's (its bonds have |s| ~ 1e-6 .. 1e-4 ahead of the
// crack): the bonds of the paper's grid (404 x 162, 0.1 m, delta = 4.01 dx) at nodes spread over
// the plate, each stretched along itself by s_t (log-uniform in 1e-6 .. 1e-4, either sign) and
// rotated by up to |s_t| / 2, eta rounded to float as u_j - u_i would be.
std::vector<BondSample> small_strain_bonds() {
  GridSpec spec;
  spec.nx = 404, spec.ny = 162, spec.length = 0.1;  // the paper's grid (Sec. 3.1)
  const Grid<float> grid = make_grid<float>(spec);
  const std::vector<Offset> stencil = search_order_stencil(4.01);
  std::mt19937_64 random(20);  // fixed seed: the test is deterministic
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  std::vector<BondSample> bonds;
  for (int j = 20; j < 162 - 20; j += 17)
    for (int i = 20; i < 404 - 20; i += 31) {
      const int n = grid.shape.index(i, j);
      for (const Offset& o : stencil) {
        const int m = grid.shape.index(i + o.di, j + o.dj);
        const float xi_x = grid.x[m] - grid.x[n], xi_y = grid.y[m] - grid.y[n];  // as the family computes xi
        for (int k = 0; k < 4; ++k) {
          const double s_t = std::pow(10.0, -6.0 + 2.0 * unit(random)) * (unit(random) < 0.5 ? -1.0 : 1.0);
          const double w = std::abs(s_t) * (unit(random) - 0.5);  // rotation
          const double ex = s_t * xi_x - w * xi_y, ey = s_t * xi_y + w * xi_x;
          bonds.push_back({xi_x, xi_y, float(ex), float(ey)});
        }
      }
    }
  return bonds;
}

Errors errors_of(const BondSample& b) {
  // float, as the kernels compute it (model/bond_law.hpp)
  const float rx = b.xi_x + b.ex, ry = b.xi_y + b.ey;
  const float length = std::sqrt(rx * rx + ry * ry);
  const float xi_length = std::sqrt(b.xi_x * b.xi_x + b.xi_y * b.xi_y);
  const float s_difference = difference_stretch(length, xi_length);
  const float s_stable = stable_numerator(b.xi_x, b.xi_y, b.ex, b.ey) / stable_denominator(xi_length, length);
  // float128 from the same float inputs, by the definition (|r| - |xi|) / |xi|: it loses at most
  // log2(1 / 1e-6) ~ 20 of its 113 bits to the cancellation, leaving ~1e-28 relative.
  const float128 qx = float128(b.xi_x), qy = float128(b.xi_y), qex = float128(b.ex), qey = float128(b.ey);
  const float128 q_xi = sqrt(qx * qx + qy * qy), q_r = sqrt((qx + qex) * (qx + qex) + (qy + qey) * (qy + qey));
  const double s = double((q_r - q_xi) / q_xi);
  Errors e;
  e.s = s;
  e.difference = std::abs(double(s_difference) - s) / std::abs(s);
  e.stable = std::abs(double(s_stable) - s) / std::abs(s);
  const double xi = double(q_xi), r = double(q_r);
  const double p = std::abs(double(b.xi_x) * b.ex) + std::abs(double(b.xi_y) * b.ey);
  const double ee = double(b.ex) * b.ex + double(b.ey) * b.ey;
  const double num = s * xi * (r + xi);
  e.stable_bound = kUnit * (9.0 + (4.0 * p + 2.0 * ee) / std::abs(num));
  return e;
}

double rms(const std::vector<double>& v) {
  double sum = 0;
  for (double x : v) sum += x * x;
  return std::sqrt(sum / double(v.size()));
}

// The test's assertion, for a candidate form's errors (`stable` picks which): every bond within
// the stable form's bound, and in each decade of |s| the difference form's RMS error at least
// the predicted factor above the candidate's. Returns the failures (empty: passed).
std::vector<std::string> judge(const std::vector<Errors>& all, bool stable) {
  std::vector<std::string> failures;
  std::int64_t over_bound = 0;
  for (const Errors& e : all)
    if ((stable ? e.stable : e.difference) > e.stable_bound * 1.001)  // 1.001: second-order terms, O(u^2)
      ++over_bound;
  if (over_bound) failures.push_back(std::to_string(over_bound) + " bonds over the stable form's bound");
  for (double lo : {1e-6, 1e-5}) {
    std::vector<double> difference, candidate, scale;
    double bound = 0;
    for (const Errors& e : all) {
      if (std::abs(e.s) < lo || std::abs(e.s) >= 10 * lo) continue;
      difference.push_back(e.difference);
      candidate.push_back(stable ? e.stable : e.difference);
      scale.push_back(kUnit / std::abs(e.s));
      bound = std::max(bound, e.stable_bound);
    }
    if (difference.size() < 1000) {  // the sample gives several thousand per decade
      failures.push_back("too few bonds with |s| in [" + std::to_string(lo) + ", " + std::to_string(10 * lo) + ")");
      continue;
    }
    const double predicted = kRmsShare * rms(scale) / bound;
    const double measured = rms(difference) / rms(candidate);
    if (!(measured >= predicted))
      failures.push_back("|s| in [" + std::to_string(lo) + ", " + std::to_string(10 * lo) + "): error ratio " +
                         std::to_string(measured) + " below the predicted " + std::to_string(predicted));
    std::printf("|s| in [%g, %g): %zu bonds, RMS relative error difference %.3g, %s %.3g (u = %.3g); ratio %.3g, "
                "predicted at least %.3g\n",
                lo, 10 * lo, difference.size(), rms(difference), stable ? "stable" : "difference", rms(candidate), kUnit,
                measured, predicted);
  }
  return failures;
}

TEST(BondStretch, StableFormBeatsTheDifferenceInFloatByThePredictedFactor) {
  std::vector<Errors> all;
  for (const BondSample& b : small_strain_bonds()) all.push_back(errors_of(b));
  const std::vector<std::string> stable = judge(all, true);
  for (const std::string& f : stable) ADD_FAILURE() << "stable: " << f;
  // The same assertion cannot pass with the difference form: its errors are ~1 / |s| times the
  // stable form's bound, and its ratio to itself is 1.
  const std::vector<std::string> difference = judge(all, false);
  EXPECT_GE(difference.size(), 3u) << "the difference form should fail the bound and both decades";
}

// The stable break test num > s_crit den against the quotient's fl(num / den) > s_crit: they
// may disagree only when num / den lies within 2 u s_crit of s_crit (model/bond_law.hpp),
// and they do disagree there (so the window is real, not a bound that could be dropped).
template <class S> void check_break_window() {
  const double u = std::ldexp(1.0, -std::numeric_limits<S>::digits);
  const S s_crit = S(0.0013);  // about the benchmark's s0 on the coarse grid (brittle check)
  std::mt19937_64 random(22);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  int disagree = 0, near = 0;
  for (int k = 0; k < 200000; ++k) {
    const S xi = S(1e-4 * (1 + 3 * unit(random)));                          // |xi| ~ dx .. 4 dx
    const S den = stable_denominator(xi, S(double(xi) * (1 + 1e-3 * unit(random))));
    const S num = S(double(s_crit) * double(den) * (1 + 6 * u * (unit(random) - 0.5)));  // num / den within 3u of s_crit
    const bool quotient = num / den > s_crit, product = num > s_crit * den;
    const float128 x = float128(num) / float128(den);  // num / den to 113 bits
    const bool in_window = abs(x - float128(s_crit)) <= float128(2 * u) * float128(s_crit);
    near += in_window;
    if (quotient != product) {
      ++disagree;
      EXPECT_TRUE(in_window) << "num / den = " << double(x) << " decided differently outside the 2u window";
    }
  }
  EXPECT_GT(disagree, 0) << "no disagreement in " << near << " samples within the window";
  std::printf("%s: %d of %d samples within 2u of s_crit decided differently\n", std::numeric_limits<S>::digits == 24 ? "float" : "double",
              disagree, near);
}

TEST(BondStretch, DivisionFreeBreakTestDiffersOnlyWithinTwoUnitsOfRoundoff) {
  check_break_window<float>();
  check_break_window<double>();
}

// ---------------------------------------------------------------------------------------------
// The law's other parts, on values whose every operation is exact (small dyadic numbers), so the
// expected bits are the closed forms themselves.

using Lanes = ScalarLanes<double>;

// A bond xi = (1, 0) stretched along itself by eta = (0.5, 0): |r| = 1.5, s = 0.5 (eq. 1). The
// force term c V s r / |r| (eq. 2) has magnitude c V s along r: with c V = 3 it is (1.5, 0).
TEST(BondLaw, ABondStretchedAlongItselfPullsWithCTimesS) {
  const double xi_x = 1, xi_y = 0, xi_length = 1, ex = 0.5, ey = 0, length = 1.5, c_volume = 3;
  const auto difference = bond_stretch<StretchForm::Difference, Lanes>(xi_x, xi_y, xi_length, ex, ey, length);
  const auto stable = bond_stretch<StretchForm::Stable, Lanes>(xi_x, xi_y, xi_length, ex, ey, length);
  EXPECT_EQ(difference.value(), 0.5);
  EXPECT_EQ(stable.num, 1.25);  // 2 xi.eta + eta.eta = 1 + 0.25
  EXPECT_EQ(stable.den, 2.5);   // |xi| (|r| + |xi|) = 1 (1.5 + 1)
  EXPECT_EQ(stable.value(), 0.5);
  EXPECT_EQ(force_coefficient(difference, c_volume, length) * (xi_x + ex), 1.5);
  EXPECT_EQ(force_coefficient(stable, c_volume, length) * (xi_x + ex), 1.5);
}

// From the other end xi and eta are negated: s, the coefficient and the break decision are the
// same bits and the term is exactly negated (what one evaluation per bond relies on), in both
// forms, for bonds in every direction with eta up to 1e-3 |xi|.
TEST(BondLaw, TheOtherEndsTermIsExactlyTheNegative) {
  std::mt19937_64 random(7);  // fixed seed
  std::uniform_real_distribution<double> unit(-1.0, 1.0);
  for (int k = 0; k < 10000; ++k) {
    const double xi_x = unit(random), xi_y = unit(random), ex = 1e-3 * unit(random), ey = 1e-3 * unit(random);
    auto term = [](double xx, double xy, double hx, double hy, auto form) {
      constexpr StretchForm F = decltype(form)::value;
      const double rx = xx + hx, ry = xy + hy, length = std::sqrt(rx * rx + ry * ry);
      const double xi_length = std::sqrt(xx * xx + xy * xy);
      const auto b = bond_stretch<F, Lanes>(xx, xy, xi_length, hx, hy, length);
      const double c = force_coefficient(b, 2.0, length);
      return std::array<double, 4>{c * rx, c * ry, b.value(), double(exceeds(b, 1e-4))};
    };
    for (auto form : {0, 1}) {
      const auto here = form == 0 ? term(xi_x, xi_y, ex, ey, std::integral_constant<StretchForm, StretchForm::Difference>{})
                                  : term(xi_x, xi_y, ex, ey, std::integral_constant<StretchForm, StretchForm::Stable>{});
      const auto there = form == 0 ? term(-xi_x, -xi_y, -ex, -ey, std::integral_constant<StretchForm, StretchForm::Difference>{})
                                   : term(-xi_x, -xi_y, -ex, -ey, std::integral_constant<StretchForm, StretchForm::Stable>{});
      ASSERT_EQ(there[0], -here[0]) << "bond " << k << ", form " << form;
      ASSERT_EQ(there[1], -here[1]) << "bond " << k << ", form " << form;
      ASSERT_EQ(there[2], here[2]) << "bond " << k << ", form " << form;
      ASSERT_EQ(there[3], here[3]) << "bond " << k << ", form " << form;
    }
  }
}

// s > s_crit breaks (eq. 3); s = s_crit does not, in either form.
TEST(BondLaw, ABondBreaksOnlyAboveTheCriticalStretch) {
  const BondStretch<Lanes, StretchForm::Difference> at{0.25}, above{0.25 + 0x1p-54};
  EXPECT_FALSE(exceeds(at, 0.25));
  EXPECT_TRUE(exceeds(above, 0.25));
  const BondStretch<Lanes, StretchForm::Stable> stable_at{0.5, 2.0};  // num / den = 0.25 exactly
  EXPECT_FALSE(exceeds(stable_at, 0.25));
  EXPECT_TRUE(exceeds(stable_at, 0.25 - 0x1p-54));
}

// Energies with c V = 2 (c = 4, V = 0.5), s = 0.25, |xi| = 4: w = c s^2 |xi| / 2 = 0.5 (eq. 4), so
// the doubled density term c V s^2 |xi| = 2 w V = 0.5, and the bond's energy w V_i V_j = 0.125
// splits into two ends' halves of 0.0625.
TEST(BondLaw, EnergiesAreTheMicropotentialsClosedForm) {
  const double c_volume = 2, volume = 0.5, s = 0.25, xi_length = 4;
  EXPECT_EQ(doubled_bond_energy(c_volume, s, xi_length), 0.5);
  EXPECT_EQ(broken_end_energy(c_volume, volume, s, xi_length), 0.0625);
}

// The effects' critical stretch: s0 without reading the ends; min(s_crit(D_i), s_crit(D_j)), or
// the larger with the authors' max-damage pairing; the same from either end.
TEST(FractureEffects, EachPolicyGivesItsCriticalStretch) {
  const double s0 = 1e-3;
  EXPECT_FALSE(NoFracture::breaks);
  EXPECT_TRUE(ConstantCritical::breaks && DamageDependentCritical::breaks);
  EXPECT_FALSE(ConstantCritical::reads_node_critical);
  EXPECT_TRUE(DamageDependentCritical::reads_node_critical);
  bool read = false;
  const double constant = ConstantCritical::critical<Lanes>(s0, [&] {
    read = true;
    return std::pair{0.0, 0.0};
  });
  EXPECT_EQ(constant, s0);
  EXPECT_FALSE(read) << "the constant model read the ends' s_crit(D)";
  const double a = 1.2e-3, b = 1.4e-3;
  const auto ab = [&] { return std::pair{a, b}; };
  const auto ba = [&] { return std::pair{b, a}; };
  EXPECT_EQ(DamageDependentCritical::critical<Lanes>(s0, ab), a);
  EXPECT_EQ(DamageDependentCritical::critical<Lanes>(s0, ba), a);
  EXPECT_EQ(DamageDependentCritical::critical<Lanes>(s0, ab, DamagePair::MaxDamage), b);
  EXPECT_EQ(DamageDependentCritical::critical<Lanes>(s0, ba, DamagePair::MaxDamage), b);
}

}  // namespace
}  // namespace brittle
