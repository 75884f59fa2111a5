#pragma once
// How a bond's stretch is computed (numerics.stretch). With eta = u_j - u_i and
// r = xi + eta:
//   difference: s = (|r| - |xi|) / |xi|, the paper's form. At small strain |r| and |xi| agree
//               in most of their bits, so the subtraction cancels them: relative error about
//               eps |xi| / | |r| - |xi| | = eps / |s|.
//   stable:     s = (2 xi.eta + eta.eta) / (|xi| (|r| + |xi|)), the same real number
//               (|r|^2 - |xi|^2 = 2 xi.eta + eta.eta), with no subtraction of nearly equal
//               values: relative error a few eps (kernel/bond_stretch.hpp computes both forms;
//               tests/kernel/test_bond_stretch.cpp measures their errors).
namespace brittle {

enum class StretchForm { Difference, Stable };

inline const char* stretch_form_name(StretchForm f) { return f == StretchForm::Stable ? "stable" : "difference"; }

}  // namespace brittle
