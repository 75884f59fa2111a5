// Convention 3 (docs/authors-code-conventions.md): the authors' code's micromodulus 13.5 E / (pi delta^3) and its s0,
// against the energy density of a homogeneous strain: the continuum integral of eq. 7 and the
// engine's own lattice sum (the kernel's energy density at an interior node).
#include "model/conventions.hpp"
#include "io/state_hash.hpp"
#include "run/engine.hpp"
#include "support/test_support.hpp"

#include <gtest/gtest.h>

#include <cmath>

namespace {

using namespace brittle;

constexpr double kE = 65e9;      // Duran 50 (paper Sec. 1.2)
constexpr double kG0 = 204.0;    // J/m^2 (paper Sec. 1.2)
constexpr double kDelta = 1e-3;  // m, Fig. 4's delta ~ 1 mm
constexpr double kPi = 3.14159265358979323846;

TEST(Conventions, AuthorsMicromodulusIsThePlaneStrainFormAndKeepsG0) {
  const double c8 = micromodulus_of<double>(MicromodulusForm::Eq8, kE, kDelta);
  const double ca = micromodulus_of<double>(MicromodulusForm::Authors, kE, kDelta);
  // 6E / (pi delta^3 (1 + nu)(1 - 2 nu)) at nu = 1/3 is 13.5 E / (pi delta^3), 1.5 times eq. 8.
  EXPECT_NEAR(ca, 6 * kE / (kPi * std::pow(kDelta, 3) * (4.0 / 3) * (1.0 / 3)), 1e-14 * ca);
  EXPECT_NEAR(ca / c8, 1.5, 1e-15);
  // Both keep G0 = c s0^2 delta^4 / 4 (eq. 9), so s0 shrinks by sqrt(1.5).
  for (auto form : {MicromodulusForm::Eq8, MicromodulusForm::Authors}) {
    const double c = micromodulus_of<double>(form, kE, kDelta);
    const double s0 = critical_stretch_of<double>(form, kG0, kE, kDelta);
    EXPECT_NEAR(c * s0 * s0 * std::pow(kDelta, 4) / 4, kG0, 1e-12 * kG0);
  }
}

TEST(Conventions, EnergyOfAHomogeneousStrainImpliesOneAndAHalfE) {
  // Equibiaxial strain eps: every bond has s = eps, and eq. 7 over the continuum disk gives
  // W = (c eps^2 / 4) int_0^delta r 2 pi r dr = c pi delta^3 eps^2 / 6. With eq. 8 that is
  // E eps^2 / (1 - nu), nu = 1/3 (plane stress); with 13.5 it is 2.25 E eps^2: plane stress at
  // 1.5 E, or plane strain at E with nu = 1/3 (2 (lambda + mu) eps^2, lambda = 3E/4, mu = 3E/8).
  const double eps = 1e-3;
  for (auto [form, expected] : {std::pair{MicromodulusForm::Eq8, 1.5 * kE * eps * eps},
                                std::pair{MicromodulusForm::Authors, 2.25 * kE * eps * eps}}) {
    const double c = micromodulus_of<double>(form, kE, kDelta);
    EXPECT_NEAR(c * kPi * std::pow(kDelta, 3) * eps * eps / 6, expected, 1e-12 * expected);
  }
  const double lambda = 0.75 * kE, mu = 0.375 * kE;  // E nu / ((1+nu)(1-2nu)), E / (2(1+nu)) at nu = 1/3
  EXPECT_NEAR(2 * (lambda + mu) * eps * eps, 2.25 * kE * eps * eps, 1e-6);
}

// The engine's energy density at an interior node (32, 10) of 41 x 16 under u = eps x (equibiaxial).
double engine_energy_density(const Overrides& set, double eps) {
  const auto loaded = test::load(test::small_scene(41, 16), set);
  Engine<double, PlainSum<double>> engine(loaded.scene);
  State<double>& st = engine.mutable_state();
  const Grid<double>& g = engine.grid();
  for (std::int64_t n = 0; n < g.shape.nodes(); ++n) st.ux[n] = eps * g.x[n], st.uy[n] = eps * g.y[n];
  std::vector<Wide<double>> w;
  engine.kernel().energy_density(st.ux.data(), st.uy.data(), w);
  return double(w[g.shape.index(32, 10)]);  // complete family, no bond crosses the pre-crack (x <= 0)
}

TEST(Conventions, KernelEnergyDensityIsTheLatticeSumOfEitherMicromodulus) {
  const double eps = 1e-4;
  const auto scene = test::load(test::small_scene(41, 16)).scene;
  const double dx = scene.grid.length / scene.grid.nx, delta = scene.grid.horizon_factor * dx;
  // The lattice sum at a complete family, computed here from the stencil: (c eps^2 / 4) sum |xi| dx^2.
  double lattice = 0;
  for (const Offset& o : search_order_stencil(scene.grid.horizon_factor)) lattice += std::hypot(o.di, o.dj) * dx * dx * dx;
  for (auto [value, form] : {std::pair{"eq8", MicromodulusForm::Eq8}, std::pair{"authors", MicromodulusForm::Authors}}) {
    const double c = micromodulus_of<double>(form, kE, delta);
    const double expected = c * eps * eps * lattice / 4;
    for (const char* kernel : {"fast", "reference"}) {
      const double w = engine_energy_density({{"conventions.micromodulus", value}, {"numerics.kernel", kernel}}, eps);
      // The stretch eps is recovered from rounded lengths: relative error ~ 1e-16 / 1e-4 in s, doubled in s^2.
      EXPECT_NEAR(w, expected, 1e-10 * expected) << value << " " << kernel;
    }
  }
  // The lattice misses 4.5 % of the disk's r-weighted area at m = 4.01 (0.9552, the doc's table).
  EXPECT_NEAR(lattice / (2 * kPi * std::pow(delta, 3) / 3), 0.9552, 5e-5);
}

TEST(Conventions, FastAndReferenceKernelsAgreeBitwiseWithTheAuthorsMicromodulus) {
  // The fast kernel serves convention 3 (a constant); it must give the reference's bits.
  nlohmann::json j = test::small_scene(61, 24);
  j["fracture"]["model"] = "damage_dependent";
  std::string hashes[2];
  int k = 0;
  for (const char* kernel : {"fast", "reference"}) {
    const auto loaded = test::load(j, {{"conventions.micromodulus", "authors"}, {"numerics.kernel", kernel}});
    Engine<double, PlainSum<double>> engine(loaded.scene, 1);
    for (int step = 0; step < 600; ++step) engine.step();  // 15 us: the crack leaves the notch
    EXPECT_GT(engine.kernel().broken_bonds(), 100) << kernel;
    hashes[k++] = state_sha256(engine.state(), engine.kernel());
  }
  EXPECT_EQ(hashes[0], hashes[1]);
}

}  // namespace
