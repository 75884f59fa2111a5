// One Velocity-Verlet step of the Fig. 4a scene (404x162, 12 MPa), timed for every scalar x
// family order x accumulator, with and without fracture, on 1 and 2 threads; also the reference
// kernel (the baseline), the snapshot diagnostics (energy density, damage), and the stable stretch
// and stochastic rounding for the cost-of-accuracy figure. Counters:
//   ns_per_bond_update           wall time per step / family entries (each bond at both ends,
//                                like LAMMPS's partner entries; the summary's definition)
//   ns_per_bond_update_per_core  the same times the thread count (core time per entry)
// The timed state is the one of a double run at 10 us (crack started, stresses everywhere),
// converted to the benchmark's scalar, so that timings do not flatter the all-zero start.
#include "kernel/simd.hpp"
#include "run/engine.hpp"

#include <benchmark/benchmark.h>
#include <omp.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <functional>
#include <iostream>
#include <limits>
#include <map>
#include <memory>
#include <string>
#include <vector>

namespace brittle {
namespace {

const char* kScene = BRITTLE_SOURCE_DIR "/studies/scenes/fig4a.json";
constexpr int kWarmSteps = 400;  // 10 us at 25 ns: the crack has left the notch (it starts at 5 to 9 us)

Scene scene_with(const Overrides& overrides) { return load_scene_file(kScene, overrides).scene; }

// The scene with the engine's scalar and accumulator set to S and Acc.
template <class S, class Acc> Scene scene_for(Overrides overrides) {
  overrides.push_back({"numerics.scalar", scalar_name<S>()});
  overrides.push_back({"numerics.accumulator", accumulator_name(Acc::kind)});
  return scene_with(overrides);
}

// u and v of the fig4a double run at 10 us, computed once.
const State<double>& warm_state() {
  static const State<double> state = [] {
    Engine<double, PlainSum<double>> engine(scene_with({}));
    for (int k = 0; k < kWarmSteps; ++k) engine.step();
    return engine.state();
  }();
  return state;
}

template <class S, class Acc> void load_warm_state(Engine<S, Acc>& engine) {
  const State<double>& warm = warm_state();
  State<S>& st = engine.mutable_state();
  for (std::int64_t n = 0; n < st.nodes(); ++n) {
    st.ux[n] = S(warm.ux[n]), st.uy[n] = S(warm.uy[n]);
    st.vx[n] = S(warm.vx[n]), st.vy[n] = S(warm.vy[n]);
  }
  // Bonds of the warm state's crack are intact here: this first evaluation breaks them (a burst
  // of events that real runs spread over 400 steps), untimed.
  engine.evaluate_accelerations();
}

// Wall time, in ms, and besides the median the fastest repetition: on this shared machine a
// slow spell of the host (another guest on our cores) can last minutes, and the best repetition
// shows what the code does on the cores alone.
void timed(benchmark::internal::Benchmark* b) {
  b->UseRealTime()->Unit(benchmark::kMillisecond)->ComputeStatistics("min", [](const std::vector<double>& v) {
    return *std::min_element(v.begin(), v.end());
  });
}

void set_counters(benchmark::State& state, std::int64_t entries, int threads) {
  const double updates = double(entries) * double(state.iterations());
  state.counters["ns_per_bond_update"] = benchmark::Counter(updates / 1e9, benchmark::Counter::kIsRate | benchmark::Counter::kInvert);
  state.counters["ns_per_bond_update_per_core"] =
      benchmark::Counter(updates / 1e9 / threads, benchmark::Counter::kIsRate | benchmark::Counter::kInvert);
  state.counters["threads"] = threads;
  state.counters["entries"] = double(entries);
}

template <class S, class Acc> void step(benchmark::State& state, const Overrides& overrides, int threads) {
  omp_set_num_threads(threads);
  Engine<S, Acc> engine(scene_for<S, Acc>(overrides));
  load_warm_state(engine);
  for (auto _ : state) engine.step();
  set_counters(state, engine.bond_entries(), threads);
}

// Energy density (one bond pass, Wide sums) plus damage: what a snapshot's diagnostics cost.
template <class S, class Acc> void diagnostics(benchmark::State& state, const Overrides& overrides, int threads) {
  omp_set_num_threads(threads);
  Engine<S, Acc> engine(scene_for<S, Acc>(overrides));
  load_warm_state(engine);
  std::vector<Wide<S>> density;
  std::vector<S> damage;
  for (auto _ : state) {
    engine.kernel().energy_density(engine.state().ux.data(), engine.state().uy.data(), density);
    engine.kernel().damage(damage);
    benchmark::DoNotOptimize(density.data());
    benchmark::DoNotOptimize(damage.data());
  }
  set_counters(state, engine.bond_entries(), threads);
}

// The machine's ceiling for the thread speed-up at the moment: two independent 1-thread copies
// of the step, side by side on the two cores. On two free cores a pair of steps takes as long
// as one step alone; when the hypervisor runs the two vCPUs on one physical core, or another
// guest competes, it takes longer, and no 2-thread step can beat 2 x t(1 thread) / t(pair).
// ns_per_bond_update_per_core is the pair's time / one copy's entries (each core did one step).
void side_by_side(benchmark::State& state) {
  const Overrides o = {{"numerics.kernel", "fast"}};
  Engine<double, PlainSum<double>> a(scene_with(o)), b(scene_with(o));
  load_warm_state(a);
  load_warm_state(b);
  omp_set_max_active_levels(1);  // each copy's own parallel loops run on its one thread
  for (auto _ : state) {
#pragma omp parallel num_threads(2)
    (omp_get_thread_num() == 0 ? a : b).step();
  }
  set_counters(state, a.bond_entries(), 1);
  state.counters["threads"] = 2;
}

// Two configurations of the step, A and B, alternated every kPairSteps steps (A B, then B A, ...)
// and each batch timed by itself. The ratio B / A of one pair of batches compares two pieces of
// code 10-40 ms apart, so the host's drifts, which on this shared machine change a median over a
// five-minute benchmark by 10-20 %, cancel; the median over the pairs is the ratio the targets
// ask about (Kahan / plain, mirrored / search, 1 / 2 threads). Counters: ratio (median of B / A
// over the pairs), ratio_q25 and ratio_q75 (its spread), a_ns and b_ns (medians per batch, ns per
// bond update), pairs.
constexpr int kPairSteps = 8;

struct Stepper {
  std::function<void()> step;
  std::int64_t entries = 0;
  int threads = 1;
};

template <class S, class Acc> Stepper make_stepper(Overrides overrides, int threads) {
  overrides.push_back({"numerics.kernel", "fast"});
  auto engine = std::make_shared<Engine<S, Acc>>(scene_for<S, Acc>(overrides));
  load_warm_state(*engine);
  return {[engine] { engine->step(); }, engine->bond_entries(), threads};
}

double batch_ns_per_bond_update(const Stepper& stepper) {
  omp_set_num_threads(stepper.threads);
  const auto start = std::chrono::steady_clock::now();
  for (int k = 0; k < kPairSteps; ++k) stepper.step();
  const std::chrono::duration<double, std::nano> elapsed = std::chrono::steady_clock::now() - start;
  return elapsed.count() / (double(kPairSteps) * double(stepper.entries));
}

double quantile(std::vector<double> v, double q) {
  std::sort(v.begin(), v.end());
  const double at = q * double(v.size() - 1);
  const std::size_t lo = std::size_t(at);
  const std::size_t hi = std::min(lo + 1, v.size() - 1);
  return v[lo] + (at - double(lo)) * (v[hi] - v[lo]);
}

void paired(benchmark::State& state, const std::function<Stepper()>& make_a, const std::function<Stepper()>& make_b) {
  const Stepper a = make_a(), b = make_b();
  // One untimed batch each: caches, and a 2-thread engine's bands settle toward the threads' speeds.
  batch_ns_per_bond_update(a);
  batch_ns_per_bond_update(b);
  std::vector<double> ta, tb, ratio;
  bool a_first = true;
  for (auto _ : state) {
    double x, y;
    if (a_first) x = batch_ns_per_bond_update(a), y = batch_ns_per_bond_update(b);
    else y = batch_ns_per_bond_update(b), x = batch_ns_per_bond_update(a);
    a_first = !a_first;
    ta.push_back(x), tb.push_back(y), ratio.push_back(y / x);
  }
  state.counters["ratio"] = quantile(ratio, 0.5);
  state.counters["ratio_q25"] = quantile(ratio, 0.25);
  state.counters["ratio_q75"] = quantile(ratio, 0.75);
  state.counters["a_ns"] = quantile(ta, 0.5);
  state.counters["b_ns"] = quantile(tb, 0.5);
  state.counters["pairs"] = double(ratio.size());
}

// A scalar's part of a benchmark's name: the engine's name (core/scalar.cpp), spaces as _.
template <class S> std::string bench_name() {
  std::string name = scalar_name<S>();
  for (char& c : name)
    if (c == ' ') c = '_';
  return name;
}

void register_paired(const std::string& name, std::function<Stepper()> a, std::function<Stepper()> b) {
  benchmark::RegisterBenchmark(name.c_str(), [a, b](benchmark::State& st) { paired(st, a, b); })
      ->UseRealTime()
      ->Unit(benchmark::kMillisecond);
}

template <class S> void register_pairs() {
  const std::string scalar = bench_name<S>();
  const auto reg = register_paired;
  auto scene = [](const char* fracture, const char* order) {
    return Overrides{{"fracture.model", fracture}, {"numerics.order", order}};
  };
  using Plain = PlainSum<S>;
  using Kahan = KahanSum<S>;
  for (const char* order : {"search", "mirrored"})
    reg("paired/kahan_over_plain/" + scalar + "/" + order + "/constant/threads:1",
        [=] { return make_stepper<S, Plain>(scene("constant", order), 1); },
        [=] { return make_stepper<S, Kahan>(scene("constant", order), 1); });
  auto mirrored_over_search = [&](auto accumulator) {
    using Acc = decltype(accumulator);
    reg("paired/mirrored_over_search/" + scalar + "/" + accumulator_name(Acc::kind) + "/constant/threads:1",
        [=] { return make_stepper<S, Acc>(scene("constant", "search"), 1); },
        [=] { return make_stepper<S, Acc>(scene("constant", "mirrored"), 1); });
  };
  mirrored_over_search(Plain{});
  mirrored_over_search(Kahan{});
  reg("paired/elastic_over_fracture/" + scalar + "/plain/search/threads:1",
      [=] { return make_stepper<S, Plain>(scene("constant", "search"), 1); },
      [=] { return make_stepper<S, Plain>(scene("none", "search"), 1); });
  reg("paired/two_threads_over_one/" + scalar + "/plain/search/constant",
      [=] { return make_stepper<S, Plain>(scene("constant", "search"), 1); },
      [=] { return make_stepper<S, Plain>(scene("constant", "search"), 2); });
}

// numerics.stretch = stable over difference ("fewer divisions"): one division per
// bond instead of two and a division-free break test, against a few more multiplications.
template <class S> void register_stretch_pair() {
  const std::string scalar = bench_name<S>();
  using Plain = PlainSum<S>;
  register_paired("paired/stable_over_difference/" + scalar + "/plain/search/constant/threads:1",
                  [] { return make_stepper<S, Plain>({{"numerics.stretch", "difference"}}, 1); },
                  [] { return make_stepper<S, Plain>({{"numerics.stretch", "stable"}}, 1); });
}

// Double-double over double on the fast kernel: what 106 bits cost per bond update (A double,
// B double-double; both plain, search order, constant s0, 1 thread).
void register_double_double_pair() {
  register_paired("paired/double_double_over_double/double-double/plain/search/constant/threads:1",
                  [] { return make_stepper<double, PlainSum<double>>({{"fracture.model", "constant"}}, 1); },
                  [] { return make_stepper<DoubleDouble, PlainSum<DoubleDouble>>({{"fracture.model", "constant"}}, 1); });
}

// Stochastic rounding over round to nearest, double on the fast kernel: what random rounding of
// every bond-law and integrator operation costs (A double, B numerics.rounding = stochastic, one
// lane at a time; both plain, search order, constant s0, 1 thread).
void register_stochastic_pair() {
  register_paired("paired/stochastic_over_nearest/stochastic-double/plain/search/constant/threads:1",
                  [] { return make_stepper<double, PlainSum<double>>({{"fracture.model", "constant"}}, 1); },
                  [] {
                    return make_stepper<Stochastic<double>, PlainSum<Stochastic<double>>>(
                        {{"fracture.model", "constant"}, {"numerics.rounding", "stochastic"}}, 1);
                  });
}

// The cost-of-accuracy figure's configurations that `step/` does not time: the stable stretch and
// stochastic rounding, each a step like `step/` (1 thread, search order, constant s0), named
// accuracy/<scalar>/<accumulator>/<stretch>/<rounding>/threads:1. bench/report.py puts them with
// `step/`'s round-to-nearest difference-form steps beside the audit's errors of the same
// configurations.
template <class S, class Acc> void register_accuracy(const char* stretch, const char* rounding) {
  const std::string name = std::string("accuracy/") + bench_name<S>() + "/" + accumulator_name(Acc::kind) + "/" + stretch +
                           "/" + rounding + "/threads:1";
  const Overrides o = {{"numerics.kernel", "fast"}, {"numerics.stretch", stretch}, {"numerics.rounding", rounding}};
  benchmark::RegisterBenchmark(name.c_str(), [o](benchmark::State& st) { step<S, Acc>(st, o, 1); })->Apply(timed);
}

// The divide/square-root unit's floor for the bond loop: per bond, the reference's one square
// root and two divisions (|r|, s = (|r| - |xi|) / |xi|, c s / |r|) for a pack of lanes, eight
// independent bonds at a time and nothing else. Each evaluation serves 2 x width bond updates
// (the bond at both ends), so ns_per_bond_update is the least time per bond update that any
// loop with the reference's arithmetic can take on one core of this machine.
template <class S> void divider_floor(benchmark::State& state) {
  using P = simd::Pack<S>;
  using V = typename P::V;
  constexpr int kBonds = 8, kRounds = 256;
  // r <- sqrt(r + 1), s <- 1.5 / (r + s), c <- 2.5 / (s + c) converge to ordinary numbers (full
  // mantissas, nothing subnormal or special), and each round needs the one before, so no
  // division is dead code.
  const V one = P::broadcast(S(1)), a = P::broadcast(S(1.5)), b = P::broadcast(S(2.5));
  V r[kBonds], s[kBonds], c[kBonds];
  for (int q = 0; q < kBonds; ++q) r[q] = s[q] = c[q] = P::broadcast(S(1) + S(q + 1) * std::numeric_limits<S>::epsilon());
  for (auto _ : state) {
    for (int k = 0; k < kRounds; ++k)
      for (int q = 0; q < kBonds; ++q) {
        r[q] = P::square_root(r[q] + one);
        s[q] = a / (r[q] + s[q]);
        c[q] = b / (s[q] + c[q]);
      }
    for (int q = 0; q < kBonds; ++q) benchmark::DoNotOptimize(c[q]);
  }
  set_counters(state, std::int64_t(kRounds) * kBonds * 2 * P::width, 1);
}

template <class S, class Acc> void register_scalar() {
  const std::string scalar = bench_name<S>();
  const std::string acc = accumulator_name(Acc::kind);
  for (const char* order : {"search", "mirrored"})
    for (const char* fracture : {"constant", "none"})
      for (int threads : {1, 2}) {
        const std::string name = std::string("step/") + scalar + "/" + acc + "/" + order + "/" + fracture + "/fast/threads:" +
                                 std::to_string(threads);
        const Overrides o = {{"numerics.order", order}, {"fracture.model", fracture}, {"numerics.kernel", "fast"}};
        benchmark::RegisterBenchmark(name.c_str(), [o, threads](benchmark::State& st) { step<S, Acc>(st, o, threads); })->Apply(timed);
      }
  for (int threads : {1, 2}) {
    const std::string name = std::string("diagnostics/") + scalar + "/" + acc + "/search/constant/fast/threads:" + std::to_string(threads);
    const Overrides o = {{"numerics.kernel", "fast"}};
    benchmark::RegisterBenchmark(name.c_str(), [o, threads](benchmark::State& st) { diagnostics<S, Acc>(st, o, threads); })->Apply(timed);
  }
}

void register_all() {
  register_scalar<float, PlainSum<float>>();
  register_scalar<float, KahanSum<float>>();
  register_scalar<double, PlainSum<double>>();
  register_scalar<double, KahanSum<double>>();
  register_scalar<long double, PlainSum<long double>>();
  register_scalar<long double, KahanSum<long double>>();
  register_scalar<float128, PlainSum<float128>>();
  register_scalar<float128, KahanSum<float128>>();
  register_scalar<DoubleDouble, PlainSum<DoubleDouble>>();
  register_scalar<DoubleDouble, KahanSum<DoubleDouble>>();
  register_pairs<float>();
  register_pairs<double>();
  register_stretch_pair<float>();
  register_stretch_pair<double>();
  register_stretch_pair<long double>();
  register_stretch_pair<float128>();
  register_stretch_pair<DoubleDouble>();
  register_double_double_pair();
  register_stochastic_pair();
  register_accuracy<float, PlainSum<float>>("stable", "nearest");
  register_accuracy<double, PlainSum<double>>("stable", "nearest");
  register_accuracy<long double, PlainSum<long double>>("stable", "nearest");
  register_accuracy<float128, PlainSum<float128>>("stable", "nearest");
  register_accuracy<DoubleDouble, PlainSum<DoubleDouble>>("stable", "nearest");
  register_accuracy<Stochastic<float>, PlainSum<Stochastic<float>>>("difference", "stochastic");
  register_accuracy<Stochastic<double>, PlainSum<Stochastic<double>>>("difference", "stochastic");
  benchmark::RegisterBenchmark("side_by_side/double/plain/search/constant/fast/threads:2", side_by_side)->Apply(timed);
  benchmark::RegisterBenchmark("divider_floor/float/threads:1", divider_floor<float>)->Apply(timed);
  benchmark::RegisterBenchmark("divider_floor/double/threads:1", divider_floor<double>)->Apply(timed);
  // The baseline: the reference kernel in Fig. 4a's configuration.
  for (int threads : {1, 2}) {
    const std::string name = "step/double/plain/search/constant/reference/threads:" + std::to_string(threads);
    const Overrides o = {{"numerics.kernel", "reference"}};
    benchmark::RegisterBenchmark(name.c_str(), [o, threads](benchmark::State& st) { step<double, PlainSum<double>>(st, o, threads); })->Apply(timed);
  }
}

// `brittle_bench_step --serve SCALAR ACCUMULATOR ORDER FRACTURE THREADS` (double plain search
// constant 1, say; SCALAR float, double, double-double or stochastic-double) builds that step
// once and then, for every line "batch" on stdin, runs one
// batch of kPairSteps steps and prints its ns per bond update. bench/ab_builds.py drives two such
// processes of two builds in turn, the paired batches of `paired` for builds instead of scenes.
template <class S> Stepper serve_stepper(const std::string& acc, const Overrides& o, int threads) {
  if (acc == "kahan") return make_stepper<S, KahanSum<S>>(o, threads);
  return make_stepper<S, PlainSum<S>>(o, threads);
}

int serve(int argc, char** argv) {
  if (argc != 7) {
    std::fprintf(stderr, "usage: %s --serve SCALAR ACCUMULATOR ORDER FRACTURE THREADS\n", argv[0]);
    return 2;
  }
  const std::string scalar = argv[2], acc = argv[3];
  Overrides o = {{"numerics.order", argv[4]}, {"fracture.model", argv[5]}};
  const int threads = std::atoi(argv[6]);
  Stepper stepper;
  if (scalar == "float") stepper = serve_stepper<float>(acc, o, threads);
  else if (scalar == "double") stepper = serve_stepper<double>(acc, o, threads);
  else if (scalar == "double-double") stepper = serve_stepper<DoubleDouble>(acc, o, threads);
  else if (scalar == "stochastic-double") {
    o.push_back({"numerics.rounding", "stochastic"});
    stepper = serve_stepper<Stochastic<double>>(acc, o, threads);
  } else {
    std::fprintf(stderr, "%s --serve: SCALAR is float, double, double-double or stochastic-double; got %s\n", argv[0],
                 scalar.c_str());
    return 2;
  }
  batch_ns_per_bond_update(stepper);  // untimed: caches, bands
  std::string line;
  while (std::getline(std::cin, line) && line == "batch") std::printf("%.6f\n", batch_ns_per_bond_update(stepper)), std::fflush(stdout);
  return 0;
}

}  // namespace
}  // namespace brittle

int main(int argc, char** argv) {
  if (argc > 1 && std::string(argv[1]) == "--serve") return brittle::serve(argc, argv);
  brittle::register_all();
  benchmark::Initialize(&argc, argv);
  if (benchmark::ReportUnrecognizedArguments(argc, argv)) return 1;
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return 0;
}
