// Energy accounting in hard cases (issue 5).
//
// Bounds. Without fracture, Velocity-Verlet's energy error is its truncation term, at most
// (h^2/8) max_t sum_i m_i |a_i|^2 (exact for a linear system, see
// tests/integrator/test_energy_conservation.cpp), plus round-off, which with independent
// signs grows like eps sqrt(N) times the energy scale (we allow 10x that).
// With fracture, each broken bond adds one error: Velocity-Verlet integrates the work of a
// force that vanishes between two evaluations as if it had acted for half of the step, so
// the energy the broken bonds are credited with, c s^2 |xi| / 2 at their last evaluation, is
// off by about (delta s / s) of it, delta s the stretch increment of that last step. A bond
// at a running crack tip takes many steps to reach s0 (the tip crosses one spacing in about
// dx / (v dt) ~ 16 steps at 1.2 km/s on the coarse grid), so delta s / s <= 0.1: the bound is
// (h^2/8) max sum m|a|^2 + 0.1 * (broken-bond energy) + round-off.
#include "scene/derived.hpp"
#include "stability/stability_support.hpp"
#include "support/test_support.hpp"

#include <gtest/gtest.h>
#include <omp.h>

#include <fstream>

namespace {

using namespace brittle;
using nlohmann::json;

json paper_scene(const std::string& name, const Overrides& overrides = {}) {
  std::ifstream in(std::string(BRITTLE_SOURCE_DIR) + "/studies/scenes/" + name + ".json");
  json s = json::parse(in);
  return test::load(s, overrides).resolved;
}

template <class S> class StabilityEnergy : public ::testing::Test {
 protected:
  void SetUp() override { omp_set_num_threads(2); }
  void TearDown() override { omp_set_num_threads(1); }
};
// float128 is software arithmetic (~100x slower than double): 10^4 medium-grid steps would
// take hours, so its energy conservation is tested on the small grid in tests/integrator.
using Scalars = ::testing::Types<float, double, long double>;
TYPED_TEST_SUITE(StabilityEnergy, Scalars);

TYPED_TEST(StabilityEnergy, ElasticMediumGridTenThousandSteps) {
  using S = TypeParam;
  const auto scene = test::load(paper_scene("fig4a", {{"fracture.model", "none"}, {"time.end", "2.5e-4"}}));
  Engine<S, PlainSum<S>> engine(scene.scene);
  const auto a = test::audit_energy(engine, 10000, 500, 0.0, 10.0);
  std::printf("%s medium elastic: |E - E0| / W = %.3e, bound %.3e\n", ScalarTraits<S>::name, a.worst_balance / a.scale,
              (a.worst_balance - a.worst_excess) / a.scale);
  EXPECT_TRUE(a.finite);
  EXPECT_LE(a.worst_excess, 0.0);
  EXPECT_GT(a.scale, 0.0);
}

TYPED_TEST(StabilityEnergy, FractureThroughBranching) {
  using S = TypeParam;
  // Coarse Fig. 4a: branches at ~25 us (tests/run/test_coarse_branching.cpp), to 46 us.
  const auto scene = test::load(paper_scene("fig4a", {{"grid.nx", "203"}, {"grid.ny", "82"}}));
  Engine<S, PlainSum<S>> engine(scene.scene);
  const auto a = test::audit_energy(engine, 1840, 20, 0.1, 10.0);
  std::printf("%s coarse fracture: |balance| / W = %.3e, broken / W = %.3e\n", ScalarTraits<S>::name,
              a.worst_balance / a.scale, a.final_broken / a.scale);
  EXPECT_TRUE(a.finite);
  EXPECT_LE(a.worst_excess, 0.0);
  EXPECT_GT(a.final_broken, 0.01 * a.scale) << "the crack should have taken a visible share of the energy";
}

TEST(StabilityExtremeLoading, SuccessiveBranchingAndFragmentsStayFiniteAndAccounted) {
  omp_set_num_threads(2);
  for (const char* sigma : {"3.2e7", "1e8"}) {
    // Medium grid, sudden traction, to 60 us: successive branching, fragments, nodes that
    // lose every bond.
    const auto scene = test::load(paper_scene("fig4a", {{"loading.traction", sigma}, {"time.end", "6e-5"}}));
    Engine<double, PlainSum<double>> engine(scene.scene);
    const auto a = test::audit_energy(engine, 2400, 40, 0.1, 10.0);
    std::vector<double> damage;
    engine.kernel().damage(damage);
    const auto isolated = std::count(damage.begin(), damage.end(), 1.0);
    std::printf("sigma %s: |balance| / W = %.3e, broken / W = %.3e, %ld nodes without bonds\n", sigma,
                a.worst_balance / a.scale, a.final_broken / a.scale, long(isolated));
    EXPECT_TRUE(a.finite) << sigma;
    EXPECT_LE(a.worst_excess, 0.0) << sigma;
    const auto& st = engine.state();
    for (std::int64_t n = 0; n < st.nodes(); ++n)
      ASSERT_TRUE(std::isfinite(st.ux[n]) && std::isfinite(st.uy[n]) && std::isfinite(st.vx[n]) && std::isfinite(st.vy[n]));
    if (std::string(sigma) == "1e8") {
      EXPECT_GT(isolated, 0) << "100 MPa should free some nodes entirely";
    }
  }
  omp_set_num_threads(1);
}

TEST(StabilityLongFloat, FloatToHundredMicrosecondsStaysFinite) {
  // Fig. 11's setting (14 MPa, constant s0, 100 us) in float and in double; the float run must
  // stay finite. How far it drifts from double is printed (and reported in the issue note):
  // the two agree closely until the crack starts, then round-off of order 1e-7 is amplified
  // by the crack's sensitivity.
  omp_set_num_threads(2);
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
  omp_set_num_threads(1);
}

}  // namespace
