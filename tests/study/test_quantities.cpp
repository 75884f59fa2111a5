// The study quantities on a hand-written summary whose answers are known by construction.
#include "study/quantities.hpp"
#include "io/hdf5_file.hpp"
#include "run/runner.hpp"
#include "support/test_support.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <fstream>

namespace brittle {
namespace {

using json = nlohmann::json;

// A 400 x 160 grid, dx = 0.25 mm (plate half-length 50 mm, half-width 20 mm), delta = 1.0025 mm,
// dt = 25 ns. The main path is 0 until 2 us, then grows 1 mm per us (1000 m/s); a tip comes
// within two horizons of the right edge at 8 us.
json summary() {
  std::vector<double> times, length, speed;
  std::vector<int> lasting;
  json tips = json::array();
  for (int k = 0; k <= 10; ++k) {
    times.push_back(k * 1e-6);
    length.push_back(k <= 2 ? 0.0 : (k - 2) * 1e-3);
    speed.push_back(k <= 2 ? 0.0 : k == 10 ? 5e4 : 1000.0 + k);  // 1008 at the edge arrival, then a jump
    lasting.push_back(k < 5 ? 1 : 2);
    const double x = k == 8 ? 0.05 - 0.5e-3 : 0.01;
    tips.push_back(json::array({json::array({x, 0.0})}));
  }
  return {{"nx", 400},
          {"ny", 160},
          {"end_time", 1e-5},
          {"wall_seconds", 12.5},
          {"derived", {{"dx", 2.5e-4}, {"delta", 1.0025e-3}, {"critical_stretch", 2e-3}}},
          {"scene",
           {{"numerics", {{"time_step", 2.5e-8}}},
            {"outputs", {{"snapshots", json::array()}, {"crack", {{"damage_threshold", 0.35}, {"min_branch_length", 0.004}}}}}}},
          {"mirror_pair", {{"times", {5e-6, 1e-5}}, {"divergence", {1.5e-15, nullptr}}, {"whole_field", {2e-15, 3e-15}}}},
          {"energies", {{"relative_balance_error", 0.0025}}},
          {"crack",
           {{"lasting_branches", 3},
            {"branch_points",
             {{{"x", 0.02}, {"y", 0.001}, {"time", 3e-5}, {"angle", 85.0}},
              {{"x", 0.01}, {"y", 0.0}, {"time", 2e-5}, {"angle", 25.0}}}},
            {"attempts", {{0.0, 0.0}}},
            {"tips", {{0.04, 0.012}, {0.043, -0.01}, {0.03, 0.005}}},
            {"tip_path_lengths", {0.05, 0.045, 0.03}},
            {"mirror_symmetry", 0.75},
            {"damaged_nodes", 1200},
            {"series", {{"times", times}, {"main_path_length", length}, {"tip_speed", speed}, {"lasting_branches", lasting}, {"tips", tips}}}}}};
}

struct Fixture {
  test::TempDir dir;
  RunOutputs run;
  Fixture() : run((test::write_json(dir, "q.summary.json", summary()), dir.path()), "q") {}
  std::optional<double> m(const std::string& q, std::optional<double> t = std::nullopt) { return measure(run, q, t); }
};

TEST(Quantities, BranchPoints) {
  Fixture f;
  // The earliest branch point (2e-5 s) is the first, whatever the order in the list.
  EXPECT_DOUBLE_EQ(*f.m("first_branch_x"), 0.01);
  EXPECT_DOUBLE_EQ(*f.m("first_branch_time"), 2e-5);
  EXPECT_DOUBLE_EQ(*f.m("branch_times_span"), 1e-5);
  EXPECT_DOUBLE_EQ(*f.m("side_branches"), 2);
  EXPECT_DOUBLE_EQ(*f.m("secondary_cracks"), 1);  // only the 85-degree one reaches 60 degrees
  EXPECT_DOUBLE_EQ(*f.m("attempts"), 1);
}

TEST(Quantities, Tips) {
  Fixture f;
  EXPECT_DOUBLE_EQ(*f.m("lasting_branches"), 3);
  EXPECT_DOUBLE_EQ(*f.m("max_tip_x"), 0.043);
  EXPECT_DOUBLE_EQ(*f.m("tip_spread_y"), 0.022);
  EXPECT_DOUBLE_EQ(*f.m("crack_length"), 0.05);
  EXPECT_DOUBLE_EQ(*f.m("lasting_branches", 4e-6), 1);  // from the series
  EXPECT_DOUBLE_EQ(*f.m("lasting_branches", 6e-6), 2);
  EXPECT_FALSE(f.m("lasting_branches", 6.5e-6));  // not sampled
}

TEST(Quantities, SpeedsAndTimes) {
  Fixture f;
  EXPECT_DOUBLE_EQ(*f.m("crack_start_time"), 3e-6);
  EXPECT_DOUBLE_EQ(*f.m("edge_arrival_time"), 8e-6);
  // From 3 us (1 mm) to the edge arrival at 8 us (6 mm): 5 mm in 5 us.
  EXPECT_NEAR(*f.m("mean_tip_speed"), 1000.0, 1e-9);
  EXPECT_DOUBLE_EQ(*f.m("peak_tip_speed"), 1008.0);  // the jump after the edge arrival is left out
}

TEST(Quantities, SeriesAtTimes) {
  Fixture f;
  EXPECT_DOUBLE_EQ(*f.m("divergence", 5e-6), 1.5e-15);
  EXPECT_FALSE(f.m("divergence", 1e-5));  // written as null: d_y(a) was 0
  EXPECT_DOUBLE_EQ(*f.m("whole_field", 1e-5), 3e-15);
  EXPECT_FALSE(f.m("divergence", 7e-6));  // no sample
}

TEST(Quantities, WholeRun) {
  Fixture f;
  EXPECT_DOUBLE_EQ(*f.m("mirror_symmetry"), 0.75);
  EXPECT_DOUBLE_EQ(*f.m("damaged_nodes"), 1200);
  EXPECT_DOUBLE_EQ(*f.m("energy_balance_error"), 0.0025);
  EXPECT_DOUBLE_EQ(*f.m("wall_seconds"), 12.5);
  EXPECT_DOUBLE_EQ(*f.m("horizon"), 1.0025e-3);  // the summary's derived.delta above
}

TEST(Quantities, Display) {
  const QuantityInfo& x = *find_quantity("first_branch_x");
  EXPECT_EQ(display(x, 0.01823), "18.23 mm");
  EXPECT_EQ(display(x, 0.01823, false), "18.23");
  EXPECT_EQ(display(*find_quantity("divergence"), 1.5e-15), "1.50e-15");
  EXPECT_EQ(display(*find_quantity("lasting_branches"), 2.0), "2");
  EXPECT_EQ(display(x, std::nullopt), "n/a");
}

TEST(Quantities, MirrorSeriesStatistics) {
  // The fixture's series: divergence 1.5e-15 then null (d_y(a) = 0), whole field 2e-15, 3e-15.
  Fixture f;
  EXPECT_EQ(f.m("max_divergence"), 1.5e-15) << "the null sample is skipped";
  EXPECT_EQ(f.m("max_whole_field"), 3e-15);
  EXPECT_EQ(f.m("mirror_samples"), 2.0);
  EXPECT_EQ(f.m("exact_mirror_samples"), 0.0) << "neither sample is exactly 0";
  EXPECT_FALSE(f.m("mirror_damage_first_difference")) << "absent from this summary: shown as 'never'";
  EXPECT_EQ(display(*find_quantity("mirror_damage_first_difference"), std::nullopt), "never");
}

TEST(Quantities, EveryRowCarriesItsMeasuringFunctions) {
  for (const auto& q : quantities()) {
    EXPECT_FALSE(q.name.empty());
    EXPECT_FALSE(q.label.empty()) << q.name;
    EXPECT_FALSE(q.doc.empty()) << q.name;
    EXPECT_FALSE(q.missing.empty()) << q.name;
    EXPECT_GT(q.display_scale, 0) << q.name;
    // A row measures on the whole run, at a snapshot, or both; one only at a snapshot needs a time.
    EXPECT_TRUE(q.measure || q.at_snapshot) << q.name;
    if (!q.measure) {
      EXPECT_EQ(q.time, TimeUse::Required) << q.name;
    }
    if (q.at_snapshot) {
      EXPECT_NE(q.time, TimeUse::None) << q.name;
    }
    EXPECT_EQ(find_quantity(q.name), &q) << q.name << " is listed twice";
  }
}

TEST(Quantities, UnitsAreDisplayUnits) {
  // The units the table uses (display_scale converts the SI value to them); "" for counts and ratios.
  const std::vector<std::string> units{"", "mm", "µs", "m/s", "m", "MPa", "s", "ns", "1/µs"};
  for (const auto& q : quantities())
    EXPECT_NE(std::find(units.begin(), units.end(), q.unit), units.end()) << q.name << ": '" << q.unit << "'";
}

TEST(Quantities, MicrosecondsRoundToThePicosecond) {
  // 36 us (Fig. 9c's time) as 36e-6 s, with the round-off of 1440 steps of 25 ns.
  EXPECT_EQ(display_microseconds(1440 * 2.5e-8), "36 µs");
  EXPECT_EQ(display_microseconds(12.5e-6), "12.5 µs");  // a time between whole microseconds keeps its decimal
}

TEST(Quantities, EveryListedQuantityIsMeasured) {
  Fixture f;
  // A quantity in the table without code behind it would throw std::logic_error here.
  for (const auto& q : quantities()) {
    if (q.time == TimeUse::Required) {
      if (!q.at_snapshot) {
        EXPECT_NO_THROW(f.m(q.name, 5e-6)) << q.name;
      }
      continue;
    }
    if (q.name == "first_secondary_crack_time") continue;  // reads snapshots; this summary has none
    EXPECT_NO_THROW(f.m(q.name)) << q.name;
  }
  EXPECT_FALSE(f.m("first_secondary_crack_time"));
}

}  // namespace
}  // namespace brittle

