#pragma once
// How a bond's stretch is computed (numerics.stretch). With eta = u_j - u_i and
// r = xi + eta:
//   difference: s = (|r| - |xi|) / |xi|, the paper's form. At small strain |r| and |xi| agree
//               in most of their bits, so the subtraction cancels them: relative error about
//               eps |xi| / | |r| - |xi| | = eps / |s|.
//   stable:     s = (2 xi.eta + eta.eta) / (|xi| (|r| + |xi|)), the same real number
//               (|r|^2 - |xi|^2 = 2 xi.eta + eta.eta), with no subtraction of nearly equal
//               values: relative error a few eps (model/bond_law.hpp computes both forms;
//               tests/model/test_bond_law.cpp measures their errors).
#include "core/name_table.hpp"

namespace brittle {

enum class StretchForm { Difference, Stable };
inline const NameTable<StretchForm>& stretch_form_names() {
  static const NameTable<StretchForm> table = {{StretchForm::Difference, "difference"},
                                               {StretchForm::Stable, "stable"}};
  return table;
}

inline const char* stretch_form_name(StretchForm f) { return name_of(stretch_form_names(), f).c_str(); }

}  // namespace brittle
