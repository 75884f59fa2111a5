#pragma once
// The bond-based PMB equilibrium equations of the plate, sum_j f_ij V_j + b_i = 0, over the
// reference kernel's data (the family's bond lists, each bond listed at both ends).
//
// Bond force (paper Sec. 2, docs/problem.md "Model"): f = c s r / |r|, r = xi + eta, s = (|r| - |xi|) / |xi|. Its
// derivative with respect to eta (= u_j - u_i), with e = r / |r|:
//   df/deta = c [ e e^T / |xi| + s / |r| (I - e e^T) ]
// (d|r|/deta = e^T, de/deta = (I - e e^T) / |r|). At the reference configuration (eta = 0,
// s = 0, e = n = xi / |xi|) this is c n n^T / |xi|: each intact bond adds k n n^T, with
// k = c V_j / |xi|, to the 2x2 block (i, i) and -k n n^T to (i, j) of the stiffness K, where
// K u = b is the linearised system (K = -dF/du, symmetric positive semi-definite, its null
// space the rigid-body modes; plate_gauge.hpp removes them).
#include "core/scalar.hpp"
#include "discretization/family.hpp"
#include "model/bond_law.hpp"
#include "statics/eigen.hpp"
#include "statics/plate_gauge.hpp"

#include <cstdint>
#include <vector>

