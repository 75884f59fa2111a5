// The static equilibrium solve (statics/static_solve.hpp): its residuals against the rounding
// floor of the run's scalar, mirror symmetry, agreement with an independent damped dynamic run
// (dynamic relaxation with the engine's Velocity-Verlet), and the preload that breaks no bond.
#include "run/engine.hpp"
#include "run/static_preload.hpp"
#include "scene/derived.hpp"
#include "statics/static_solve.hpp"
#include "support/test_support.hpp"

#include <Eigen/Dense>
#include <gtest/gtest.h>

#include <cmath>
#include <limits>

namespace brittle {
namespace {

using test::load;
using test::small_scene;

template <class S> struct Plate {
  Scene scene;
  Grid<S> grid;
  LawConstants<S> law;
  Family<S> family;
  explicit Plate(const Scene& s)
      : scene(s), grid(make_grid<S>(s.grid)), law(law_constants<S>(s, grid)),
        family(make_family<S>(grid, s.grid.horizon_factor, s.numerics.order, s.precrack.enabled)) {}
};

// 41 x 16 nodes: the tests' small plate (tests/support), a few horizons each way.
Scene small_plate(const std::string& order = "search", double traction = 1e6) {
  auto doc = small_scene(41, 16);
  doc["numerics"]["order"] = order;
  doc["loading"]["traction"] = traction;
  return load(doc).scene;
}

template <class S> S eps_of() { return std::numeric_limits<S>::epsilon(); }

template <class T> class StaticSolveTyped : public ::testing::Test {};
using Scalars = ::testing::Types<float, double, long double, float128>;
TYPED_TEST_SUITE(StaticSolveTyped, Scalars);

// Force residual F(u) + b after the linear solve and the fixed-tangent Newton steps, against
// the rounding floor of evaluating it in S: each bond term c V s r/|r| has s from a difference
// of lengths ~|xi| rounded to a few ulps, an absolute error of about 4 eps in s, so 4 eps c V per
// term and n terms per node (the summation adds n eps |term| with |term| ~ c V s << c V); the
// load b adds eps |b|. Newton stops at this floor (StaticSolve::residual_floor); the test fails
// if 40 steps do not get there, and checks the bound per node with the node's own n and b.
TYPED_TEST(StaticSolveTyped, ForceResidualIsAtTheRoundingFloor) {
  using S = TypeParam;
  const Plate<S> p(small_plate());
  StaticSolve<S> solve(p.family, p.grid.shape, p.law.c_volume, preload_solver_settings());
  const auto by = edge_traction_body_force(p.grid.shape, S(p.scene.loading.traction), p.grid.dx);
  const StaticField<S> field = solve.solve(by, 40);
  EXPECT_LE(field.newton_residuals.back(), solve.residual_floor(by)) << scalar_name<S>();
  std::vector<S> rx, ry;
  force_residual(p.family, p.law.c_volume, by, field.ux, field.uy, rx, ry);
  const double eps = to_double(eps_of<S>());
  double worst = 0;
  for (size_t n = 0; n < rx.size(); ++n) {
    const double terms = double(p.family.first[n + 1] - p.family.first[n]);
    const double bound = 4 * terms * eps * to_double(p.law.c_volume) + eps * std::abs(to_double(by[n]));
    worst = std::max(worst, std::max(std::abs(to_double(rx[n])), std::abs(to_double(ry[n]))) / bound);
  }
  EXPECT_LE(worst, 1.0) << scalar_name<S>();
  std::printf("%s: force residual after %d Newton steps: %.3e (linear solve %.3e), floor %.3e, worst node %.3f of its bound\n",
              scalar_name<S>(), field.newton_steps, field.newton_residuals.back(), field.newton_residuals.front(),
              solve.residual_floor(by), worst);
}

// The linear system's own residual b - K u (in Wide<S>, so the check adds no rounding of S)
// against the backward error of a stable solve: eps times (|K| |u| + |b|) per row, times the
// row's nonzeros (each product and sum rounds once; the factorisation's growth on this
// positive-definite matrix stays below the same count: measured 0.05..0.2 of it).
TYPED_TEST(StaticSolveTyped, LinearResidualIsWithinTheBackwardErrorBound) {
  using S = TypeParam;
  using W = Wide<S>;
  const Plate<S> p(small_plate());
  StaticSolve<S> solve(p.family, p.grid.shape, p.law.c_volume, preload_solver_settings());
  const auto by = edge_traction_body_force(p.grid.shape, S(p.scene.loading.traction), p.grid.dx);
  const StaticField<S> field = solve.solve(by, 0);
  const std::vector<S> zero(by.size(), S(0));
  const auto q = gauge_unknowns(solve.gauge(), field.ux, field.uy);
  const auto rhs = reduce(solve.gauge(), zero, by);
  const auto& k = solve.matrix();
  std::vector<W> residual(size_t(k.rows())), scale(size_t(k.rows()));
  std::vector<int> nonzeros(size_t(k.rows()), 0);
  for (int r = 0; r < k.rows(); ++r) {
    residual[r] = W(rhs[r]);
    scale[r] = abs(W(rhs[r]));
  }
  for (int c = 0; c < k.outerSize(); ++c)
    for (typename Eigen::SparseMatrix<S>::InnerIterator it(k, c); it; ++it) {
      residual[it.row()] -= W(it.value()) * W(q[c]);
      scale[it.row()] += abs(W(it.value()) * W(q[c]));
      ++nonzeros[it.row()];
    }
  double worst = 0;
  for (int r = 0; r < k.rows(); ++r)
    worst = std::max(worst, to_double(abs(residual[r]) / (W(nonzeros[r]) * W(eps_of<S>()) * scale[r])));
  EXPECT_LE(worst, 1.0) << scalar_name<S>();
}

// Dense check of the assembly: K u equals -F(u) to first order, for a small random-free
// displacement (a smooth field), i.e. the tangent is the derivative of the force.
TEST(StaticSolve, ReferenceTangentIsTheDerivativeOfTheForce) {
  const Plate<double> p(small_plate());
  const GridShape& g = p.grid.shape;
  std::vector<double> ux(g.nodes()), uy(g.nodes());
  const double amplitude = 1e-9;  // m: stretches ~1e-6, so the O(s^2) remainder is ~1e-6 of the force
  for (int n = 0; n < g.nodes(); ++n) {
    ux[n] = amplitude * std::sin(70 * p.grid.x[n] + 30 * p.grid.y[n]);
    uy[n] = amplitude * std::cos(50 * p.grid.x[n] - 90 * p.grid.y[n]);
  }
  const PlateGauge gauge = plate_gauge(g);
  // Pinned corners carry zero: set them so the field is in the gauge's range.
  for (int n : {g.index(g.nx - 1, 0), g.index(g.nx - 1, g.ny - 1)}) ux[n] = 0;
  uy[g.index(g.nx - 1, 0)] = -uy[g.index(g.nx - 1, g.ny - 1)];
  const auto k = stiffness(p.family, p.law.c_volume, gauge, ux, uy, true);
  const Eigen::VectorXd ku = k * gauge_unknowns(gauge, ux, uy);
  std::vector<double> fx, fy;
  internal_force(p.family, p.law.c_volume, ux, uy, fx, fy);
  const Eigen::VectorXd minus_f = -reduce(gauge, fx, fy);
  EXPECT_LE((ku - minus_f).norm(), 1e-4 * minus_f.norm());
  EXPECT_GT(minus_f.norm(), 0.0);
}

// The smallest eigenvalue of the gauged stiffness (dense, small plate): turns residuals into
// displacement errors, |u - u*| <= |r| / lambda_min.
double smallest_eigenvalue(const Eigen::SparseMatrix<double>& k) {
  const Eigen::MatrixXd dense(k);
  Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> eig(dense, Eigen::EigenvaluesOnly);
  return eig.eigenvalues()[0];
}

// Mirrored order, symmetric frame: K commutes with the mirror map M (u_x even, u_y odd about
// y = 0) and b is mirror-symmetric, so the antisymmetric part u_a = (u - M u) / 2 of the computed
// solution solves K u_a = -r_a, r_a the antisymmetric part of its residual: |u_a| <= |r_a| /
// lambda_min. The sparse LDLT's AMD order and the sorted rows of K do not follow the mirror, so
// the bits are not mirror-exact; what the test asks is that the asymmetry is no more than the
// residual explains (an assembly or gauge that broke the symmetry would leave a large u_a with
// a tiny residual).
TEST(StaticSolve, MirrorAsymmetryIsWhatTheResidualExplains) {
  const Plate<double> p(small_plate("mirrored"));
  const GridShape& g = p.grid.shape;
  StaticSolve<double> solve(p.family, g, p.law.c_volume, preload_solver_settings());
  const auto by = edge_traction_body_force(g, p.scene.loading.traction, p.grid.dx);
  const StaticField<double> field = solve.solve(by, 0);
  const std::vector<double> zero(by.size(), 0.0);
  const Eigen::VectorXd q = gauge_unknowns(solve.gauge(), field.ux, field.uy);
  const Eigen::VectorXd r = reduce(solve.gauge(), zero, by) - solve.matrix() * q;
  std::vector<double> ux_a(g.nodes()), uy_a(g.nodes()), rx(g.nodes()), ry(g.nodes());
  std::vector<double> r_ux, r_uy;
  expand(solve.gauge(), Eigen::VectorXd(r), r_ux, r_uy);
  double asym = 0, size = 0;
  for (int n = 0; n < g.nodes(); ++n) {
    const int m = g.mirror(n);
    ux_a[n] = (field.ux[n] - field.ux[m]) / 2;
    uy_a[n] = (field.uy[n] + field.uy[m]) / 2;
    rx[n] = (r_ux[n] - r_ux[m]) / 2;
    ry[n] = (r_uy[n] + r_uy[m]) / 2;
    asym = std::max({asym, std::abs(ux_a[n]), std::abs(uy_a[n])});
    size = std::max({size, std::abs(field.ux[n]), std::abs(field.uy[n])});
  }
  const double ua = gauge_unknowns(solve.gauge(), ux_a, uy_a).norm();
  const double ra = reduce(solve.gauge(), rx, ry).norm();
  const double lambda = smallest_eigenvalue(solve.matrix());
  ASSERT_GT(lambda, 0.0);  // the gauge removed every rigid mode
  // Factor 2: expanding r and reducing its antisymmetric part again counts the merged corner
  // unknown twice.
  EXPECT_LE(ua, 2 * ra / lambda + 4 * std::numeric_limits<double>::epsilon() * size);
  // And in absolute terms: the asymmetry is at the rounding level of the field.
  EXPECT_LE(asym, 1e-10 * size);
  std::printf("mirror asymmetry %.3e of max |u| %.3e; bound %.3e\n", asym, size, 2 * ra / lambda);
}

// Dynamic relaxation: the engine's Velocity-Verlet from u = 0 under the same load, with a
// velocity damping v <- v (1 - gamma dt) after each step, gamma = 2 omega_min (critical for the
// slowest mode, omega_min^2 = lambda_min / rho): every mode's error then decays at least as fast
// as (1 + omega_min t) exp(-omega_min t), run until that is 1e-9. Elastic (no fracture), so it
// relaxes to the nonlinear PMB equilibrium: compared with the Newton-corrected static field,
// after removing the rigid motion the gauge removes, within |T^T r_DR| / lambda_min (r_DR = rho a,
// the dynamic field's force residual; the factor 2 covers the tangent's O(s) change).
// Note the residual is mapped with T^T (reduce) and displacements with gauge_unknowns.
TEST(StaticSolve, DynamicRelaxationReachesTheSameField) {
  auto doc = small_scene(41, 16);
  doc["numerics"]["order"] = "mirrored";
  doc["loading"]["traction"] = 1e6;
  doc["fracture"]["model"] = "none";
  doc["numerics"]["kernel"] = "reference";
  // Half the stability bound of this coarse grid (dx = 2.4 mm), not the paper's 25 ns: the
  // relaxation needs about 20 / omega_min of time, and the bound is what limits the step.
  doc["numerics"]["time_step"] = 0.5 * derive(load(doc).scene).stable_time_step;
  doc["time"]["end"] = doc["numerics"]["time_step"];  // a whole number of steps (the loop below steps on its own)
  const Scene scene = load(doc).scene;
  const Plate<double> p(scene);
  const GridShape& g = p.grid.shape;
  StaticSolve<double> solve(p.family, g, p.law.c_volume, preload_solver_settings());
  const auto by = edge_traction_body_force(g, scene.loading.traction, p.grid.dx);
  const StaticField<double> field = solve.solve(by, 40);
  const double lambda = smallest_eigenvalue(solve.matrix());
  const double omega = std::sqrt(lambda / p.law.density);
  const double dt = scene.numerics.time_step, gamma = 2 * omega;
  double t_end = 0;
  while ((1 + omega * t_end) * std::exp(-omega * t_end) > 1e-9) t_end += 1 / omega;
  const auto steps = std::int64_t(std::ceil(t_end / dt));
  Engine<double, PlainSum<double>> engine(scene);
  for (std::int64_t k = 0; k < steps; ++k) {
    engine.step();
    auto& st = engine.mutable_state();
    for (int n = 0; n < g.nodes(); ++n) {
      st.vx[n] *= 1 - gamma * dt;
      st.vy[n] *= 1 - gamma * dt;
    }
  }
  // Rigid motion (tx, ty, theta, linearised) that puts the dynamic field in the gauge.
  std::vector<double> ux = engine.state().ux.values(), uy = engine.state().uy.values();
  const int tr = g.index(g.nx - 1, g.ny - 1), br = g.index(g.nx - 1, 0);
  const double theta = (ux[tr] - ux[br]) / (p.grid.y[tr] - p.grid.y[br]);  // u_x of a rotation: -theta y
  const double tx = -(ux[tr] - theta * p.grid.y[tr]);
  const double ty = -(uy[tr] + uy[br] + theta * (p.grid.x[tr] + p.grid.x[br])) / 2;
  for (int n = 0; n < g.nodes(); ++n) {
    ux[n] += tx - theta * p.grid.y[n];
    uy[n] += ty + theta * p.grid.x[n];
  }
  std::vector<double> rx(g.nodes()), ry(g.nodes()), dx(g.nodes()), dy(g.nodes());
  for (int n = 0; n < g.nodes(); ++n) {
    rx[n] = p.law.density * engine.state().ax[n];
    ry[n] = p.law.density * engine.state().ay[n];
    dx[n] = ux[n] - field.ux[n];
    dy[n] = uy[n] - field.uy[n];
  }
  const double error = gauge_unknowns(solve.gauge(), dx, dy).norm();
  const double bound = 2 * reduce(solve.gauge(), rx, ry).norm() / lambda;
  const double size = gauge_unknowns(solve.gauge(), field.ux, field.uy).norm();
  std::printf("dynamic relaxation: %lld steps, |u_DR - u_static| %.3e, bound %.3e, |u| %.3e\n", (long long)steps,
              error, bound, size);
  EXPECT_LE(error, bound);
  // The decay target: relative error at the 1e-9 the damping was run for (times 10 for the
  // amplitude of the initial error against |u|, which can exceed 1 mode by mode).
  EXPECT_LE(error, 1e-8 * size);
}

// The largest linearised stretch under the preload is at the pre-crack tip, and sigma_crit is
// the largest static traction that breaks no bond: at 0.99 sigma_crit the preloaded engine
// breaks nothing in its first steps, and the same field scaled to 1.01 sigma_crit breaks a bond
// in its first force evaluation.
TEST(StaticSolve, CriticalPreloadBreaksNoBondAndAbovePreloadDoes) {
  auto doc = small_scene(41, 16);
  doc["loading"]["mode"] = "preloaded";
  doc["loading"]["preload_fraction"] = 0.99;
  doc["loading"]["traction"] = 100e6;  // any value above the preload; the rise time keeps it off
  doc["loading"]["rise_time"] = 1.0;
  const Scene scene = load(doc).scene;
  Engine<double, PlainSum<double>> engine(scene);
  const PreloadSummary& pre = *engine.preload();
  const GridShape& g = engine.grid().shape;
  const double delta = scene.grid.horizon_factor * g.dx;
  for (int n : {pre.peak_node, pre.peak_partner}) {
    EXPECT_LE(std::abs(g.sym_x(g.column(n))), delta) << "peak bond is not at the tip";
    EXPECT_LE(std::abs(g.sym_y(g.row(n))), delta) << "peak bond is not at the tip";
  }
  EXPECT_NEAR(pre.preload, 0.99 * pre.critical_traction, 1e-12 * pre.critical_traction);
  for (int k = 0; k < 10; ++k) engine.step();  // 10 steps: the load rises by 1e-7 of 100 MPa
  EXPECT_EQ(engine.kernel().broken_bonds(), 0);
  auto& st = engine.mutable_state();
  for (auto* f : {&st.ux, &st.uy})
    for (auto& v : *f) v *= 1.01 / 0.99;
  engine.evaluate_accelerations();
  EXPECT_GE(engine.kernel().broken_bonds(), 1);
}

}  // namespace
}  // namespace brittle
