// The fast kernel's geometry (stencil_geometry.hpp) must reproduce make_family's reference
// bonds exactly: the same xi_x, xi_y and |xi| bits for every entry, in both frames, for every
// scalar type, and the forward half must be the second half of the search order.
#include "discretization/family.hpp"
#include "kernel/stencil_geometry.hpp"
#include "support/test_support.hpp"

#include <gtest/gtest.h>

#include <cstring>
#include <string>
#include <type_traits>

namespace brittle {
namespace {

template <class S> bool same_bits(const S& a, const S& b) {
  return std::memcmp(&a, &b, ScalarTraits<S>::significant_bytes) == 0;
}

// |xi| rebuilt from its step as the packs do it: the row's base bit pattern plus the step.
template <class S> S stepped_length(const StencilGeometry<S>& g, int f, int j, int i) {
  using Bits = std::conditional_t<std::is_same_v<S, float>, std::int32_t, std::int64_t>;
  const Bits bits = Bits(g.length_step_base(f, j) + g.length_step(f, j)[i]);
  S x;
  std::memcpy(&x, &bits, sizeof x);
  return x;
}

template <class S> void check_geometry(const char* frame, int lane_width) {
  // 203x82: the benchmark's coarse grid, large enough for rounding to make y[j+dj] - y[j]
  // take several values per dj (the reason |xi| is tabulated per value, not per dj).
  const Scene scene =
      test::load(test::small_scene(203, 82), {{"grid.frame", frame}, {"numerics.scalar", scalar_name<S>()}}).scene;
  const Grid<S> grid = make_grid<S>(scene.grid);
  const Family<S> family = make_family<S>(grid, scene.grid.horizon_factor,
      scene.numerics.order, scene.precrack.enabled);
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
      if constexpr (std::is_same_v<S, float> || std::is_same_v<S, double>) {
        const int row = own ? j : j - o.dj, column = own ? i : i - o.di;
        if (!same_bits(stepped_length(g, f, row, column), family.xi_length[e])) ++mismatches;
      }
    }
  }
  EXPECT_EQ(mismatches, 0) << scalar_name<S>() << " frame " << frame;
  // Steps for float and double (stencil_geometry.hpp); the other scalars read |xi| as it is.
  EXPECT_EQ(g.steps_exact, (std::is_same_v<S, float> || std::is_same_v<S, double>)) << scalar_name<S>();
}

TEST(StencilGeometry, ReproducesTheReferenceBondsInEveryScalarAndFrame) {
  for (const char* frame : {"symmetric", "biased"}) {
    check_geometry<float>(frame, 16);
    check_geometry<double>(frame, 8);
    check_geometry<long double>(frame, 1);
    check_geometry<float128>(frame, 1);
  }
}

// The steps fit on the paper's finest grid and on the 1603-wide scaling grid, in both frames.
// Those are the widest rows: steps up to 512 ulps in double and 1024 in float (numpy, the same
// arithmetic and base; stencil_geometry.hpp's bound of 626 counts from a row's median). They
// do not fit where the rounding of x[i+di] - x[i] outgrows 16 bits. On a biased-frame float row
// of 100000 columns, x reaches 0.1 m, and ulp(x) is 2^16 ulps of |xi| = dx: steps up to 65536
// (numpy, the same arithmetic). Nothing is stepped, so the time step does not matter.
TEST(StencilGeometry, LengthStepsFitThePapersGridsAndNotFarWiderOnes) {
  auto exact = [](int nx, int ny, const char* frame, const char* scalar) {
    nlohmann::json j = test::small_scene(nx, ny);
    const double quarter_height = 0.25 * ny * (0.1 / nx);  // the plate is 0.1 m long, rows dx apart
    j["outputs"]["mirror_pair"] = {{"a", {0.0, quarter_height}}, {"b", {0.0, -quarter_height}}};  // on any plate
    const Scene scene = test::load(j, {{"grid.frame", frame}, {"numerics.scalar", scalar},
                                       {"numerics.allow_unstable_time_step", "true"}})
                            .scene;
    return std::string(scalar) == "float"
               ? make_stencil_geometry<float>(make_grid<float>(scene.grid), scene.grid.horizon_factor, 8).steps_exact
               : make_stencil_geometry<double>(make_grid<double>(scene.grid), scene.grid.horizon_factor, 4).steps_exact;
  };
  for (const char* frame : {"symmetric", "biased"})
    for (const char* scalar : {"float", "double"}) {
      EXPECT_TRUE(exact(803, 322, frame, scalar)) << frame << " " << scalar;
      EXPECT_TRUE(exact(1603, 642, frame, scalar)) << frame << " " << scalar;
    }
  EXPECT_FALSE(exact(100000, 10, "biased", "float"));
}

TEST(StencilGeometry, ForwardSlotsAreTheSecondHalfOfTheSearchOrder) {
  const Scene scene = test::load(test::small_scene(41, 16)).scene;
  const StencilGeometry<double> g = make_stencil_geometry<double>(make_grid<double>(scene.grid), scene.grid.horizon_factor, 8);
  // m = 4.01: the 48 lattice offsets with di^2 + dj^2 <= 16.08 (m = 4.01, docs/problem.md), 24 per half.
  EXPECT_EQ(g.slots, 48);
  EXPECT_EQ(g.half, 24);
  for (const Offset& o : g.forward) EXPECT_TRUE(o.dj > 0 || (o.dj == 0 && o.di > 0)) << o.di << "," << o.dj;
  EXPECT_EQ(g.lead % 8, 0);
  EXPECT_GE(g.lead, g.radius);
}

}  // namespace
}  // namespace brittle