namespace brittle {
namespace {

TEST(Quantities, GrowthFitRecoversAnExponentialAndSkipsZeros) {
  // w = 3e-15 exp(r t) with r = 0.4 per us, sampled every 0.5 us, with two exact zeros (left out).
  const double r = 0.4e6;
  std::vector<double> t, w;
  for (int k = 0; k < 20; ++k) {
    t.push_back(k * 0.5e-6);
    w.push_back(k == 3 || k == 7 ? 0.0 : 3e-15 * std::exp(r * t.back()));
  }
  const auto fit = fit_growth(t, w);
  ASSERT_TRUE(fit);
  EXPECT_NEAR(fit->rate, r, 1e-9 * r);  // ln of an exact exponential: only the logs' round-off
  EXPECT_NEAR(fit->r2, 1.0, 1e-12);
  EXPECT_EQ(fit->samples, 18);
  EXPECT_FALSE(fit_growth({0.0, 1e-6, 2e-6}, {1e-15, 0.0, 2e-15})) << "two nonzero samples are no fit";
}

TEST(Quantities, GrowthFitQualityIsOneMinusResidualOverTotal) {
  // A bent curve: R^2 from the definition 1 - SS_res / SS_tot, computed here by brute force.
  const std::vector<double> t = {0, 1e-6, 2e-6, 3e-6, 4e-6, 5e-6};
  const std::vector<double> w = {1e-12, 1e-12, 2e-12, 8e-12, 6e-11, 1e-9};
  const auto fit = fit_growth(t, w);
  ASSERT_TRUE(fit);
  double mt = 0, ml = 0;
  for (size_t k = 0; k < t.size(); ++k) {
    mt += t[k] / t.size();
    ml += std::log(w[k]) / t.size();
  }
  double res = 0, tot = 0;
  for (size_t k = 0; k < t.size(); ++k) {
    const double model = ml + fit->rate * (t[k] - mt);  // the least-squares line passes through the means
    res += (std::log(w[k]) - model) * (std::log(w[k]) - model);
    tot += (std::log(w[k]) - ml) * (std::log(w[k]) - ml);
  }
  EXPECT_NEAR(fit->r2, 1 - res / tot, 1e-12);
  EXPECT_LT(fit->r2, 0.99) << "a bent curve is not a perfect exponential";
  EXPECT_GT(fit->rate, 0);
}

}  // namespace
}  // namespace brittle