namespace brittle {

// Internal force density F_i = sum_j c V s r / |r| at displacement u, in the run's scalar, in
// the family order and with the reference kernel's operations (eta first, then xi + eta).
template <class S>
void internal_force(const Family<S>& f, const S& c_volume, const std::vector<S>& ux, const std::vector<S>& uy,
                    std::vector<S>& fx, std::vector<S>& fy) {
  const std::int64_t n_nodes = std::int64_t(ux.size());
  fx.assign(n_nodes, S(0));
  fy.assign(n_nodes, S(0));
  for (std::int64_t n = 0; n < n_nodes; ++n) {
    S sx(0), sy(0);
    for (std::int64_t e = f.first[n]; e < f.first[n + 1]; ++e) {
      const std::int32_t m = f.partner[e];
      const S ex = ux[m] - ux[n], ey = uy[m] - uy[n];
      const S rx = f.xi_x[e] + ex;
      const S ry = f.xi_y[e] + ey;
      const S length = sqrt(rx * rx + ry * ry);
      const auto bond = bond_stretch<StretchForm::Difference, ScalarLanes<S>>(f.xi_x[e], f.xi_y[e], f.xi_length[e], ex, ey, length);
      const S coefficient = force_coefficient(bond, c_volume, length);
      sx += coefficient * rx;
      sy += coefficient * ry;
    }
    fx[n] = sx;
    fy[n] = sy;
  }
}

// Stiffness K = -dF/du on the gauge's unknowns. With `linear`, the reference tangent
// c V n n^T / |xi| (u ignored); otherwise the full tangent at u (formula above).
template <class S>
Eigen::SparseMatrix<S> stiffness(const Family<S>& f, const S& c_volume, const PlateGauge& gauge,
                                 const std::vector<S>& ux, const std::vector<S>& uy, bool linear) {
  using Triplet = Eigen::Triplet<S>;
  std::vector<Triplet> triplets;
  triplets.reserve(size_t(f.entries()) * 8);
  const std::int64_t n_nodes = std::int64_t(f.first.size()) - 1;
  auto add = [&](std::int64_t row_dof, std::int64_t col_dof, const S& value) {
    const std::int32_t r = gauge.column[row_dof], c = gauge.column[col_dof];
    if (r < 0 || c < 0) return;
    triplets.emplace_back(r, c, gauge.sign[row_dof] * gauge.sign[col_dof] == 1 ? value : S(-value));
  };
  for (std::int64_t n = 0; n < n_nodes; ++n) {
    for (std::int64_t e = f.first[n]; e < f.first[n + 1]; ++e) {
      const std::int32_t m = f.partner[e];
      S block[2][2];
      if (linear) {
        const S nx = f.xi_x[e] / f.xi_length[e], ny = f.xi_y[e] / f.xi_length[e];
        const S k = c_volume / f.xi_length[e];
        block[0][0] = k * nx * nx;
        block[0][1] = block[1][0] = k * nx * ny;
        block[1][1] = k * ny * ny;
      } else {
        const S rx = f.xi_x[e] + (ux[m] - ux[n]);
        const S ry = f.xi_y[e] + (uy[m] - uy[n]);
        const S length = sqrt(rx * rx + ry * ry);
        const auto bond = BondStretch<ScalarLanes<S>, StretchForm::Difference>{difference_stretch(length, f.xi_length[e])};
        const S ex = rx / length, ey = ry / length;
        const S a = c_volume / f.xi_length[e], b = force_coefficient(bond, c_volume, length);
        block[0][0] = a * ex * ex + b * (S(1) - ex * ex);
        block[0][1] = block[1][0] = a * ex * ey - b * ex * ey;
        block[1][1] = a * ey * ey + b * (S(1) - ey * ey);
      }
      for (int p = 0; p < 2; ++p)
        for (int q = 0; q < 2; ++q) {
          add(2 * n + p, 2 * n + q, block[p][q]);
          add(2 * n + p, 2 * std::int64_t(m) + q, S(-block[p][q]));
        }
    }
  }
  Eigen::SparseMatrix<S> k(gauge.unknowns, gauge.unknowns);
  k.setFromTriplets(triplets.begin(), triplets.end());
  return k;
}

// Node forces -> the gauge's equations (T^T f: the merged corner unknown gets the top corner's
// force minus the bottom one's), and displacements in the gauge -> its unknowns (q = u at the
// first displacement of each unknown), and back (u = T q).
template <class S>
Eigen::Matrix<S, Eigen::Dynamic, 1> reduce(const PlateGauge& gauge, const std::vector<S>& vx, const std::vector<S>& vy) {
  Eigen::Matrix<S, Eigen::Dynamic, 1> q = Eigen::Matrix<S, Eigen::Dynamic, 1>::Zero(gauge.unknowns);
  for (size_t n = 0; n < vx.size(); ++n)
    for (int p = 0; p < 2; ++p) {
      const std::int32_t c = gauge.column[2 * n + p];
      if (c < 0) continue;
      const S v = p == 0 ? vx[n] : vy[n];
      q[c] += gauge.sign[2 * n + p] == 1 ? v : S(-v);
    }
  return q;
}

template <class S>
Eigen::Matrix<S, Eigen::Dynamic, 1> gauge_unknowns(const PlateGauge& gauge, const std::vector<S>& ux,
                                                   const std::vector<S>& uy) {
  Eigen::Matrix<S, Eigen::Dynamic, 1> q = Eigen::Matrix<S, Eigen::Dynamic, 1>::Zero(gauge.unknowns);
  std::vector<char> seen(size_t(gauge.unknowns), 0);
  for (size_t n = 0; n < ux.size(); ++n)
    for (int p = 0; p < 2; ++p) {
      const std::int32_t c = gauge.column[2 * n + p];
      if (c < 0 || seen[c]) continue;
      seen[c] = 1;
      const S v = p == 0 ? ux[n] : uy[n];
      q[c] = gauge.sign[2 * n + p] == 1 ? v : S(-v);
    }
  return q;
}

template <class S>
void expand(const PlateGauge& gauge, const Eigen::Matrix<S, Eigen::Dynamic, 1>& q, std::vector<S>& ux, std::vector<S>& uy) {
  const size_t n_nodes = gauge.column.size() / 2;
  ux.assign(n_nodes, S(0));
  uy.assign(n_nodes, S(0));
  for (size_t n = 0; n < n_nodes; ++n)
    for (int p = 0; p < 2; ++p) {
      const std::int32_t c = gauge.column[2 * n + p];
      if (c < 0) continue;
      const S v = gauge.sign[2 * n + p] == 1 ? q[c] : S(-q[c]);
      (p == 0 ? ux : uy)[n] = v;
    }
}

}  // namespace brittle
