// The fast kernel must give the reference kernel's bits: state, accelerations, bond
// state, damage, broken-bond count and energy, and energy density, for every scalar type,
// family order, accumulator, frame, fracture model and break convention; and the same bits
// for any thread count.
#include "discretization/family.hpp"
#include "discretization/stencil.hpp"
#include "kernel/fast_kernel.hpp"
#include "kernel/reference_kernel.hpp"
#include "run/engine.hpp"
#include "support/test_support.hpp"

#include <gtest/gtest.h>
#include <omp.h>

#include <algorithm>
#include <cmath>
#include <sstream>
#include <string>
#include <tuple>
#include <vector>

namespace brittle {
namespace {

// Everything a kernel can be asked about after a run, as bytes (value bytes only, no padding).
struct Outcome {
  std::vector<std::uint8_t> u, v, a, bonds, damage, energy_density, broken_energy;
  std::int64_t entries = 0, broken = 0;
};

template <class Values> void append_all(std::vector<std::uint8_t>& out, const Values& values) {
  for (const auto& x : values) append_value_bytes(out, x);
}

template <class S, class Acc> Outcome outcome_of(Engine<S, Acc>& engine) {
  Outcome o;
  const State<S>& st = engine.state();
  append_all(o.u, st.ux), append_all(o.u, st.uy);
  append_all(o.v, st.vx), append_all(o.v, st.vy);
  append_all(o.a, st.ax), append_all(o.a, st.ay);
  engine.kernel().append_bond_state(o.bonds);
  std::vector<S> damage;
  engine.kernel().damage(damage);
  append_all(o.damage, damage);
  std::vector<Wide<S>> density;
  engine.kernel().energy_density(st.ux.data(), st.uy.data(), density);
  append_all(o.energy_density, density);
  append_value_bytes(o.broken_energy, engine.kernel().broken_bond_energy());
  o.entries = engine.kernel().bond_entries();
  o.broken = engine.kernel().broken_bonds();
  return o;
}

// `before_last_step` may change the state (the test that shows the comparison can fail).
template <class S, class Acc>
Outcome run_engine(const Scene& scene, int steps, void (*before_last_step)(State<S>&) = nullptr) {
  Engine<S, Acc> engine(scene);
  for (int k = 0; k < steps; ++k) {
    if (k + 1 == steps && before_last_step) before_last_step(engine.mutable_state());
    engine.step();
  }
  return outcome_of(engine);
}

// Index of the first differing byte, or -1.
std::int64_t first_difference(const std::vector<std::uint8_t>& a, const std::vector<std::uint8_t>& b) {
  if (a.size() != b.size()) return std::int64_t(std::min(a.size(), b.size()));
  for (size_t k = 0; k < a.size(); ++k)
    if (a[k] != b[k]) return std::int64_t(k);
  return -1;
}

void expect_same_bits(const Outcome& fast, const Outcome& reference, const std::string& what) {
  EXPECT_EQ(fast.entries, reference.entries) << what;
  EXPECT_EQ(fast.broken, reference.broken) << what;
  const std::pair<const char*, std::pair<const std::vector<std::uint8_t>*, const std::vector<std::uint8_t>*>> fields[] = {
      {"displacement", {&fast.u, &reference.u}},          {"velocity", {&fast.v, &reference.v}},
      {"acceleration", {&fast.a, &reference.a}},          {"bond state", {&fast.bonds, &reference.bonds}},
      {"damage", {&fast.damage, &reference.damage}},      {"energy density", {&fast.energy_density, &reference.energy_density}},
      {"broken-bond energy", {&fast.broken_energy, &reference.broken_energy}}};
  for (const auto& [name, pair] : fields)
    EXPECT_EQ(first_difference(*pair.first, *pair.second), -1) << name << " differs (first byte shown), " << what;
}

// A fracture run per scalar type that breaks many bonds in few steps, and in which the
// damage-dependent s_crit changes the outcome (its state differs from the constant model's).
// The time step is the benchmark's 25 ns (schema default). The reference kernel dominates the
// cost of these tests; the brief's larger 101x40 run is checked once, below.
struct RunSize {
  int nx, ny;
  double traction;  // Pa
  int steps;
  double alpha, beta;  // eq. 11's parameters (the paper's 0.2, 0.2 unless said otherwise)
};
RunSize run_size(ScalarKind scalar) {
  switch (scalar) {
    // 61x24 at the benchmark's 12 MPa for 15 us: the crack leaves the notch, about 470 breaks;
    // 61 columns are 8 double packs (last one partial) and 4 float packs (last one partial).
    case ScalarKind::Float:
    case ScalarKind::Double: return {61, 24, 12e6, 600, 0.2, 0.2};
    // x87 arithmetic is several times slower: the test-support grid 41x16 for 10 us, about 1100 breaks.
    case ScalarKind::LongDouble: return {41, 16, 12e6, 400, 0.2, 0.2};
    // binary128 is software, ~100x slower than double: 41x16 at 60 MPa, so that about 570 bonds
    // break within 40 steps (1 us). Breaks come too fast there for the paper's alpha = 0.2 to
    // matter, so alpha = 0, beta = 1: any damage raises s_crit (the final state then differs
    // from the constant model's).
    // Double-double is software too (its reference kernel ~60x double): the same run.
    case ScalarKind::Float128:
    case ScalarKind::DoubleDouble: return {41, 16, 60e6, 40, 0.0, 1.0};
  }
  return {};
}

// Stochastic rounding (one lane per kernel, ~100x the fast kernel's double): double-double's run.
template <class S> RunSize run_size_of() {
  return is_stochastic<S> ? RunSize{41, 16, 60e6, 40, 0.0, 1.0} : run_size(ScalarTraits<S>::kind);
}

// `size`: run_size(scalar) unless given.
nlohmann::json scene_json(ScalarKind scalar, AccumulatorKind acc, FractureModel model, RunSize size = {}) {
  if (size.nx == 0) size = run_size(scalar);
  nlohmann::json j = test::small_scene(size.nx, size.ny, "fast-vs-reference");
  j["loading"]["traction"] = size.traction;
  j["time"]["end"] = 1e-6;  // unused: the test steps the engine itself
  j["numerics"]["scalar"] = scalar_name(scalar);
  j["numerics"]["accumulator"] = accumulator_name(acc);
  j["fracture"]["model"] = fracture_model_name(model);
  j["fracture"]["alpha"] = size.alpha;
  j["fracture"]["beta"] = size.beta;
  return j;
}

template <class S, class Acc> void compare_all_configurations(FractureModel model, StretchForm form = StretchForm::Difference) {
  const ScalarKind scalar = ScalarTraits<S>::kind;
  const RunSize size = run_size_of<S>();
  nlohmann::json base = scene_json(scalar, Acc::kind, model, size);
  if (is_stochastic<S>) base["numerics"]["rounding"] = "stochastic";
  const std::vector<bool> conventions = model == FractureModel::None ? std::vector<bool>{false} : std::vector<bool>{false, true};
  for (const char* order : {"search", "mirrored"})
    for (const char* frame : {"symmetric", "biased"})
      for (bool break_first : conventions) {
        Overrides set = {{"numerics.order", order},
                         {"grid.frame", frame},
                         {"fracture.break_before_force", break_first ? "true" : "false"}};
        if (form == StretchForm::Stable) set.push_back({"numerics.stretch", "stable"});
        std::ostringstream what;
        what << (is_stochastic<S> ? "stochastic " : "") << scalar_name<S>() << " " << accumulator_name(Acc::kind) << " " << fracture_model_name(model)
             << " stretch=" << stretch_form_name(form) << " order=" << order
             << " frame=" << frame << " break_before_force=" << break_first;
        // One thread: ctest runs two tests at once on this 2-core machine, and more threads than
        // cores make every OpenMP barrier wait for a time slice. Threads are tested below.
        omp_set_num_threads(1);
        set.push_back({"numerics.kernel", "reference"});
        const Outcome reference = run_engine<S, Acc>(test::load(base, set).scene, size.steps);
        set.back().second = "fast";
        const Outcome fast = run_engine<S, Acc>(test::load(base, set).scene, size.steps);
        expect_same_bits(fast, reference, what.str());
        // The comparison means something only if bonds broke: each run above was sized so that
        // hundreds do (see run_size); 50 is a floor well below that.
        if (model != FractureModel::None) {
          EXPECT_GT(reference.broken, 50) << what.str();
        }
      }
}

using Case = std::tuple<ScalarKind, AccumulatorKind, FractureModel>;
class FastKernelMatchesReference : public ::testing::TestWithParam<Case> {};

TEST_P(FastKernelMatchesReference, InEveryOrderFrameAndBreakConvention) {
  const auto [scalar, acc, model] = GetParam();
  auto dispatch = [&](auto tag) {
    using S = decltype(tag);
    if (acc == AccumulatorKind::Plain) compare_all_configurations<S, PlainSum<S>>(model);
    else compare_all_configurations<S, KahanSum<S>>(model);
  };
  switch (scalar) {
    case ScalarKind::Float: dispatch(float{}); break;
    case ScalarKind::Double: dispatch(double{}); break;
    case ScalarKind::LongDouble: dispatch(static_cast<long double>(0)); break;
    case ScalarKind::Float128: dispatch(float128{}); break;
    case ScalarKind::DoubleDouble: dispatch(DoubleDouble{}); break;
  }
}

std::string case_name(const ::testing::TestParamInfo<Case>& info) {
  const auto [scalar, acc, model] = info.param;
  std::string s = std::string(scalar_name(scalar)) + "_" + accumulator_name(acc) + "_" + fracture_model_name(model);
  for (char& c : s)
    if (c == ' ' || c == '-') c = '_';
  return s;
}

INSTANTIATE_TEST_SUITE_P(AllCombinations, FastKernelMatchesReference,
                         ::testing::Combine(::testing::Values(ScalarKind::Float, ScalarKind::Double, ScalarKind::LongDouble,
                                                              ScalarKind::Float128, ScalarKind::DoubleDouble),
                                            ::testing::Values(AccumulatorKind::Plain, AccumulatorKind::Kahan),
                                            ::testing::Values(FractureModel::None, FractureModel::Constant,
                                                              FractureModel::DamageDependent)),
                         case_name);

// Stochastic rounding (core/stochastic_rounding.hpp) is defined on the reference kernel; the
// fast kernel draws the same for every operation (a bond's site is named by its two ends, each
// draw by the operation and its operands), so it gives the same bits (both stretch forms in double).
using StochasticCase = std::tuple<ScalarKind, AccumulatorKind, FractureModel>;
class StochasticRoundingMatchesReference : public ::testing::TestWithParam<StochasticCase> {};

TEST_P(StochasticRoundingMatchesReference, InEveryOrderFrameAndBreakConvention) {
  const auto [scalar, acc, model] = GetParam();
  auto dispatch = [&](auto tag) {
    using S = Stochastic<decltype(tag)>;
    if (acc == AccumulatorKind::Plain) {
      compare_all_configurations<S, PlainSum<S>>(model);
      if (scalar == ScalarKind::Double) compare_all_configurations<S, PlainSum<S>>(model, StretchForm::Stable);
    } else {
      compare_all_configurations<S, KahanSum<S>>(model);
    }
  };
  if (scalar == ScalarKind::Float) dispatch(float{});
  else dispatch(double{});
}

INSTANTIATE_TEST_SUITE_P(FloatAndDouble, StochasticRoundingMatchesReference,
                         ::testing::Combine(::testing::Values(ScalarKind::Float, ScalarKind::Double),
                                            ::testing::Values(AccumulatorKind::Plain, AccumulatorKind::Kahan),
                                            ::testing::Values(FractureModel::Constant, FractureModel::DamageDependent)),
                         case_name);

// The stable stretch (numerics.stretch, model/bond_law.hpp) on the same runs: its own
// arithmetic, one division per bond and a division-free break test, in both kernels. Plain
// sums only: the accumulator does not touch the stretch.
using StableCase = std::tuple<ScalarKind, FractureModel>;
class StableStretchMatchesReference : public ::testing::TestWithParam<StableCase> {};

TEST_P(StableStretchMatchesReference, InEveryOrderFrameAndBreakConvention) {
  const auto [scalar, model] = GetParam();
  switch (scalar) {
    case ScalarKind::Float: compare_all_configurations<float, PlainSum<float>>(model, StretchForm::Stable); break;
    case ScalarKind::Double: compare_all_configurations<double, PlainSum<double>>(model, StretchForm::Stable); break;
    case ScalarKind::LongDouble:
      compare_all_configurations<long double, PlainSum<long double>>(model, StretchForm::Stable);
      break;
    case ScalarKind::Float128: compare_all_configurations<float128, PlainSum<float128>>(model, StretchForm::Stable); break;
    case ScalarKind::DoubleDouble:
      compare_all_configurations<DoubleDouble, PlainSum<DoubleDouble>>(model, StretchForm::Stable);
      break;
  }
}

INSTANTIATE_TEST_SUITE_P(AllScalars, StableStretchMatchesReference,
                         ::testing::Combine(::testing::Values(ScalarKind::Float, ScalarKind::Double, ScalarKind::LongDouble,
                                                              ScalarKind::Float128, ScalarKind::DoubleDouble),
                                            ::testing::Values(FractureModel::None, FractureModel::Constant,
                                                              FractureModel::DamageDependent)),
                         [](const ::testing::TestParamInfo<StableCase>& info) {
                           std::string s = std::string(scalar_name(std::get<0>(info.param))) + "_" +
                                           fracture_model_name(std::get<1>(info.param));
                           for (char& c : s)
                             if (c == ' ' || c == '-') c = '_';
                           return s;
                         });

// The key reaches the arithmetic: the stable form gives other bits than the difference form on
// the run above, and the same motion to within the difference form's cancellation error (per
// bond about eps / |s| ~ 1e-16 / 1e-6 = 1e-10 relative in double before any bond breaks, so an
// elastic run's displacements agree far better than the 1e-6 asked here).
TEST(FastKernel, StableStretchChangesOnlyTheRounding) {
  nlohmann::json base = scene_json(ScalarKind::Double, AccumulatorKind::Plain, FractureModel::None);
  constexpr int steps = 200;  // 5 us: the stress wave has crossed the plate's height
  omp_set_num_threads(1);
  Engine<double, PlainSum<double>> difference(test::load(base, {{"numerics.kernel", "fast"}}).scene);
  Engine<double, PlainSum<double>> stable(test::load(base, {{"numerics.kernel", "fast"}, {"numerics.stretch", "stable"}}).scene);
  for (int k = 0; k < steps; ++k) difference.step(), stable.step();
  double largest = 0, largest_change = 0;
  bool same_bits = true;
  for (std::int64_t n = 0; n < difference.state().uy.size(); ++n) {
    largest = std::max(largest, std::abs(difference.state().uy[n]));
    largest_change = std::max(largest_change, std::abs(difference.state().uy[n] - stable.state().uy[n]));
    same_bits = same_bits && difference.state().uy[n] == stable.state().uy[n];
  }
  EXPECT_FALSE(same_bits);
  EXPECT_GT(largest, 0.0);
  EXPECT_LT(largest_change, 1e-6 * largest);
  std::printf("stable vs difference after %d steps: max |delta u_y| / max |u_y| = %.3g\n", steps, largest_change / largest);
}

// The brief's small run through the branching stage: 101x40 at 12 MPa for 25 us (about 1650
// bonds break), in Fig. 4a's configuration (double, plain, search order, symmetric frame,
// constant s0, the bond still pulls when it breaks).
TEST(FastKernel, MatchesReferenceOnTheBranchingStageRun) {
  nlohmann::json base = test::small_scene(101, 40, "branching-stage");
  base["time"]["end"] = 1e-6;  // unused: the test steps the engine itself
  constexpr int steps = 1000;  // 25 us at 25 ns
  omp_set_num_threads(1);
  const Outcome reference = run_engine<double, PlainSum<double>>(test::load(base, {{"numerics.kernel", "reference"}}).scene, steps);
  omp_set_num_threads(2);
  const Outcome fast = run_engine<double, PlainSum<double>>(test::load(base, {{"numerics.kernel", "fast"}}).scene, steps);
  expect_same_bits(fast, reference, "101x40, 25 us");
  EXPECT_GT(reference.broken, 1000);  // about 1650 (see above)
}

// Kahan's result hardly depends on the order of its terms: the compensation makes the sum
// nearly exact, so two orders give the same bits except when the exact sum lies within a hair
// of a rounding boundary. The comparisons above therefore cannot see a term added out of order
// on the fast kernel's Kahan path (which once added the bonds' terms two bonds behind their
// evaluations): swapping its last two terms passed all of them. Here a plain sum declares
// itself Kahan, so the fast kernel takes its Kahan path (and its one-lane sum, long double's)
// while the result depends on every term's place. The displacements are a cracked state of
// the long double run of run_size (about 1100 breaks in 400 steps), so bonds also break in
// this evaluation.
template <class S> struct PlainSumOnKahanPath : PlainSum<S> {
  static constexpr AccumulatorKind kind = AccumulatorKind::Kahan;
  static constexpr const char* name = "plain sum on the Kahan path";
};
TEST(FastKernel, KahanPathAddsTheTermsInFamilyOrder) {
  using S = long double;
  using Acc = PlainSumOnKahanPath<S>;
  omp_set_num_threads(1);  // see compare_all_configurations
  const RunSize size = run_size(ScalarKind::LongDouble);
  for (const char* order : {"search", "mirrored"}) {
    const Scene scene = test::load(scene_json(ScalarKind::LongDouble, AccumulatorKind::Plain, FractureModel::Constant),
                                   {{"numerics.order", order}, {"numerics.kernel", "fast"}})
                            .scene;
    Engine<S, PlainSum<S>> engine(scene);
    for (int k = 0; k < size.steps; ++k) engine.step();
    const State<S>& st = engine.state();
    const Grid<S> grid = make_grid<S>(scene.grid);
    const LawConstants<S> law = law_constants<S>(scene, grid);
    FastKernel<S, Acc> fast(kernel_setup(scene), grid, law);
    ReferenceKernel<S, Acc> reference(make_family<S>(grid, scene.grid.horizon_factor,
        scene.numerics.order, scene.precrack.enabled), law);
    const std::size_t n = st.ux.size();
    const std::vector<S> by(n, S(0));
    std::vector<S> ax_fast(n), ay_fast(n), ax_reference(n), ay_reference(n);
    fast.accelerations(st.ux.data(), st.uy.data(), by.data(), ax_fast.data(), ay_fast.data());
    reference.accelerations(st.ux.data(), st.uy.data(), by.data(), ax_reference.data(), ay_reference.data());
    std::vector<std::uint8_t> a_fast, a_reference;
    append_all(a_fast, ax_fast), append_all(a_fast, ay_fast);
    append_all(a_reference, ax_reference), append_all(a_reference, ay_reference);
    EXPECT_EQ(first_difference(a_fast, a_reference), -1) << order;
    EXPECT_GT(reference.broken_bonds(), 0) << order;  // the evaluation broke bonds, at both kinds of end
    EXPECT_EQ(fast.broken_bonds(), reference.broken_bonds()) << order;
  }
}

// Larger horizons: m = 6.01 has 112 lattice offsets (56 forward slots, two 32-bit words of bond
// bits per node and end) and m = 8 (the schema's maximum) 196 (98 slots, four words); lanes at
// the row ends reach 6 and 8 columns out. A 51x20 grid (the schema wants ny >= 2 floor(m) + 2 =
// 18) at 12 MPa for 10 us (400 steps), double and float (two lane widths), both orders.
TEST(FastKernel, MatchesReferenceAtLargerHorizons) {
  omp_set_num_threads(1);  // see compare_all_configurations
  for (const char* m : {"6.01", "8"})
    for (const char* order : {"search", "mirrored"}) {
      nlohmann::json base = test::small_scene(51, 20, "larger-horizon");
      base["time"]["end"] = 1e-6;  // unused: the test steps the engine itself
      const Overrides set = {{"grid.horizon_factor", m}, {"numerics.order", order}, {"fracture.break_before_force", "true"}};
      auto with_kernel = [&](const char* kernel) {
        Overrides o = set;
        o.push_back({"numerics.kernel", kernel});
        return test::load(base, o).scene;
      };
      const std::string what = std::string("m = ") + m + " " + order;
      const Outcome ref_d = run_engine<double, KahanSum<double>>(with_kernel("reference"), 400);
      expect_same_bits(run_engine<double, KahanSum<double>>(with_kernel("fast"), 400), ref_d, what + " double");
      EXPECT_GT(ref_d.broken, 50) << what;  // see compare_all_configurations
      const Outcome ref_f = run_engine<float, PlainSum<float>>(with_kernel("reference"), 400);
      expect_same_bits(run_engine<float, PlainSum<float>>(with_kernel("fast"), 400), ref_f, what + " float");
    }
}

// Thread counts change only which rows a thread owns and which bonds are evaluated from both
// ends (the crossing bonds at band edges); the bits must not change. With 2 threads the band
// edge of the 24- and 16-row grids lies on the crack line, so crossing bonds break too. Each
// lane width (16 floats, 8 doubles, 1 long double) with several effects and both orders, and
// 3 threads once (3 divides neither 24 nor 16 evenly).
template <class S, class Acc> void compare_thread_counts(FractureModel model, const char* order, bool break_first,
                                                         std::vector<int> thread_counts) {
  const ScalarKind scalar = ScalarTraits<S>::kind;
  const nlohmann::json base = scene_json(scalar, Acc::kind, model);
  const Scene scene = test::load(base, {{"numerics.kernel", "fast"},
                                        {"numerics.order", order},
                                        {"fracture.break_before_force", break_first ? "true" : "false"}})
                          .scene;
  std::ostringstream what;
  what << scalar_name<S>() << " " << accumulator_name(Acc::kind) << " " << fracture_model_name(model) << " " << order;
  omp_set_num_threads(1);
  const Outcome one = run_engine<S, Acc>(scene, run_size(scalar).steps);
  if (model != FractureModel::None) {
    EXPECT_GT(one.broken, 50) << what.str();  // see compare_all_configurations
  }
  for (int threads : thread_counts) {
    omp_set_num_threads(threads);
    expect_same_bits(run_engine<S, Acc>(scene, run_size(scalar).steps), one, what.str() + ", threads " + std::to_string(threads));
  }
  omp_set_num_threads(1);
}

TEST(FastKernel, SameBitsForAnyThreadCount) {
  compare_thread_counts<double, PlainSum<double>>(FractureModel::Constant, "search", false, {2, 3});
  compare_thread_counts<double, KahanSum<double>>(FractureModel::DamageDependent, "mirrored", true, {2});
  compare_thread_counts<double, PlainSum<double>>(FractureModel::None, "mirrored", false, {2});
  compare_thread_counts<float, KahanSum<float>>(FractureModel::Constant, "mirrored", false, {2});
  compare_thread_counts<long double, PlainSum<long double>>(FractureModel::DamageDependent, "search", false, {2});
}

// The thread count is passed down (Engine(scene, threads) -> KernelSetup::threads), not set
// process-wide: an engine on 2 threads, with OpenMP's default at 1, fits its kernel's bands to 2
// threads, gives the one-thread bits, and leaves OpenMP's default as it was.
TEST(FastKernel, UsesTheThreadsItIsGiven) {
  using S = double;
  using Acc = PlainSum<double>;
  const Scene scene =
      test::load(scene_json(ScalarKind::Double, AccumulatorKind::Plain, FractureModel::Constant), {{"numerics.kernel", "fast"}})
          .scene;
  omp_set_num_threads(1);
  const int steps = run_size(ScalarKind::Double).steps;
  const Outcome one = run_engine<S, Acc>(scene, steps);
  Engine<S, Acc> engine(scene, 2);
  for (int k = 0; k < steps; ++k) engine.step();
  EXPECT_EQ(omp_get_max_threads(), 1);
  auto* kernel = dynamic_cast<FastKernel<S, Acc>*>(&engine.kernel());
  ASSERT_NE(kernel, nullptr);
  EXPECT_EQ(kernel->schedule().band_starts().size(), 3u);  // 0, the second band's first row, ny
  expect_same_bits(outcome_of(engine), one, "engine on 2 threads");
}

// The bands follow the threads' speeds during a run (Schedule::rebalance). Bands moved to
// random rows before every step, thin ones (one row, fewer than the stencil radius) included,
// give the bits of the one-thread run.
template <class S, class Acc> void compare_moving_bands(FractureModel model, int threads) {
  const Scene scene = test::load(scene_json(ScalarTraits<S>::kind, Acc::kind, model), {{"numerics.kernel", "fast"}}).scene;
  omp_set_num_threads(1);
  const Outcome one = run_engine<S, Acc>(scene, run_size(ScalarTraits<S>::kind).steps);
  omp_set_num_threads(threads);
  Engine<S, Acc> engine(scene);
  auto* kernel = dynamic_cast<FastKernel<S, Acc>*>(&engine.kernel());
  ASSERT_NE(kernel, nullptr);
  const int ny = engine.grid().shape.ny;
  std::uint32_t seed = 12345;  // a fixed sequence of splits (linear congruential)
  auto next_row = [&] { return int((seed = seed * 1664525u + 1013904223u) >> 8) % (ny - 1) + 1; };
  const int steps = run_size(ScalarTraits<S>::kind).steps;
  for (int k = 0; k < steps; ++k) {
    std::vector<int> starts{0};
    for (int t = 1; t < threads; ++t) starts.push_back(next_row());
    std::sort(starts.begin(), starts.end());
    starts.push_back(ny);
    kernel->schedule().set_band_starts(starts);
    engine.step();
    ASSERT_EQ(kernel->schedule().band_starts(), starts) << "step " << k << ": the evaluation used other bands";
  }
  const Outcome moved = outcome_of(engine);
  EXPECT_GT(one.broken, 50);
  expect_same_bits(moved, one, std::string(scalar_name<S>()) + ", bands moved every step, threads " + std::to_string(threads));
  omp_set_num_threads(1);
}

TEST(FastKernel, SameBitsWhenTheBandsMoveEveryStep) {
  compare_moving_bands<double, PlainSum<double>>(FractureModel::Constant, 2);
  compare_moving_bands<double, KahanSum<double>>(FractureModel::DamageDependent, 3);
  compare_moving_bands<float, PlainSum<float>>(FractureModel::Constant, 2);
}

// Column tiles (Schedule::tile_blocks): wide grids sweep their rows once per tile, and a
// tile's first and last packs evaluate the bonds whose owners lie in the next tile. Tiles of
// 1, 2 and 3 packs on the 61-wide grid (8 double packs, 4 float packs: one-pack tiles, first and
// last packs, a short last tile) give the reference's bits, for both orders and break
// conventions, with 1 and 2 threads (band edges and tile edges together).
template <class S, class Acc> void compare_column_tiles(FractureModel model) {
  const ScalarKind scalar = ScalarTraits<S>::kind;
  const nlohmann::json base = scene_json(scalar, Acc::kind, model);
  const int steps = run_size(scalar).steps;
  for (const char* order : {"search", "mirrored"})
    for (bool break_first : {false, true}) {
      const Overrides set = {{"numerics.order", order}, {"fracture.break_before_force", break_first ? "true" : "false"}};
      Overrides reference_set = set, fast_set = set;
      reference_set.push_back({"numerics.kernel", "reference"});
      fast_set.push_back({"numerics.kernel", "fast"});
      omp_set_num_threads(1);
      const Outcome reference = run_engine<S, Acc>(test::load(base, reference_set).scene, steps);
      EXPECT_GT(reference.broken, 50);  // see compare_all_configurations
      const Scene scene = test::load(base, fast_set).scene;
      for (int tile : {1, 2, 3})
        for (int threads : {1, 2}) {
          omp_set_num_threads(threads);
          Engine<S, Acc> engine(scene);
          auto* kernel = dynamic_cast<FastKernel<S, Acc>*>(&engine.kernel());
          ASSERT_NE(kernel, nullptr);
          kernel->schedule().set_tile_blocks(tile);
          ASSERT_GT(kernel->schedule().tile_count(), 1);
          for (int k = 0; k < steps; ++k) engine.step();
          std::ostringstream what;
          what << scalar_name<S>() << " " << accumulator_name(Acc::kind) << " " << fracture_model_name(model) << " " << order
               << " break_before_force=" << break_first << ", tiles of " << tile << " packs, threads " << threads;
          expect_same_bits(outcome_of(engine), reference, what.str());
        }
    }
  omp_set_num_threads(1);
}

// Tiles need packs at least as wide as the stencil's radius (Schedule::tile_blocks; 4 columns
// at the default m = 4.01 of these tests' scenes): AVX-512 packs are 8 doubles, AVX2 packs 4. A
// build for neither (BRITTLE_NATIVE=OFF without -march, or another CPU) has one-node packs: every
// grid is then one tile (TilesOnlyWideGrids checks that), and there are no tile edges to test.
bool packs_can_tile() {
  const int radius = stencil_radius(test::load(test::small_scene()).scene.grid.horizon_factor);
  return simd::Pack<double>::width >= radius && simd::Pack<float>::width >= radius;
}

TEST(FastKernel, SameBitsWithColumnTiles) {
  if (!packs_can_tile()) GTEST_SKIP() << "packs of " << simd::Pack<double>::width << " double(s): no column tiles in this build";
  compare_column_tiles<double, PlainSum<double>>(FractureModel::Constant);
  compare_column_tiles<double, KahanSum<double>>(FractureModel::DamageDependent);
  compare_column_tiles<float, PlainSum<float>>(FractureModel::DamageDependent);
  compare_column_tiles<float, KahanSum<float>>(FractureModel::Constant);
}

// |xi| as 16-bit steps (stencil_geometry.hpp): the packs that read them do so on the tests'
// grids, and the fallback that reads the scalar rows gives the reference's bits as well. (Runs
// with steps are compared with the reference by every other test in this file.)
template <class S, class Acc> void compare_length_fallback(FractureModel model) {
  const ScalarKind scalar = ScalarTraits<S>::kind;
  const nlohmann::json base = scene_json(scalar, Acc::kind, model);
  const int steps = run_size(scalar).steps;
  omp_set_num_threads(1);
  const Outcome reference = run_engine<S, Acc>(test::load(base, {{"numerics.kernel", "reference"}}).scene, steps);
  EXPECT_GT(reference.broken, 50);  // see compare_all_configurations
  Engine<S, Acc> engine(test::load(base, {{"numerics.kernel", "fast"}}).scene);
  auto* kernel = dynamic_cast<FastKernel<S, Acc>*>(&engine.kernel());
  ASSERT_NE(kernel, nullptr);
  EXPECT_EQ(kernel->reads_length_steps(), simd::Pack<S>::has_length_steps);
  kernel->read_lengths_as_scalars();
  EXPECT_FALSE(kernel->reads_length_steps());
  for (int k = 0; k < steps; ++k) engine.step();
  expect_same_bits(outcome_of(engine), reference, std::string(scalar_name<S>()) + " " + accumulator_name(Acc::kind) + ", |xi| as scalars");
}

TEST(FastKernel, SameBitsWithLengthsReadAsScalars) {
  compare_length_fallback<double, PlainSum<double>>(FractureModel::Constant);
  compare_length_fallback<float, KahanSum<float>>(FractureModel::DamageDependent);
}

// The automatic tile width: one tile up to 512 double columns (the 404-wide paper grid is
// swept whole), several on the 803- and 1603-wide grids; one on every grid with one-node packs.
TEST(FastKernel, TilesOnlyWideGrids) {
  auto tiles = [](int nx, int ny) {
    nlohmann::json j = test::small_scene(nx, ny, "tiles");
    j["numerics"]["time_step"] = 1e-9;  // below every grid's stability bound; nothing is stepped
    const Scene scene = test::load(j, {{"numerics.kernel", "fast"}}).scene;
    Engine<double, PlainSum<double>> engine(scene);
    return dynamic_cast<FastKernel<double, PlainSum<double>>&>(engine.kernel()).schedule().tile_count();
  };
  EXPECT_EQ(tiles(404, 162), 1);
  EXPECT_EQ(tiles(803, 322), packs_can_tile() ? 2 : 1);
  EXPECT_EQ(tiles(1603, 642), packs_can_tile() ? 4 : 1);
}

// The comparison above can fail: the same run with one displacement changed by a relative
// 2^-20 before the last step (far above round-off, so its forces change too) differs in the
// displacement, velocity and acceleration bytes.
TEST(FastKernel, ComparisonDetectsASmallChange) {
  const nlohmann::json base = scene_json(ScalarKind::Double, AccumulatorKind::Plain, FractureModel::Constant);
  const Scene scene = test::load(base, {{"numerics.kernel", "fast"}}).scene;
  constexpr int steps = 20;  // by then the load has moved the bottom (loaded) row
  const Outcome plain = run_engine<double, PlainSum<double>>(scene, steps);
  const Outcome nudged = run_engine<double, PlainSum<double>>(scene, steps, [](State<double>& st) {
    st.uy[5] *= 1 + std::ldexp(1.0, -20);  // node 5: bottom row, away from the corners
  });
  EXPECT_NE(first_difference(plain.u, nudged.u), -1);
  EXPECT_NE(first_difference(plain.v, nudged.v), -1);
  EXPECT_NE(first_difference(plain.a, nudged.a), -1);
}

// Checkpoints save the canonical bond state of one kernel and may restore it into the other:
// a reference run's bond state and broken-bond energies restored into a fresh fast kernel give
// the same bits back, and the continuation (one more evaluation) breaks the same bonds. A state
// that marks a bond intact at one end only is refused (this kernel keeps both ends' copies).
TEST(FastKernel, RestoresTheReferenceBondState) {
  const nlohmann::json base = scene_json(ScalarKind::Double, AccumulatorKind::Plain, FractureModel::DamageDependent);
  const int steps = run_size(ScalarKind::Double).steps;
  omp_set_num_threads(1);
  Engine<double, PlainSum<double>> reference(test::load(base, {{"numerics.kernel", "reference"}}).scene);
  for (int k = 0; k < steps; ++k) reference.step();
  ASSERT_GT(reference.kernel().broken_bonds(), 50);  // see compare_all_configurations
  std::vector<std::uint8_t> bits;
  reference.kernel().append_bond_state(bits);

  Engine<double, PlainSum<double>> fast(test::load(base, {{"numerics.kernel", "fast"}}).scene);
  fast.kernel().restore_bond_state(bits, reference.kernel().broken_energy_per_node());
  fast.restore(reference.state(), reference.steps_done(), reference.complementary_work_per_node());
  std::vector<std::uint8_t> restored;
  fast.kernel().append_bond_state(restored);
  EXPECT_EQ(first_difference(restored, bits), -1);
  EXPECT_EQ(fast.kernel().broken_bonds(), reference.kernel().broken_bonds());
  std::vector<std::uint8_t> e_ref, e_fast;
  append_value_bytes(e_ref, reference.kernel().broken_bond_energy());
  append_value_bytes(e_fast, fast.kernel().broken_bond_energy());
  EXPECT_EQ(first_difference(e_fast, e_ref), -1);

  for (int k = 0; k < 20; ++k) reference.step(), fast.step();
  std::vector<std::uint8_t> after_ref, after_fast;
  reference.kernel().append_bond_state(after_ref);
  fast.kernel().append_bond_state(after_fast);
  EXPECT_EQ(first_difference(after_fast, after_ref), -1);
  std::vector<std::uint8_t> u_ref, u_fast;
  append_all(u_ref, reference.state().ux.values()), append_all(u_fast, fast.state().ux.values());
  EXPECT_EQ(first_difference(u_fast, u_ref), -1);

  // Clear one intact bond's bit at one end only: node 0's first set bit.
  std::vector<std::uint8_t> one_ended = bits;
  const auto it = std::find_if(one_ended.begin(), one_ended.end(), [](std::uint8_t b) { return b != 0; });
  ASSERT_NE(it, one_ended.end());
  *it &= std::uint8_t(*it - 1);  // drops the lowest set bit
  EXPECT_THROW(fast.kernel().restore_bond_state(one_ended, reference.kernel().broken_energy_per_node()),
               std::invalid_argument);
}

}  // namespace
}  // namespace brittle
