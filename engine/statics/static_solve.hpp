#pragma once
// Static equilibrium of the pre-cracked plate under a traction sigma on the top and bottom
// rows (body force +-sigma/dx, as the dynamic run applies it): K u = b on the gauge's
// unknowns, then, if asked, fixed-tangent Newton steps on the full PMB force
// (K du = F(u) + b with the reference K, factorised once) until the force residual reaches
// its rounding floor. The full tangent adds a transverse (geometric) stiffness c V s / |r| that
// K lacks; against the plate's soft modes it is not small, so a step gains only one to three
// digits (bench/notes.md), but a step is a back-substitution, and a new factorisation is not.
#include "core/scalar.hpp"
#include "discretization/edge_traction.hpp"
#include "discretization/family.hpp"
#include "statics/eigen.hpp"
#include "statics/pmb_equilibrium.hpp"
#include "statics/static_settings.hpp"

#include <boost/multiprecision/eigen.hpp>

#include <algorithm>
#include <cstdint>
#include <limits>
#include <stdexcept>
#include <string>
#include <vector>

namespace brittle {

template <class S> struct StaticField {
  std::vector<S> ux, uy;
  int cg_iterations = 0;          // conjugate gradient only
  int newton_steps = 0;
  std::vector<double> newton_residuals;  // max |F(u) + b| after the linear solve and each step
};

template <class S> double max_abs(const std::vector<S>& a, const std::vector<S>& b) {
  S m(0);
  for (size_t n = 0; n < a.size(); ++n) {
    if (abs(a[n]) > m) m = abs(a[n]);
    if (abs(b[n]) > m) m = abs(b[n]);
  }
  return to_double(m);
}

// Residual F(u) + b of the full PMB equations, per node.
template <class S>
void force_residual(const Family<S>& f, const S& c_volume, const std::vector<S>& by, const std::vector<S>& ux,
                    const std::vector<S>& uy, std::vector<S>& rx, std::vector<S>& ry) {
  internal_force(f, c_volume, ux, uy, rx, ry);
  for (size_t n = 0; n < ry.size(); ++n) ry[n] += by[n];
}

template <class S> class StaticSolve {
 public:
  using Vector = Eigen::Matrix<S, Eigen::Dynamic, 1>;

  StaticSolve(const Family<S>& family, const GridShape& shape, const S& c_volume, StaticSettings settings)
      : family_(family), shape_(shape), c_volume_(c_volume), settings_(settings), gauge_(plate_gauge(shape)) {
    const std::vector<S> zero(shape.nodes(), S(0));
    k_ = stiffness(family_, c_volume_, gauge_, zero, zero, true);
    if (settings_.solver == StaticSolver::Cholesky) {
      ldlt_.compute(k_);
      if (ldlt_.info() != Eigen::Success) throw std::runtime_error("static solve: LDLT factorisation failed");
    } else {
      const double tol = settings_.cg_tolerance > 0 ? settings_.cg_tolerance
                                                    : 16 * double(std::numeric_limits<S>::epsilon());
      cg_.setTolerance(S(tol));
      cg_.setMaxIterations(settings_.cg_max_iterations);
      cg_.compute(k_);
      if (cg_.info() != Eigen::Success) throw std::runtime_error("static solve: preconditioner failed");
    }
  }

  const Eigen::SparseMatrix<S>& matrix() const { return k_; }
  const PlateGauge& gauge() const { return gauge_; }

  // Equilibrium under body force by (b_x = 0): the linear solve, then `newton_steps` steps.
  StaticField<S> solve(const std::vector<S>& by, int newton_steps) {
    StaticField<S> out;
    const std::vector<S> zero(by.size(), S(0));
    const Vector rhs = reduce(gauge_, zero, by);
    Vector q = linear_solve(rhs, out);
    expand(gauge_, q, out.ux, out.uy);
    std::vector<S> rx, ry;
    force_residual(family_, c_volume_, by, out.ux, out.uy, rx, ry);
    out.newton_residuals.push_back(max_abs(rx, ry));
    // Steps until the residual is well under its rounding floor, or a step no longer halves
    // it (in float the solve's own error, not the force's rounding, sets where that is).
    const double floor = residual_floor(by);
    Vector best = q;
    double best_residual = out.newton_residuals.back();
    for (int step = 0; step < newton_steps && best_residual > floor / 8; ++step) {
      q += linear_solve(reduce(gauge_, rx, ry), out);
      expand(gauge_, q, out.ux, out.uy);
      force_residual(family_, c_volume_, by, out.ux, out.uy, rx, ry);
      const double residual = max_abs(rx, ry);
      out.newton_residuals.push_back(residual);
      ++out.newton_steps;
      if (!(residual < best_residual)) break;
      const bool halved = residual < best_residual / 2;
      best = q;
      best_residual = residual;
      if (!halved) break;
    }
    expand(gauge_, best, out.ux, out.uy);
    return out;
  }

  // The rounding floor of the force residual in S (tests/statics derive it): 4 eps c V per
  // bond term, n terms per node, plus eps |b|. Newton stops there.
  double residual_floor(const std::vector<S>& by) const {
    std::int64_t most = 0;
    for (size_t n = 0; n + 1 < family_.first.size(); ++n) most = std::max(most, family_.first[n + 1] - family_.first[n]);
    S b(0);
    for (const S& v : by) b = abs(v) > b ? abs(v) : b;
    const double eps = double(std::numeric_limits<S>::epsilon());
    return 4 * double(most) * eps * to_double(c_volume_) + eps * to_double(b);
  }

 private:
  Vector linear_solve(const Vector& rhs, StaticField<S>& out) {
    if (settings_.solver == StaticSolver::Cholesky) return ldlt_.solve(rhs);
    Vector q = cg_.solve(rhs);
    out.cg_iterations += int(cg_.iterations());
    if (cg_.info() != Eigen::Success)
      throw std::runtime_error("static solve: conjugate gradient did not converge in " +
                               std::to_string(cg_.iterations()) + " iterations");
    return q;
  }

  const Family<S>& family_;
  GridShape shape_;
  S c_volume_;
  StaticSettings settings_;
  PlateGauge gauge_;
  Eigen::SparseMatrix<S> k_;
  Eigen::SimplicialLDLT<Eigen::SparseMatrix<S>, Eigen::Lower, Eigen::AMDOrdering<int>> ldlt_;
  Eigen::ConjugateGradient<Eigen::SparseMatrix<S>, Eigen::Lower | Eigen::Upper, Eigen::IncompleteCholesky<S>> cg_;
};

// The largest bond stretch of a field and the bond where it is. `linearised`: s = n . eta / |xi|,
// exactly proportional to the load in the linear solve (what sigma_crit scales).
template <class S> struct StretchPeak {
  S stretch{0};
  int node = -1, partner = -1;
};

template <class S>
StretchPeak<S> max_stretch(const Family<S>& f, const std::vector<S>& ux, const std::vector<S>& uy, bool linearised) {
  StretchPeak<S> peak;
  const std::int64_t n_nodes = std::int64_t(ux.size());
  for (std::int64_t n = 0; n < n_nodes; ++n)
    for (std::int64_t e = f.first[n]; e < f.first[n + 1]; ++e) {
      const std::int32_t m = f.partner[e];
      const S ex = ux[m] - ux[n], ey = uy[m] - uy[n];
      S s;
      if (linearised) {
        s = (f.xi_x[e] * ex + f.xi_y[e] * ey) / (f.xi_length[e] * f.xi_length[e]);
      } else {
        const S rx = f.xi_x[e] + ex, ry = f.xi_y[e] + ey;
        s = (sqrt(rx * rx + ry * ry) - f.xi_length[e]) / f.xi_length[e];
      }
      if (s > peak.stretch) peak = {s, int(n), int(m)};
    }
  return peak;
}

}  // namespace brittle
