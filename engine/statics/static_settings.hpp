#pragma once
// How the static equilibrium is solved (statics/static_solve.hpp); kept apart from the solver
// so that what records the settings need not include Eigen.
namespace brittle {

enum class StaticSolver { ConjugateGradient, Cholesky };

inline const char* static_solver_name(StaticSolver s) {
  return s == StaticSolver::ConjugateGradient ? "conjugate gradient, incomplete Cholesky" : "sparse LDLT, AMD order";
}

struct StaticSettings {
  StaticSolver solver = StaticSolver::Cholesky;
  int newton_steps = 0;           // at most this many fixed-tangent steps on the full PMB force after
                                  // the linear solve (StaticSolve::solve takes the count; this is what a run uses)
  double cg_tolerance = 0;        // relative residual |K u - b| / |b|; 0: 16 eps of the scalar
  int cg_max_iterations = 100000;
};

}  // namespace brittle
