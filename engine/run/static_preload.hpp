#pragma once
// The preloaded start of a run (loading.mode = preloaded): the static equilibrium of the
// pre-cracked plate under the preload, from statics/static_solve.hpp, and the largest
// preload that breaks no bond, sigma_crit = sigma_ref s0 / s_max(sigma_ref) (the linearised
// stretch is proportional to the load).
#include "discretization/grid.hpp"
#include "kernel/force_kernel.hpp"
#include "scene/scene.hpp"
#include "statics/static_settings.hpp"

#include <nlohmann/json.hpp>

#include <vector>

namespace brittle {

// What the preloaded runs use, recorded in their provenance: the direct solver (bench/notes.md
// has the comparison with conjugate gradient) and up to 40 fixed-tangent Newton steps on the
// full PMB force, until the force residual is at the scalar's rounding floor.
StaticSettings preload_solver_settings();

struct PreloadSummary {
  double reference_traction = 0;  // Pa, the load of the linear solve that sigma_crit scales
  double max_stretch_per_pa = 0;  // linearised s_max / sigma
  int peak_node = -1, peak_partner = -1;
  double critical_traction = 0;   // sigma_crit, Pa
  double preload = 0;             // Pa
  std::vector<double> newton_residuals;  // max |F(u) + b| (N/m^3) after each solve step
  int cg_iterations = 0;
  double solve_seconds = 0;       // assembly, factorisation and solves
  long long stiffness_nonzeros = 0;
};

nlohmann::json preload_summary_json(const PreloadSummary& p, const StaticSettings& settings);

template <class S> struct PreloadedStart {
  std::vector<S> ux, uy;
  PreloadSummary summary;
};

// The static field under loading.preload_fraction * sigma_crit (zero field for fraction 0).
template <class S>
PreloadedStart<S> static_preload(const Scene& scene, const Grid<S>& grid, const LawConstants<S>& law,
                                 const StaticSettings& settings);
// Double-double: solved in float128 and rounded (static_preload.cpp says why).
template <>
PreloadedStart<DoubleDouble> static_preload<DoubleDouble>(const Scene& scene, const Grid<DoubleDouble>& grid,
                                                const LawConstants<DoubleDouble>& law, const StaticSettings& settings);
// Stochastic rounding: the round-to-nearest field of its T (static_preload.cpp says why).
template <>
PreloadedStart<Stochastic<float>> static_preload<Stochastic<float>>(const Scene& scene, const Grid<Stochastic<float>>& grid,
                                                                    const LawConstants<Stochastic<float>>& law,
                                                                    const StaticSettings& settings);
template <>
PreloadedStart<Stochastic<double>> static_preload<Stochastic<double>>(const Scene& scene, const Grid<Stochastic<double>>& grid,
                                                                      const LawConstants<Stochastic<double>>& law,
                                                                      const StaticSettings& settings);

}  // namespace brittle