namespace brittle {
namespace {

// A finished run with one damage snapshot (20 x 10 nodes, dx = 1 mm, delta = 1 mm: the loaded-edge
// bands are the two rows nearest each edge) whose damaged nodes (D = 1) are `cells` (column, row).
void damage_run(const std::string& dir, const std::string& name, const std::vector<std::pair<int, int>>& cells) {
  const RunPaths paths = run_paths(dir, name);
  const int nx = 20, ny = 10;
  const double t = 5e-6;
  json s = {{"name", name}, {"scalar", "double"}, {"nx", nx}, {"ny", ny}, {"end_time", t},
            {"derived", {{"dx", 1e-3}, {"delta", 1e-3}}},
            {"scene", {{"numerics", {{"time_step", 2.5e-8}}}, {"precrack", {{"counts_as_damage", false}}},
                       {"outputs", {{"snapshots", {t}}, {"crack", {{"damage_threshold", 0.35}, {"min_branch_length", 0.004}}}}}}}};
  std::ofstream(paths.summary) << s.dump();
  std::vector<double> damage(nx * ny, 0.0);
  for (const auto& [i, j] : cells) damage[j * nx + i] = 1.0;
  H5File file(paths.h5, H5File::Mode::Create);
  file.write<double>("/snapshots/0/time", {t}, {1});
  file.write("/snapshots/0/damage", damage, {ny, nx});
  file.save(paths.h5);
}

TEST(Quantities, ReferenceCrackDistanceIsTheHausdorffDistanceOfTheDamagedNodes) {
  test::TempDir dir;
  // Run: a crack along row 5 from column 2 to 6; reference: the same to column 9, and a node at
  // (4, 3). Run to reference: every run node is a reference node (0). Reference to run: (9, 5) is
  // 3 columns from (6, 5); (4, 3) is 2 rows from (4, 5). Hausdorff: max(0, 3) = 3 spacings = 3 mm.
  std::vector<std::pair<int, int>> run_cells, ref_cells{{4, 3}};
  for (int i = 2; i <= 6; ++i) run_cells.push_back({i, 5});
  for (int i = 2; i <= 9; ++i) ref_cells.push_back({i, 5});
  damage_run(dir.path(), "run", run_cells);
  damage_run(dir.path(), "ref", ref_cells);
  damage_run(dir.path(), "same", run_cells);
  RunOutputs run(dir.path(), "run");
  const RunOutputs ref(dir.path(), "ref"), same(dir.path(), "same");
  EXPECT_FALSE(measure(run, "reference_crack_distance", 5e-6)) << "no reference: n/a";
  run.set_reference(&ref);
  EXPECT_DOUBLE_EQ(*measure(run, "reference_crack_distance", 5e-6), 3e-3);
  run.set_reference(&same);
  EXPECT_EQ(*measure(run, "reference_crack_distance", 5e-6), 0.0);
  // Nodes in the loaded-edge bands (rows 0, 1, 8, 9 here) are not crack nodes: a damaged node
  // on row 9 changes nothing.
  run_cells.push_back({15, 9});
  damage_run(dir.path(), "edge", run_cells);
  RunOutputs edge(dir.path(), "edge");
  edge.set_reference(&same);
  EXPECT_EQ(*measure(edge, "reference_crack_distance", 5e-6), 0.0);
}

}  // namespace
}  // namespace brittle

