// The fast kernel's geometry (stencil_geometry.hpp) must reproduce make_family's reference
// bonds exactly: the same xi_x, xi_y and |xi| bits for every entry, in both frames, for every
// scalar type, and the forward half must be the second half of the search order.
#include "discretization/family.hpp"
#include "kernel/stencil_geometry.hpp"
#include "support/test_support.hpp"

#include <gtest/gtest.h>

#include <cstring>

namespace brittle {
namespace {

template <class S> bool same_bits(const S& a, const S& b) {
  return std::memcmp(&a, &b, ScalarTraits<S>::significant_bytes) == 0;
}

template <class S> void check_geometry(const char* frame, int lane_width) {
  // 203x82: the benchmark's coarse grid, large enough for rounding to make y[j+dj] - y[j]
  // take several values per dj (the reason |xi| is tabulated per value, not per dj).
  const Scene scene =
      test::load(test::small_scene(203, 82), {{"grid.frame", frame}, {"numerics.scalar", ScalarTraits<S>::name}}).scene;
  const Grid<S> grid = make_grid<S>(scene);
  const Family<S> family = make_family<S>(scene, grid);
  const StencilGeometry<S> g = make_stencil_geometry<S>(grid, scene.grid.horizon_factor, lane_width);
  ASSERT_EQ(g.slots, int(family.stencil.size()));
  std::int64_t mismatches = 0;
  for (int n = 0; n < g.nx * g.ny; ++n) {
    const int i = n % g.nx, j = n / g.nx;
    for (std::int64_t e = family.first[n]; e < family.first[n + 1]; ++e) {
      const int s = family.slot[e];
      // The lower end owns the bond: forward slot f seen from there, or from the partner.
      const bool own = s >= g.half;
      const int f = own ? s - g.half : g.half - 1 - s;
      const Offset o = g.forward[f];
      const int di = own ? o.di : -o.di, dj = own ? o.dj : -o.dj;
      const S xi_x = g.x()[i + di] - g.x()[i];
      const S xi_y = g.xi_y(j, dj);
      const S length = own ? g.length(f, j)[i] : g.length(f, j - o.dj)[i - o.di];
      if (!same_bits(xi_x, family.xi_x[e]) || !same_bits(xi_y, family.xi_y[e]) || !same_bits(length, family.xi_length[e]))
        ++mismatches;
    }
  }
  EXPECT_EQ(mismatches, 0) << ScalarTraits<S>::name << " frame " << frame;
}

TEST(StencilGeometry, ReproducesTheReferenceBondsInEveryScalarAndFrame) {
  for (const char* frame : {"symmetric", "biased"}) {
    check_geometry<float>(frame, 16);
    check_geometry<double>(frame, 8);
    check_geometry<long double>(frame, 1);
    check_geometry<float128>(frame, 1);
  }
}

TEST(StencilGeometry, ForwardSlotsAreTheSecondHalfOfTheSearchOrder) {
  const Scene scene = test::load(test::small_scene(41, 16)).scene;
  const StencilGeometry<double> g = make_stencil_geometry<double>(make_grid<double>(scene), scene.grid.horizon_factor, 8);
  // m = 4.01: the 48 lattice offsets with di^2 + dj^2 <= 16.08 (BENCHMARK.md), 24 per half.
  EXPECT_EQ(g.slots, 48);
  EXPECT_EQ(g.half, 24);
  for (const Offset& o : g.forward) EXPECT_TRUE(o.dj > 0 || (o.dj == 0 && o.di > 0)) << o.di << "," << o.dj;
  EXPECT_EQ(g.lead % 8, 0);
  EXPECT_GE(g.lead, g.radius);
}

}  // namespace
}  // namespace brittle
