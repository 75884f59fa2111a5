// Energy accounting in hard cases.
//
// Bounds (stability_support.hpp states each term). Without fracture, Velocity-Verlet's energy
// error is its truncation term, C(0) + C(t) with C = (h^2/8) sum_i m_i |a_i|^2 (exact for a
// linear system, see tests/integrator/test_energy_conservation.cpp), a nonlinearity term of
// relative size sigma / E, plus round-off, which with independent signs grows like
// eps sqrt(steps) times the energy scale (we allow 10x that).
// With fracture, each broken bond adds one error: Velocity-Verlet integrates the work of a
// force that vanishes between two evaluations as if it had acted for half of the step, so
// the energy the broken bonds are credited with, c s^2 |xi| / 2 at their last evaluation, is
// off by about (delta s / s) of it, delta s the stretch increment of that last step. A bond
// at a running crack tip takes many steps to reach s0 (the tip crosses one spacing in about
// dx / (v dt) ~ 16 steps at 1.2 km/s on the coarse grid), so delta s / s <= 0.1: the bound
// gains 0.1 * (broken-bond energy). Under a sudden extreme load the edge rows tear within a few
// steps and the factor is larger (sudden_tearing_factor below).
#include "scene/derived.hpp"
#include "stability/stability_support.hpp"
#include "support/test_support.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <type_traits>

