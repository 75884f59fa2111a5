#include "run/static_preload.hpp"

#include "discretization/family.hpp"
#include "run/engine.hpp"  // law_constants
#include "statics/static_solve.hpp"

#include <chrono>

namespace brittle {

StaticSettings preload_solver_settings() {
  StaticSettings s;
  s.solver = StaticSolver::Cholesky;
  s.newton_steps = 40;
  return s;
}

nlohmann::json preload_summary_json(const PreloadSummary& p, const StaticSettings& settings) {
  return {{"solver", static_solver_name(settings.solver)},
          {"newton_steps", settings.newton_steps},
          {"reference_traction", p.reference_traction},
          {"max_stretch_per_pa", p.max_stretch_per_pa},
          {"peak_bond", {p.peak_node, p.peak_partner}},
          {"critical_traction", p.critical_traction},
          {"preload", p.preload},
          {"newton_residuals", p.newton_residuals},
          {"cg_iterations", p.cg_iterations},
          {"stiffness_nonzeros", p.stiffness_nonzeros},
          {"solve_seconds", p.solve_seconds}};
}

template <class S>
PreloadedStart<S> static_preload(const Scene& scene, const Grid<S>& grid, const LawConstants<S>& law,
                                 const StaticSettings& settings) {
  const auto start = std::chrono::steady_clock::now();
  PreloadedStart<S> out;
  PreloadSummary& p = out.summary;
  const Family<S> family = make_family<S>(grid, scene.grid.horizon_factor, scene.numerics.order, scene.precrack.enabled);
  StaticSolve<S> solve(family, grid.shape, law.c_volume, settings);
  p.stiffness_nonzeros = solve.matrix().nonZeros();

  // sigma_crit from the linear solve at a reference load: s_max is linear in sigma there.
  p.reference_traction = 1e6;
  const StaticField<S> unit = solve.solve(edge_traction_body_force(grid.shape, S(p.reference_traction), loaded_row_thickness(grid)), 0);
  const StretchPeak<S> peak = max_stretch(family, unit.ux, unit.uy, true);
  p.max_stretch_per_pa = to_double(peak.stretch) / p.reference_traction;
  p.peak_node = peak.node;
  p.peak_partner = peak.partner;
  p.critical_traction = to_double(law.s0) / p.max_stretch_per_pa;
  p.cg_iterations = unit.cg_iterations;

  p.preload = scene.loading.preload_fraction * p.critical_traction;
  out.ux.assign(grid.shape.nodes(), S(0));
  out.uy.assign(grid.shape.nodes(), S(0));
  if (p.preload > 0) {
    StaticField<S> field = solve.solve(edge_traction_body_force(grid.shape, S(p.preload), loaded_row_thickness(grid)), settings.newton_steps);
    out.ux = std::move(field.ux);
    out.uy = std::move(field.uy);
    p.newton_residuals = field.newton_residuals;
    p.cg_iterations += field.cg_iterations;
  }
  p.solve_seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return out;
}

namespace {
// The same grid in another scalar, each coordinate through `convert`.
template <class To, class From, class Convert> Grid<To> grid_in(const Grid<From>& grid, Convert convert) {
  Grid<To> out;
  out.shape = grid.shape;
  out.frame = grid.frame;
  out.dx = convert(grid.dx);
  out.dy = convert(grid.dy);
  out.vertex = grid.vertex;
  for (const From& x : grid.x) out.x.push_back(convert(x));
  for (const From& y : grid.y) out.y.push_back(convert(y));
  return out;
}

// Stochastic rounding rounds the bond law's and the integrator's operations only
// (core/stochastic_rounding.hpp): the start is T's round-to-nearest static field.
template <class T>
PreloadedStart<Stochastic<T>> preload_rounded_to_nearest(const Scene& scene, const Grid<Stochastic<T>>& grid,
                                                         const StaticSettings& settings) {
  const Grid<T> plain = grid_in<T>(grid, [](const Stochastic<T>& x) { return x.v; });
  const PreloadedStart<T> start = static_preload<T>(scene, plain, law_constants<T>(scene, plain), settings);
  PreloadedStart<Stochastic<T>> out;
  out.summary = start.summary;
  out.ux.assign(start.ux.begin(), start.ux.end());
  out.uy.assign(start.uy.begin(), start.uy.end());
  return out;
}
}  // namespace

// Eigen has no NumTraits for DoubleDouble (core/double_double.hpp), so a double-double run takes the static field solved in float128 (113 bits, more than its 106) on
// the same coordinates, rounded to double-double (hi, then the rest).
template <>
PreloadedStart<DoubleDouble> static_preload<DoubleDouble>(const Scene& scene, const Grid<DoubleDouble>& grid,
                                                const LawConstants<DoubleDouble>&, const StaticSettings& settings) {
  const Grid<float128> wide_grid = grid_in<float128>(grid, [](const DoubleDouble& x) { return to_float128(x); });
  const PreloadedStart<float128> wide =
      static_preload<float128>(scene, wide_grid, law_constants<float128>(scene, wide_grid), settings);
  auto narrow = [](const float128& x) {
    const double hi = static_cast<double>(x);
    return DoubleDouble(hi, static_cast<double>(x - float128(hi)));
  };
  PreloadedStart<DoubleDouble> out;
  out.summary = wide.summary;
  for (const float128& u : wide.ux) out.ux.push_back(narrow(u));
  for (const float128& u : wide.uy) out.uy.push_back(narrow(u));
  return out;
}

template <>
PreloadedStart<Stochastic<float>> static_preload<Stochastic<float>>(const Scene& scene, const Grid<Stochastic<float>>& grid,
                                                                    const LawConstants<Stochastic<float>>&,
                                                                    const StaticSettings& settings) {
  return preload_rounded_to_nearest<float>(scene, grid, settings);
}
template <>
PreloadedStart<Stochastic<double>> static_preload<Stochastic<double>>(const Scene& scene, const Grid<Stochastic<double>>& grid,
                                                                      const LawConstants<Stochastic<double>>&,
                                                                      const StaticSettings& settings) {
  return preload_rounded_to_nearest<double>(scene, grid, settings);
}

#define BRITTLE_INSTANTIATE(S)                                                                   \
  template PreloadedStart<S> static_preload<S>(const Scene&, const Grid<S>&, const LawConstants<S>&, \
                                               const StaticSettings&);
BRITTLE_INSTANTIATE(float)
BRITTLE_INSTANTIATE(double)
BRITTLE_INSTANTIATE(long double)
BRITTLE_INSTANTIATE(float128)  // double-double and the stochastic scalars: the specializations above
#undef BRITTLE_INSTANTIATE

}  // namespace brittle
