#pragma once
// The Eigen modules the static solve uses (sparse matrices, conjugate gradients, Cholesky).
// GCC 12 warns inside its own AVX-512 intrinsics as Eigen's vector code inlines them (an
// uninitialized `__Y` in _mm512_undefined_*, GCC bug 105593, fixed in GCC 13): not this code's,
// so that warning alone is off for these headers.
#pragma GCC diagnostic push
#pragma GCC diagnostic ignored "-Wmaybe-uninitialized"
#include <Eigen/IterativeLinearSolvers>
#include <Eigen/Sparse>
#include <Eigen/SparseCholesky>
#pragma GCC diagnostic pop