namespace {

using namespace brittle;
using nlohmann::json;

json paper_scene(const std::string& name, const Overrides& overrides = {}) {
  return test::load(test::read_json(std::string(BRITTLE_SOURCE_DIR) + "/studies/scenes/" + name + ".json"), overrides)
      .resolved;
}

// One OpenMP thread each (the ctest default): ctest runs two tests at once on two cores.
template <class S> class StabilityEnergy : public ::testing::Test {};
// float128 is software arithmetic (~1 us per bond update): 10^4 medium-grid steps would
// take hours, so its energy conservation is tested on the small grid in tests/integrator.
using Scalars = ::testing::Types<float, double, long double>;
TYPED_TEST_SUITE(StabilityEnergy, Scalars);

// The elastic run of each type: the medium grid (404 x 162, 3.08 M bond entries) for 10^4
// steps. long double is x87 arithmetic, one node at a time (~20 ns per bond update here, 40x
// double): 10^4 medium-grid steps alone would take 10 minutes, the whole suite's budget, so
// its run is the coarse grid (203 x 82) for 2500 steps, the same bound and the same physics.
template <class S> Overrides elastic_run() {
  if constexpr (std::is_same_v<S, long double>) return {{"grid.nx", "203"}, {"grid.ny", "82"}};
  return {};
}
template <class S> int elastic_steps() { return std::is_same_v<S, long double> ? 2500 : 10000; }

TYPED_TEST(StabilityEnergy, ElasticEnergyIsConservedToTheVerletBound) {
  using S = TypeParam;
  Overrides set = elastic_run<S>();
  set.push_back({"fracture.model", "none"});
  set.push_back({"time.end", "2.5e-4"});
  const auto scene = test::load(paper_scene("fig4a", set));
  Engine<S, PlainSum<S>> engine(scene.scene);
  const auto a = test::audit_energy(engine, elastic_steps<S>(), 500, 0.0, 10.0);
  std::printf("%s elastic, %d x %d, %d steps: |E - E0| / W = %.3e, bound %.3e, shadow drift / W = %.3e\n",
              scalar_name<S>(), scene.scene.grid.nx, scene.scene.grid.ny, elastic_steps<S>(),
              a.worst_balance / a.scale, (a.worst_balance - a.worst_excess) / a.scale, a.worst_shadow_drift / a.scale);
  EXPECT_TRUE(a.finite);
  EXPECT_LE(a.worst_excess, 0.0);
  EXPECT_LE(a.worst_shadow_excess, 0.0);
  EXPECT_GT(a.scale, 0.0);
}

TYPED_TEST(StabilityEnergy, FractureThroughBranching) {
  using S = TypeParam;
  // Coarse Fig. 4a: branches at ~25 us (tests/run/test_coarse_branching.cpp), to 46 us.
  const auto scene = test::load(paper_scene("fig4a", {{"grid.nx", "203"}, {"grid.ny", "82"}}));
  Engine<S, PlainSum<S>> engine(scene.scene);
  const auto a = test::audit_energy(engine, 1840, 20, 0.1, 10.0);
  std::printf("%s coarse fracture: |balance| / W = %.3e, broken / W = %.3e\n", scalar_name<S>(),
              a.worst_balance / a.scale, a.final_broken / a.scale);
  EXPECT_TRUE(a.finite);
  EXPECT_LE(a.worst_excess, 0.0);
  EXPECT_GT(a.final_broken, 0.01 * a.scale) << "the crack should have taken a visible share of the energy";
}

// The bond-removal factor of the energy bound under a sudden traction (see the top of the file:
// the error of a broken bond is about delta s / s of its energy, delta s its last stretch
// increment). The loaded row starts from rest under the body force b = sigma / dx, so at most
// it accelerates freely at a = b / rho and a bond of length dx to the row below stretches like
// s(k) = a (k dt)^2 / (2 dx): it reaches s0 at step k* = sqrt(2 s0 dx rho / (b dt^2)), and
// its last increment is delta s / s = 1 - ((k* - 1) / k*)^2 < 2 / k*. The other bonds resist,
// which only slows the row down (larger k*, smaller delta s / s). The crack-tip value 0.1 is the
// floor: at 32 MPa 2 / k* = 0.37, at 100 MPa 0.66 (the edge rows tear off within 3 steps).
double sudden_tearing_factor(const LoadedScene& scene) {
  const Derived d = derive(scene.scene);
  const double dt = scene.scene.numerics.time_step;
  const double k_star = std::sqrt(2 * d.critical_stretch * d.dx * scene.scene.material.density / (d.body_force * dt * dt));
  return std::max(0.1, 2 / k_star);
}

TEST(StabilityExtremeLoading, SuccessiveBranchingAndFragmentsStayFiniteAndAccounted) {
  for (const char* sigma : {"3.2e7", "1e8"}) {
    // Medium grid, sudden traction, to 60 us: successive branching, fragments, nodes that
    // lose every bond.
    const auto scene = test::load(paper_scene("fig4a", {{"loading.traction", sigma}, {"time.end", "6e-5"}}));
    Engine<double, PlainSum<double>> engine(scene.scene);
    const double kappa = sudden_tearing_factor(scene);
    const auto a = test::audit_energy(engine, 2400, 40, kappa, 10.0);
    std::vector<double> damage;
    engine.kernel().damage(damage);
    const auto isolated = std::count(damage.begin(), damage.end(), 1.0);
    std::printf("sigma %s: |balance| / W = %.3e, broken / W = %.3e, bond-removal factor %.3f, %ld nodes without bonds\n",
                sigma, a.worst_balance / a.scale, a.final_broken / a.scale, kappa, long(isolated));
    EXPECT_TRUE(a.finite) << sigma;
    EXPECT_LE(a.worst_excess, 0.0) << sigma;
    const auto& st = engine.state();
    for (std::int64_t n = 0; n < st.nodes(); ++n)
      ASSERT_TRUE(std::isfinite(st.ux[n]) && std::isfinite(st.uy[n]) && std::isfinite(st.vx[n]) && std::isfinite(st.vy[n]));
    if (std::string(sigma) == "3.2e7") {
      EXPECT_GT(isolated, 0) << "32 MPa fragments the plate: some nodes lose every bond";
    } else {
      // 100 MPa tears the loaded rows off whole within the first steps (they keep their bonds
      // to each other, so no node is isolated): the top row is a free fragment flying away,
      // farther than the plate is wide (0.04 m) after 60 us.
      const std::int64_t top = st.nodes() - 1;
      EXPECT_GT(double(st.uy[top]), 0.04) << "the loaded row should have torn off";
    }
  }
}

TEST(StabilityLongFloat, FloatToHundredMicrosecondsStaysFinite) {
  // Fig. 11's setting (14 MPa, constant s0, 100 us) in float and in double; the float run must
  // stay finite. How far it drifts from double is printed (and reported in the issue note):
  // the two agree closely until the crack starts, then round-off of order 1e-7 is amplified
  // by the crack's sensitivity.
  const auto scene = test::load(paper_scene("fig11"));
  Engine<float, PlainSum<float>> single(scene.scene);
  Engine<double, PlainSum<double>> reference(scene.scene);
  const int steps = 4000;
  for (int k = 1; k <= steps; ++k) {
    single.step();
    reference.step();
    if (k == 200 || k == 1000 || k == 2000 || k == steps) {
      double diff = 0, norm = 0;
      for (std::int64_t n = 0; n < single.state().nodes(); ++n) {
        const double dx = double(single.state().ux[n]) - reference.state().ux[n];
        const double dy = double(single.state().uy[n]) - reference.state().uy[n];
        diff += dx * dx + dy * dy;
        norm += reference.state().ux[n] * reference.state().ux[n] + reference.state().uy[n] * reference.state().uy[n];
      }
      std::printf("float vs double at %5.1f us: relative L2 displacement difference %.3e\n", k * 25e-3,
                  std::sqrt(diff / norm));
      if (k == 200) {
        EXPECT_LT(std::sqrt(diff / norm), 1e-4) << "before any crack, float should track double closely";
      }
    }
  }
  const auto& st = single.state();
  for (std::int64_t n = 0; n < st.nodes(); ++n)
    ASSERT_TRUE(std::isfinite(st.ux[n]) && std::isfinite(st.uy[n]) && std::isfinite(st.vx[n]) && std::isfinite(st.vy[n]));
}

}  // namespace
