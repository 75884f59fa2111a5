#pragma once
// The error of a run against its reference: a run of the same scene in a wider arithmetic
// (float128), same grid, family order and frame. Both displacement fields are read in the type
// each run stored them in and widened to float128 (exact for float, double and long double), so
// the error is never the artefact of rounding to a narrower type first.
//
// Measure: relative L2 norm over every node's (u_x, u_y),
//   ||u - u_ref||_2 / ||u_ref||_2,
// in float128, converted to double only at the end.
#include "core/scalar.hpp"
#include "study/run_outputs.hpp"

#include <vector>

namespace brittle {

// A snapshot field of `run` at `time`, read in the run's own scalar type and widened to float128.
std::vector<float128> wide_field(const RunOutputs& run, const std::string& field, double time);

// ||u - ref||_2 / ||ref||_2; 0 if both are zero, +inf if only ref is. Throws std::invalid_argument
// if the sizes differ.
double relative_l2_difference(const std::vector<float128>& u, const std::vector<float128>& ref);

// The displacement error of `run` against `reference` at `time`. Throws RunFailure if the grids
// differ or either has no displacement snapshot at `time`.
double reference_error(const RunOutputs& run, const RunOutputs& reference, double time);

}  // namespace brittle