namespace brittle {
namespace {

// The probe's displacements, the tips' distance from the crack line, branchings plus attempts,
// the time step and its bound, on the hand-written fixture above (values written into it here).
TEST(Quantities, ProbeTipsEventsAndTimeStep) {
  test::TempDir dir;
  json s = summary();
  s["mirror_pair"]["uy_a"] = {2e-6, 1.5e-5};
  s["mirror_pair"]["uy_b"] = {-2e-6, -1.5e-5};  // the mirror image moves the other way
  s["derived"]["stable_time_step"] = 6.7e-8;
  RunOutputs run((test::write_json(dir, "p.summary.json", s), dir.path()), "p");
  EXPECT_DOUBLE_EQ(*measure(run, "probe_dy_a", 5e-6), 2e-6);
  EXPECT_DOUBLE_EQ(*measure(run, "probe_dy_b", 1e-5), 1.5e-5) << "the magnitude: |d_y(b)|";
  EXPECT_FALSE(measure(run, "probe_dy_a", 7e-6)) << "no sample at 7 us";
  // Tips (0.04, 0.012), (0.043, -0.01), (0.03, 0.005): the farthest from y = 0 is 12 mm.
  EXPECT_DOUBLE_EQ(*measure(run, "max_tip_abs_y", std::nullopt), 0.012);
  // Two branch points and one attempt.
  EXPECT_DOUBLE_EQ(*measure(run, "branching_events", std::nullopt), 3);
  EXPECT_DOUBLE_EQ(*measure(run, "time_step", std::nullopt), 2.5e-8);
  EXPECT_DOUBLE_EQ(*measure(run, "stable_time_step", std::nullopt), 6.7e-8);
  // The fixture without these columns: n/a, not an exception.
  Fixture old;
  EXPECT_FALSE(old.m("probe_dy_a", 5e-6));
  EXPECT_FALSE(old.m("stable_time_step"));
}

// A run with damage and displacement snapshots (20 x 10 nodes, dx = 1 mm, delta = 1 mm; rows 0,
// 1, 8 and 9 are the loaded-edge bands the tracker leaves out). `damage[k]` lists the damaged
// (column, row) cells at snapshot k; `uy[k]` is u_y at every node of column 19 (the right edge).
void snapshot_run(const std::string& dir, const std::string& name, const std::vector<double>& times,
                  const std::vector<std::vector<std::pair<int, int>>>& damage, const std::vector<double>& right_edge_uy,
                  double first_branch_time) {
  const RunPaths paths = run_paths(dir, name);
  const int nx = 20, ny = 10;
  json s = {{"name", name}, {"scalar", "double"}, {"nx", nx}, {"ny", ny}, {"end_time", times.back()},
            {"derived", {{"dx", 1e-3}, {"delta", 1e-3}}},
            {"scene", {{"numerics", {{"time_step", 2.5e-8}}}, {"precrack", {{"counts_as_damage", false}}},
                       {"outputs", {{"snapshots", times}, {"crack", {{"damage_threshold", 0.35}, {"min_branch_length", 0.004}}}}}}},
            {"crack", {{"branch_points", {{{"x", 0.0}, {"y", 0.0}, {"time", first_branch_time}, {"angle", 20.0}}}},
                       {"attempts", json::array()}, {"tips", json::array()}, {"lasting_branches", 0}}}};
  std::ofstream(paths.summary) << s.dump();
  H5File file(paths.h5, H5File::Mode::Create);
  for (size_t k = 0; k < times.size(); ++k) {
    const std::string g = "/snapshots/" + std::to_string(k);
    std::vector<double> d(nx * ny, 0.0), u(2 * nx * ny, 1e-6);  // u_x = u_y = 1 um everywhere ...
    for (const auto& [i, j] : damage[k]) d[j * nx + i] = 1.0;
    for (int j = 0; j < ny; ++j) u[2 * (j * nx + nx - 1) + 1] = right_edge_uy[k];  // ... but u_y on the right edge
    file.write<double>(g + "/time", {times[k]}, {1});
    file.write(g + "/damage", d, {hsize_t(ny), hsize_t(nx)});
    file.write(g + "/displacement", u, {hsize_t(ny), hsize_t(nx), 2});
  }
  file.save(paths.h5);
}

TEST(Quantities, AsymmetryOnsetIsTheFirstSnapshotWithTheMirrorTwoHorizonsAway) {
  test::TempDir dir;
  // Rows j and 9 - j are mirror images. At 1 us a crack on rows 4 and 5 (columns 2..6): its own
  // mirror image, distance 0. At 2 us row 5 runs one column further: the extra node (7, 5) is
  // 1 mm (one horizon) from the mirror set. At 3 us a node at (4, 7) is 2 rows (2 mm) from
  // everything mirrored (its image (4, 2) is 2 rows from row 4): two horizons, the onset.
  std::vector<std::pair<int, int>> sym;
  for (int i = 2; i <= 6; ++i) sym.insert(sym.end(), {{i, 4}, {i, 5}});
  auto one_more = sym;
  one_more.push_back({7, 5});
  auto apart = one_more;
  apart.push_back({4, 7});
  snapshot_run(dir.path(), "r", {1e-6, 2e-6, 3e-6}, {sym, one_more, apart}, {0, 0, 0}, 2.5e-6);
  const RunOutputs run(dir.path(), "r");
  EXPECT_DOUBLE_EQ(*measure(run, "mirror_distance", 2e-6), 1e-3);
  EXPECT_DOUBLE_EQ(*measure(run, "mirror_distance", 3e-6), 2e-3);
  EXPECT_DOUBLE_EQ(*measure(run, "asymmetry_onset", std::nullopt), 3e-6);
  EXPECT_NEAR(*measure(run, "asymmetry_onset_after_branch", std::nullopt), 0.5e-6, 1e-18) << "3 us - 2.5 us";
  // Never two horizons apart: 'never', and no delay after branching.
  snapshot_run(dir.path(), "s", {1e-6, 2e-6}, {sym, one_more}, {0, 0}, 1.5e-6);
  const RunOutputs never(dir.path(), "s");
  EXPECT_FALSE(measure(never, "asymmetry_onset", std::nullopt));
  EXPECT_EQ(display(*find_quantity("asymmetry_onset"), std::nullopt), "never");
  EXPECT_FALSE(measure(never, "asymmetry_onset_after_branch", std::nullopt));
}

TEST(Quantities, CrackWaveChangeIsTheRightEdgeDifferenceFromTheElasticTwin) {
  test::TempDir dir;
  // Twin: u = (1, 1) um everywhere. Run: the right edge's u_y is 1 um, then 1.005 um, then 1.5 um
  // (a change of 0, 0.005 and 0.5 um against |u_twin| = sqrt(2) um there).
  const std::vector<double> times{1e-6, 2e-6, 3e-6};
  snapshot_run(dir.path(), "twin", times, {{}, {}, {}}, {1e-6, 1e-6, 1e-6}, 1e-6);
  snapshot_run(dir.path(), "run", times, {{}, {}, {}}, {1e-6, 1.005e-6, 1.5e-6}, 1e-6);
  RunOutputs run(dir.path(), "run");
  const RunOutputs twin(dir.path(), "twin");
  EXPECT_FALSE(measure(run, "crack_wave_change", 2e-6)) << "no twin: n/a";
  run.set_elastic_twin(&twin);
  EXPECT_EQ(*measure(run, "crack_wave_change", 1e-6), 0.0);
  EXPECT_NEAR(*measure(run, "crack_wave_change", 2e-6), 0.005 / std::sqrt(2.0), 1e-12);
  EXPECT_NEAR(*measure(run, "crack_wave_change", 3e-6), 0.5 / std::sqrt(2.0), 1e-12);
  // 0.0035 at 2 us is below the 1 % level, 0.35 at 3 us above it.
  EXPECT_DOUBLE_EQ(*measure(run, "crack_wave_arrival", std::nullopt), 3e-6);
}

}  // namespace
}  // namespace brittle
