#include "study/quantities.hpp"

#include "core/errors.hpp"
#include "study/reference_error.hpp"
#include "study/same_sample_time.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>

namespace brittle {
namespace {

using json = nlohmann::json;
using Value = std::optional<double>;

// Index of the series sample at `time` (within a hundredth of a step).
std::optional<size_t> sample_at(const json& times, double time, double dt) {
  for (size_t k = 0; k < times.size(); ++k)
    if (!times[k].is_null() && same_sample_time(times[k].get<double>(), time, dt)) return k;
  return std::nullopt;
}

Value number_or_null(const json& v) {
  if (v.is_number()) return v.get<double>();
  return std::nullopt;
}

const json* crack(const RunOutputs& run) {
  const auto& c = run.typed_summary().crack;
  return c ? &*c : nullptr;
}

// The time of the run's last step, s.
double end_time(const RunOutputs& run) {
  const auto& end = run.typed_summary().end_time;
  if (!end) throw RunFailure("summary " + run.summary_path() + " has no end_time");
  return *end;
}

// Earliest lasting branch point (ties: smallest x).
const json* first_branch(const RunOutputs& run) {
  const json* c = crack(run);
  if (!c) return nullptr;
  const json* best = nullptr;
  for (const auto& bp : c->at("branch_points")) {
    if (!best) {
      best = &bp;
      continue;
    }
    const double t = bp.at("time").get<double>(), tb = best->at("time").get<double>();
    if (t < tb || (t == tb && bp.at("x").get<double>() < best->at("x").get<double>())) best = &bp;
  }
  return best;
}

// Within two horizons of the right, top or bottom edge: the tracker leaves out one horizon
// along the loaded top and bottom edges, so a tip there stops a horizon short of them.
bool near_far_edge(const RunOutputs& run, double x, double y) {
  const GridShape g = run.grid();
  const double half_x = g.half_length(), half_y = g.half_width(), reach = 2 * run.horizon();
  return half_x - x <= reach || half_y - std::abs(y) <= reach;
}

Value edge_arrival(const RunOutputs& run) {
  const json* c = crack(run);
  if (!c) return std::nullopt;
  const auto& series = c->at("series");
  const auto& times = series.at("times");
  const auto& tips = series.at("tips");
  for (size_t k = 0; k < times.size(); ++k)
    for (const auto& tip : tips[k])
      if (near_far_edge(run, tip[0].get<double>(), tip[1].get<double>())) return times[k].get<double>();
  return std::nullopt;
}

Value crack_start(const RunOutputs& run) {
  const json* c = crack(run);
  if (!c) return std::nullopt;
  const auto& series = c->at("series");
  const auto& times = series.at("times");
  const auto& length = series.at("main_path_length");
  for (size_t k = 0; k < times.size(); ++k)
    if (length[k].get<double>() > 0) return times[k].get<double>();
  return std::nullopt;
}

// The samples of free running: from crack start to edge arrival (or the end). After a tip
// meets an edge the main path can jump (the longest route through the damage changes), so
// speeds from then on are not a tip's speed.
std::optional<std::pair<size_t, size_t>> running_window(const RunOutputs& run) {
  const json* c = crack(run);
  const Value start = crack_start(run);
  if (!c || !start) return std::nullopt;
  const auto times = c->at("series").at("times").get<std::vector<double>>();
  const double stop = edge_arrival(run).value_or(times.back());
  size_t a = 0, b = 0;
  for (size_t k = 0; k < times.size(); ++k) {
    if (times[k] <= *start) a = k;
    if (times[k] <= stop) b = k;
  }
  if (b <= a) return std::nullopt;
  return std::make_pair(a, b);
}

Value mean_tip_speed(const RunOutputs& run) {
  const auto window = running_window(run);
  if (!window) return std::nullopt;
  const auto& series = crack(run)->at("series");
  const auto times = series.at("times").get<std::vector<double>>();
  const auto length = series.at("main_path_length").get<std::vector<double>>();
  const auto [a, b] = *window;
  return (length[b] - length[a]) / (times[b] - times[a]);
}

Value peak_tip_speed(const RunOutputs& run) {
  const auto window = running_window(run);
  if (!window) return std::nullopt;
  const auto& speed = crack(run)->at("series").at("tip_speed");
  Value best;
  for (size_t k = window->first; k <= window->second; ++k)
    if (speed[k].is_number() && (!best || speed[k].get<double>() > *best)) best = speed[k].get<double>();
  return best;
}

// The (column, row) of the nodes the crack tracker counts (D >= threshold, outside the
// loaded-edge bands) at `time`.
using Cells = std::vector<std::pair<int, int>>;
Cells cracked_cells(const RunOutputs& run, double time) {
  const GridShape g = run.grid();
  const CrackOptions options = run.crack_options();
  const auto damage = run.tracked_damage(time);
  const double edge = g.half_width() - std::max(options.neighbourhood, 2 * std::max(g.dx, g.row_spacing()));  // as find_crack
  Cells cracked;
  for (int n = 0; n < g.nodes(); ++n)
    if (damage[n] >= options.threshold && std::abs(g.sym_y(g.row(n))) < edge) cracked.push_back({g.column(n), g.row(n)});
  return cracked;
}

// max over a of the squared distance to the nearest cell of b, in units of dx^2 (rows are
// dy / dx spacings apart: 1 on square cells). Brute force: a few thousand damaged nodes even on
// the fine grid.
double farthest_nearest(const GridShape& g, const Cells& a, const Cells& b) {
  const double aspect2 = g.row_spacing() * g.row_spacing() / (g.dx * g.dx);
  double worst = 0;
  for (const auto& [i, j] : a) {
    double best = std::numeric_limits<double>::infinity();
    for (const auto& [i2, j2] : b) {
      const double d = double(long(i2 - i) * (i2 - i)) + double(long(j2 - j) * (j2 - j)) * aspect2;
      if (d < best) best = d;
      if (best == 0) break;
    }
    worst = std::max(worst, best);
  }
  return worst;
}

// Hausdorff-type distance between the damaged set and its mirror image about y = 0 (the set
// and its image have the same size, so one direction is the whole distance).
Value mirror_distance(const RunOutputs& run, double time) {
  const GridShape g = run.grid();
  const Cells cracked = cracked_cells(run, time);
  if (cracked.empty()) return 0.0;
  Cells mirrored;
  for (const auto& [i, j] : cracked) mirrored.push_back({i, g.ny - 1 - j});
  return std::sqrt(farthest_nearest(g, mirrored, cracked)) * g.dx;
}

// Hausdorff distance between the damaged sets of the run and its reference; nullopt without a
// reference or its snapshot, +inf if one set is empty and the other not.
Value reference_crack_distance(const RunOutputs& run, double time) {
  const RunOutputs* ref = run.reference();
  if (!ref || !ref->snapshot_index(time)) return std::nullopt;
  const GridShape a = run.grid(), b = ref->grid();
  if (a.nx != b.nx || a.ny != b.ny) throw RunFailure("run " + run.name() + " and its reference " + ref->name() + " are on different grids");
  const Cells mine = cracked_cells(run, time), theirs = cracked_cells(*ref, time);
  if (mine.empty() || theirs.empty()) return mine.empty() && theirs.empty() ? 0.0 : std::numeric_limits<double>::infinity();
  return std::sqrt(std::max(farthest_nearest(a, mine, theirs), farthest_nearest(a, theirs, mine))) * a.dx;
}

// Attempts of a snapshot whose attempt point is farther than two horizons from every lasting
// branch point of the whole run (the tracker's own merging radius is one horizon): those never
// became a lasting branch.
int arrested_attempts(const RunOutputs& run, const CrackState& st) {
  const json* c = crack(run);
  const double reach = 2 * run.horizon();
  int count = 0;
  for (const auto& a : st.attempt_points) {
    bool lasting = false;
    if (c)
      for (const auto& bp : c->at("branch_points"))
        lasting = lasting || std::hypot(bp.at("x").get<double>() - a.x, bp.at("y").get<double>() - a.y) <= reach;
    count += !lasting;
  }
  return count;
}

// A column of a series (sample times in its "times") at `time`.
Value column_at(const json& series, const char* column, double time, double dt) {
  if (!series.contains(column)) return std::nullopt;  // a summary written before the column existed
  const auto k = sample_at(series.at("times"), time, dt);
  if (!k) return std::nullopt;
  return number_or_null(series.at(column)[*k]);
}

Value crack_series_value(const RunOutputs& run, const char* column, double time) {
  const json* c = crack(run);
  return c ? column_at(c->at("series"), column, time, run.time_step()) : std::nullopt;
}

Value mirror_series_value(const RunOutputs& run, const char* column, double time) {
  const auto& m = run.typed_summary().mirror_pair;
  return m ? column_at(*m, column, time, run.time_step()) : std::nullopt;
}

// The mirror-pair series, if the summary has one.
const json* mirror_series(const RunOutputs& run) {
  const auto& m = run.typed_summary().mirror_pair;
  return m && m->contains("times") ? &*m : nullptr;
}

// Largest value of a mirror-pair series column (JSON null: a divergence with d_y(a) = 0).
Value largest_in_mirror_series(const RunOutputs& run, const char* column) {
  const json* m = mirror_series(run);
  if (!m) return std::nullopt;
  Value worst;
  for (const auto& v : m->at(column))
    if (v.is_number() && (!worst || v.get<double>() > *worst)) worst = v.get<double>();
  return worst;
}

Value perturbation_epsilon(const RunOutputs& run) {
  const auto& p = run.summary().at("scene").value("perturbation", json::object());
  if (p.value("kind", "none") == "none") return std::nullopt;
  return p.at("epsilon").get<double>();
}

// The stretches of the run the growth quantities fit: before crack start, from it to the first
// lasting branch point, and from that to the end.
enum class Window { BeforeCrack, Straight, AfterBranching };

// The window of a growth quantity, from the run's own crack history.
std::optional<std::pair<double, double>> growth_window(const RunOutputs& run, Window w) {
  const Value start = crack_start(run);
  const json* bp = first_branch(run);
  if (w == Window::BeforeCrack) {
    if (!start) return std::nullopt;
    return std::make_pair(0.0, *start - 0.5 * run.time_step());  // strictly before
  }
  if (!bp) return std::nullopt;
  const double branch = bp->at("time").get<double>();
  if (w == Window::Straight) {
    if (!start) return std::nullopt;
    return std::make_pair(*start, branch);
  }
  return std::make_pair(branch, end_time(run));
}

// Earliest damage snapshot at which the damaged set lies two horizons or more from its mirror image.
Value asymmetry_onset(const RunOutputs& run) {
  for (double t : run.snapshot_times()) {
    const Value d = mirror_distance(run, t);
    if (d && *d >= kAsymmetricPathHorizons * run.horizon()) return t;
  }
  return std::nullopt;
}

// max over the right-edge column (i = nx - 1) of |u - u_twin|, over max there of |u_twin|; the
// displacement snapshot interleaves (u_x, u_y) per node.
Value crack_wave_change(const RunOutputs& run, double time) {
  const RunOutputs* twin = run.elastic_twin();
  if (!twin || !run.snapshot_index(time) || !twin->snapshot_index(time)) return std::nullopt;
  const GridShape g = run.grid();
  const std::vector<double> u = run.field("displacement", time), w = twin->field("displacement", time);
  if (u.size() != w.size() || u.size() != size_t(2) * size_t(g.nodes()))
    throw RunFailure("run " + run.name() + " and its elastic twin " + twin->name() + " have displacement fields of different sizes");
  double change = 0, scale = 0;
  for (int j = 0; j < g.ny; ++j) {
    const size_t n = size_t(g.index(g.nx - 1, j));
    change = std::max(change, std::hypot(u[2 * n] - w[2 * n], u[2 * n + 1] - w[2 * n + 1]));
    scale = std::max(scale, std::hypot(w[2 * n], w[2 * n + 1]));
  }
  if (scale == 0) return change == 0 ? Value(0.0) : Value(std::numeric_limits<double>::infinity());
  return change / scale;
}

Value crack_wave_arrival(const RunOutputs& run) {
  for (double t : run.snapshot_times()) {
    const Value c = crack_wave_change(run, t);
    if (c && *c >= kCrackWaveLevel) return t;
  }
  return std::nullopt;
}

// The measuring functions of the table below: Measure on the whole run (or, for a quantity with
// a time, from the run's series at that time), AtSnapshot at a damage snapshot the run has.

// The quantities read from the summary's crack section: a run without fracture has none of them.
using CrackMeasure = Value (*)(const RunOutputs& run, const json& crack);
template <CrackMeasure F>
Value from_crack(const RunOutputs& run, Value) {
  const json* c = crack(run);
  return c ? F(run, *c) : std::nullopt;
}

// The crack tracker's state at the snapshot.
using TrackerMeasure = Value (*)(const RunOutputs& run, const CrackState& st);
template <TrackerMeasure F>
Value at_crack(const RunOutputs& run, double time) {
  return F(run, run.crack_at(time));
}

Value lasting_branches(const RunOutputs& run, Value time) {
  if (time) return crack_series_value(run, "lasting_branches", *time);
  const json* c = crack(run);
  return c ? Value(c->at("lasting_branches").get<double>()) : Value(0.0);
}

Value side_branches(const RunOutputs&, const json& c) { return double(c.at("branch_points").size()); }
Value side_branches_at(const RunOutputs&, const CrackState& st) { return double(st.branch_points.size()); }
Value attempts(const RunOutputs&, const json& c) { return double(c.at("attempts").size()); }
Value attempts_at(const RunOutputs&, const CrackState& st) { return double(st.attempts.size()); }
Value tips_and_attempts_at(const RunOutputs&, const CrackState& st) { return double(st.tips.size() + st.attempts.size()); }
Value arrested_attempts_at(const RunOutputs& run, double time) { return double(arrested_attempts(run, run.crack_at(time))); }

Value first_branch_coordinate(const RunOutputs& run, const char* key) {
  const json* bp = first_branch(run);
  if (!bp) return std::nullopt;
  return bp->at(key).get<double>();
}
Value first_branch_x(const RunOutputs& run, const json&) { return first_branch_coordinate(run, "x"); }
Value first_branch_y(const RunOutputs& run, const json&) { return first_branch_coordinate(run, "y"); }
Value first_branch_time(const RunOutputs& run, const json&) { return first_branch_coordinate(run, "time"); }

Value branch_times_span(const RunOutputs&, const json& c) {
  const auto& bps = c.at("branch_points");
  if (bps.empty()) return std::nullopt;
  double lo = std::numeric_limits<double>::infinity(), hi = -lo;
  for (const auto& bp : bps) {
    lo = std::min(lo, bp.at("time").get<double>());
    hi = std::max(hi, bp.at("time").get<double>());
  }
  return hi - lo;
}

Value mirror_symmetry(const RunOutputs&, const json& c) {
  return c.contains("mirror_symmetry") ? number_or_null(c.at("mirror_symmetry")) : Value(1.0);
}
Value mirror_symmetry_at(const RunOutputs&, const CrackState& st) { return st.mirror_symmetry; }
Value damaged_nodes(const RunOutputs&, const json& c) {
  return c.contains("damaged_nodes") ? number_or_null(c.at("damaged_nodes")) : Value(0.0);
}
Value damaged_nodes_at(const RunOutputs&, const CrackState& st) { return double(st.damaged_nodes); }

// Without a time: at the run's last snapshot if it is at the end.
Value mirror_distance_at_end(const RunOutputs& run, Value) {
  const double end = end_time(run);
  return run.snapshot_index(end) ? mirror_distance(run, end) : std::nullopt;
}

// The lasting branch tips at the end: largest x, and the spread of their y.
Value max_tip_x(const RunOutputs&, const json& c) {
  const auto& tips = c.at("tips");
  if (tips.empty()) return std::nullopt;
  double x = -std::numeric_limits<double>::infinity();
  for (const auto& t : tips) x = std::max(x, t[0].get<double>());
  return x;
}
Value tip_spread_y(const RunOutputs&, const json& c) {
  const auto& tips = c.at("tips");
  if (tips.empty()) return std::nullopt;
  double yhi = -std::numeric_limits<double>::infinity(), ylo = -yhi;
  for (const auto& t : tips) {
    ylo = std::min(ylo, t[1].get<double>());
    yhi = std::max(yhi, t[1].get<double>());
  }
  return yhi - ylo;
}

Value crack_length(const RunOutputs& run, Value time) {
  if (time) return crack_series_value(run, "main_path_length", *time);
  const json* c = crack(run);
  if (!c || c->at("tip_path_lengths").empty()) return 0.0;
  return c->at("tip_path_lengths")[0].get<double>();
}

Value crack_start_time(const RunOutputs& run, const json&) { return crack_start(run); }
Value edge_arrival_time(const RunOutputs& run, const json&) { return edge_arrival(run); }
Value mean_speed(const RunOutputs& run, const json&) { return mean_tip_speed(run); }
Value peak_speed(const RunOutputs& run, const json&) { return peak_tip_speed(run); }

Value divergence(const RunOutputs& run, Value time) { return mirror_series_value(run, "divergence", *time); }
Value whole_field(const RunOutputs& run, Value time) { return mirror_series_value(run, "whole_field", *time); }

Value secondary_cracks(const RunOutputs&, const json& c) {
  double count = 0;
  for (const auto& bp : c.at("branch_points"))
    if (bp.value("angle", 0.0) >= kSecondaryCrackAngle) ++count;
  return count;
}
Value secondary_cracks_at(const RunOutputs&, const CrackState& st) { return double(secondary_crack_count(st, kSecondaryCrackAngle)); }
Value first_secondary_crack_time(const RunOutputs& run, const json&) {
  for (double t : run.snapshot_times())
    if (secondary_crack_count(run.crack_at(t), kSecondaryCrackAngle) > 0) return t;
  return std::nullopt;
}

// A number of `holder` (JSON null: nullopt) if it has the key.
Value optional_number(const json& holder, const char* key) {
  return holder.contains(key) ? number_or_null(holder.at(key)) : Value();
}

Value energy_balance_error(const RunOutputs& run, Value) {
  const auto& e = run.typed_summary().energies;
  return e ? number_or_null(e->at("relative_balance_error")) : Value();
}
Value horizon(const RunOutputs& run, Value) { return number_or_null(run.summary().at("derived").at("delta")); }
Value critical_stretch(const RunOutputs& run, Value) { return number_or_null(run.summary().at("derived").at("critical_stretch")); }
Value critical_traction(const RunOutputs& run, Value) {
  const auto& p = run.typed_summary().preload;
  return p ? optional_number(*p, "critical_traction") : Value();
}
Value wall_seconds(const RunOutputs& run, Value) { return run.typed_summary().wall_seconds; }
Value ns_per_bond_update(const RunOutputs& run, Value) { return run.typed_summary().ns_per_bond_update; }

Value reference_error_at(const RunOutputs& run, Value time) {
  if (!run.reference() || !run.snapshot_index(*time) || !run.reference()->snapshot_index(*time)) return std::nullopt;
  return reference_error(run, *run.reference(), *time);
}

Value max_divergence(const RunOutputs& run, Value) { return largest_in_mirror_series(run, "divergence"); }
Value max_whole_field(const RunOutputs& run, Value) { return largest_in_mirror_series(run, "whole_field"); }
Value mirror_samples(const RunOutputs& run, Value) {
  const json* m = mirror_series(run);
  return m ? Value(double(m->at("times").size())) : std::nullopt;
}
Value exact_mirror_samples(const RunOutputs& run, Value) {
  const json* m = mirror_series(run);
  if (!m) return std::nullopt;
  double count = 0;
  for (const auto& v : m->at("whole_field")) count += v.is_number() && v.get<double>() == 0.0;
  return count;
}
Value mirror_damage_first_difference(const RunOutputs& run, Value) {
  return run.typed_summary().mirror_damage_first_difference;
}

Value perturbation_epsilon_of(const RunOutputs& run, Value) { return perturbation_epsilon(run); }
Value whole_field_per_epsilon(const RunOutputs& run, Value time) {
  const Value w = mirror_series_value(run, "whole_field", *time), e = perturbation_epsilon(run);
  if (!w || !e) return std::nullopt;
  return *w / *e;
}

// The growth fit's rate or R^2 over a window of the whole-field series.
template <Window W, double GrowthFit::*Part>
Value growth(const RunOutputs& run, Value) {
  const auto window = growth_window(run, W);
  const json* m = mirror_series(run);
  if (!window || !m) return std::nullopt;
  std::vector<double> times, values;
  for (size_t k = 0; k < m->at("times").size(); ++k) {
    const double t = m->at("times")[k].get<double>();
    if (t < window->first || t > window->second || !m->at("whole_field")[k].is_number()) continue;
    times.push_back(t);
    values.push_back(m->at("whole_field")[k].get<double>());
  }
  const auto fit = fit_growth(times, values);
  if (!fit) return std::nullopt;
  return (*fit).*Part;
}

Value probe_dy(const RunOutputs& run, const char* column, double time) {
  const Value v = mirror_series_value(run, column, time);
  return v ? Value(std::abs(*v)) : v;
}
Value probe_dy_a(const RunOutputs& run, Value time) { return probe_dy(run, "uy_a", *time); }
Value probe_dy_b(const RunOutputs& run, Value time) { return probe_dy(run, "uy_b", *time); }

Value max_tip_abs_y(const RunOutputs&, const json& c) {
  Value worst;
  for (const auto& t : c.at("tips"))
    if (!worst || std::abs(t[1].get<double>()) > *worst) worst = std::abs(t[1].get<double>());
  return worst;
}
Value max_tip_abs_y_at(const RunOutputs&, const CrackState& st) {
  Value worst;
  for (const auto& t : st.tips)
    if (!worst || std::abs(t.y) > *worst) worst = std::abs(t.y);
  return worst;
}
Value branching_events(const RunOutputs&, const json& c) { return double(c.at("branch_points").size() + c.at("attempts").size()); }
Value branching_events_at(const RunOutputs&, const CrackState& st) { return double(st.branch_points.size() + st.attempts.size()); }

Value asymmetry_onset_of(const RunOutputs& run, Value) { return asymmetry_onset(run); }
Value asymmetry_onset_after_branch(const RunOutputs& run, const json&) {
  const json* bp = first_branch(run);
  const Value onset = asymmetry_onset(run);
  if (!bp || !onset) return std::nullopt;
  return *onset - bp->at("time").get<double>();
}

Value time_step(const RunOutputs& run, Value) { return run.time_step(); }
Value stable_time_step(const RunOutputs& run, Value) { return optional_number(run.summary().at("derived"), "stable_time_step"); }
Value crack_wave_change_at(const RunOutputs& run, Value time) { return crack_wave_change(run, *time); }
Value crack_wave_arrival_of(const RunOutputs& run, Value) { return crack_wave_arrival(run); }

std::vector<QuantityInfo> build() {
  using T = TimeUse;
  return {
      {"lasting_branches", "lasting branches", "", 1, T::Optional, lasting_branches, nullptr,
       "crack branches at least outputs.crack.min_branch_length long (crack tracker); at a time: from the run's crack series"},
      {"side_branches", "branch points", "", 1, T::Optional, from_crack<side_branches>, at_crack<side_branches_at>,
       "branch points, one per lasting side branch (lasting branches - 1)"},
      {"attempts", "attempts", "", 1, T::Optional, from_crack<attempts>, at_crack<attempts_at>,
       "side branches shorter than the lasting length: attempted branchings, and the young start of a branch that will last (arrested_attempts leaves those out)"},
      {"tips_and_attempts", "tips + attempts", "", 1, T::Required, nullptr, at_crack<tips_and_attempts_at>,
       "lasting branches plus attempts at a damage snapshot: 2 or more once a branching is attempted"},
      {"arrested_attempts", "arrested attempts", "", 1, T::Required, nullptr, arrested_attempts_at,
       "attempts at a damage snapshot that leave their branch more than two horizons from every lasting branch point of "
       "the finished run: branchings that stopped, not the young start of a branch that lasts"},
      {"first_branch_x", "first branch x", "mm", 1e3, T::None, from_crack<first_branch_x>, nullptr,
       "x of the earliest lasting branch point (symmetric frame, pre-crack tip at x = 0)"},
      {"first_branch_y", "first branch y", "mm", 1e3, T::None, from_crack<first_branch_y>, nullptr, "y of the earliest lasting branch point"},
      {"first_branch_time", "first branch time", "µs", 1e6, T::None, from_crack<first_branch_time>, nullptr,
       "time of the earliest lasting branch point (from when it stays within two horizons)"},
      {"branch_times_span", "branch times span", "µs", 1e6, T::None, from_crack<branch_times_span>, nullptr,
       "time between the first and the last lasting branch point"},
      {"mirror_symmetry", "mirror symmetry", "", 1, T::Optional, from_crack<mirror_symmetry>, at_crack<mirror_symmetry_at>,
       "fraction of damaged nodes (D >= threshold) whose mirror node about y = 0 is damaged too; 1 = symmetric"},
      {"damaged_nodes", "damaged nodes", "", 1, T::Optional, from_crack<damaged_nodes>, at_crack<damaged_nodes_at>, "nodes with D >= the crack threshold"},
      {"mirror_distance", "mirror distance", "mm", 1e3, T::Optional, mirror_distance_at_end, mirror_distance,
       "largest distance from the mirror image of a damaged node to the nearest damaged node (0 = symmetric): "
       "how far apart the two halves' cracks are at worst, where the mirror-symmetry score only counts exact matches; "
       "without a time, at the run's last snapshot if it is at the end"},
      {"max_tip_x", "max tip x", "mm", 1e3, T::None, from_crack<max_tip_x>, nullptr, "largest x of a lasting branch tip at the end"},
      {"tip_spread_y", "tip y spread", "mm", 1e3, T::None, from_crack<tip_spread_y>, nullptr,
       "largest minus smallest y of the lasting branch tips at the end"},
      {"crack_length", "main crack length", "mm", 1e3, T::Optional, crack_length, nullptr,
       "path length of the longest branch from the pre-crack tip"},
      {"crack_start_time", "crack start", "µs", 1e6, T::None, from_crack<crack_start_time>, nullptr, "first crack sample with damage at the pre-crack tip"},
      {"edge_arrival_time", "edge reached", "µs", 1e6, T::None, from_crack<edge_arrival_time>, nullptr,
       "first crack sample with a tip within two horizons of the right, top or bottom edge"},
      {"mean_tip_speed", "mean tip speed", "m/s", 1, T::None, from_crack<mean_speed>, nullptr,
       "growth of the main path length from crack start to edge arrival (or the end), over that time"},
      {"peak_tip_speed", "peak tip speed", "m/s", 1, T::None, from_crack<peak_speed>, nullptr,
       "largest smoothed tip speed of the main branch (outputs.crack.smoothing), from crack start to edge arrival"},
      {"divergence", "mirror-pair divergence", "", 1, T::Required, divergence, nullptr,
       "|d_y(a) + d_y(b)| / |d_y(a)| of the Table 1 probe nodes"},
      {"whole_field", "whole-field divergence", "", 1, T::Required, whole_field, nullptr,
       "max over mirror pairs of |u_y(a) + u_y(b)|, |u_x(a) - u_x(b)|, over max |u|"},
      {"secondary_cracks", "secondary cracks", "", 1, T::Optional, from_crack<secondary_cracks>, at_crack<secondary_cracks_at>,
       "lasting side branches leaving their parent at 60 degrees or more"},
      {"first_secondary_crack_time", "first secondary crack", "µs", 1e6, T::None, from_crack<first_secondary_crack_time>, nullptr,
       "earliest damage snapshot with a secondary crack"},
      {"energy_balance_error", "energy balance error", "", 1, T::None, energy_balance_error, nullptr,
       "max |kinetic + elastic + broken - external work| over max |external work|"},
      {"horizon", "horizon delta", "mm", 1e3, T::None, horizon, nullptr, "the run's horizon delta = m dx"},
      {"critical_stretch", "s0", "", 1, T::None, critical_stretch, nullptr,
       "the run's critical stretch s0 (eq. 10, or the authors' code's form), which grows as delta^-1/2"},
      {"critical_traction", "sigma_crit", "MPa", 1e-6, T::None, critical_traction, nullptr,
       "preloaded runs: the largest static traction that breaks no bond on the run's grid (its static solve); n/a for a "
       "sudden load"},
      {"wall_seconds", "wall time", "s", 1, T::None, wall_seconds, nullptr, "wall-clock time of the run"},
      {"ns_per_bond_update", "ns per bond update", "ns", 1, T::None, ns_per_bond_update, nullptr,
       "stepping time over (steps x bond entries): the cost of one bond's force, both ends counted"},
      {"reference_error", "error vs reference", "", 1, T::Required, reference_error_at, nullptr,
       "||u - u_ref||_2 / ||u_ref||_2 of the displacement snapshot against the run's reference (float128 or double-double, "
       "wider than the run; same grid, order and frame), both read in their own type and compared in float128; n/a for a "
       "reference itself",
       "n/a", RunNeeds::ReferenceDisplacement},
      {"reference_crack_distance", "crack vs reference", "mm", 1e3, T::Required, nullptr, reference_crack_distance,
       "Hausdorff distance between the damaged nodes of the run and of its reference at that time (nodes as mirror_distance "
       "counts them): how far the crack paths part; 0 = the same damaged nodes",
       "n/a", RunNeeds::ReferenceDamage},
      {"max_divergence", "max pair divergence", "", 1, T::None, max_divergence, nullptr,
       "largest mirror-pair divergence over every sample of the run (samples with d_y(a) = 0 skipped)"},
      {"max_whole_field", "max whole-field divergence", "", 1, T::None, max_whole_field, nullptr,
       "largest whole-field mirror divergence over every sample of the run; 0 = mirrored to the bit throughout"},
      {"mirror_samples", "mirror samples", "", 1, T::None, mirror_samples, nullptr, "number of mirror-pair samples (every outputs.mirror_pair.every)"},
      {"exact_mirror_samples", "exactly mirrored samples", "", 1, T::None, exact_mirror_samples, nullptr,
       "samples with whole-field divergence exactly 0: every mirror pair's displacement mirrored to the bit"},
      {"mirror_damage_first_difference", "damage first asymmetric", "µs", 1e6, T::None, mirror_damage_first_difference, nullptr,
       "first mirror-pair sample at which D(i, j) != D(i, ny-1-j) for some node, exactly; never = mirrored at every sample",
       "never"},
      {"perturbation_epsilon", "epsilon", "", 1, T::None, perturbation_epsilon_of, nullptr,
       "the run's perturbation.epsilon; n/a without a perturbation (kind none)"},
      {"whole_field_per_epsilon", "whole field / epsilon", "", 1, T::Required, whole_field_per_epsilon, nullptr,
       "whole-field mirror divergence over perturbation.epsilon: the same at every epsilon while the response is linear"},
      {"growth_before_crack", "growth before crack", "1/µs", 1e-6, T::None, growth<Window::BeforeCrack, &GrowthFit::rate>, nullptr,
       "rate r of w(t) ~ exp(r t), w the whole-field divergence, least squares on ln w over the samples before crack "
       "start (samples with w = 0 left out; n/a with fewer than 3)"},
      {"growth_straight", "growth, straight crack", "1/µs", 1e-6, T::None, growth<Window::Straight, &GrowthFit::rate>, nullptr,
       "the same fit from crack start to the first lasting branch point"},
      {"growth_after_branching", "growth after branching", "1/µs", 1e-6, T::None, growth<Window::AfterBranching, &GrowthFit::rate>, nullptr,
       "the same fit from the first lasting branch point to the end"},
      {"growth_before_crack_r2", "R² before crack", "", 1, T::None, growth<Window::BeforeCrack, &GrowthFit::r2>, nullptr, "coefficient of determination of that fit"},
      {"growth_straight_r2", "R² straight", "", 1, T::None, growth<Window::Straight, &GrowthFit::r2>, nullptr, "coefficient of determination of that fit"},
      {"growth_after_branching_r2", "R² after branching", "", 1, T::None, growth<Window::AfterBranching, &GrowthFit::r2>, nullptr, "coefficient of determination of that fit"},
      {"probe_dy_a", "|d_y(a)|", "m", 1, T::Required, probe_dy_a, nullptr,
       "|d_y| of the Table 1 probe node a (nearest outputs.mirror_pair.a), from the mirror-pair series"},
      {"probe_dy_b", "|d_y(b)|", "m", 1, T::Required, probe_dy_b, nullptr,
       "|d_y| of the probe node b (the mirror image of a), from the mirror-pair series"},
      {"max_tip_abs_y", "max tip |y|", "mm", 1e3, T::Optional, from_crack<max_tip_abs_y>, at_crack<max_tip_abs_y_at>,
       "largest |y| of a lasting branch tip (how far the crack left the crack line); at the end, or at a damage snapshot"},
      {"branching_events", "branchings + attempts", "", 1, T::Optional, from_crack<branching_events>, at_crack<branching_events_at>,
       "branch points of lasting branches plus arrested attempts: successful and attempted branchings; at the end, or at "
       "a damage snapshot"},
      {"asymmetry_onset", "paths asymmetric from", "µs", 1e6, T::None, asymmetry_onset_of, nullptr,
       "earliest damage snapshot at which the mirror distance reaches two horizons (the crack has left its mirror "
       "image); never = not at any snapshot",
       "never", RunNeeds::DamageSnapshots},
      {"asymmetry_onset_after_branch", "asymmetric after branching", "µs", 1e6, T::None, from_crack<asymmetry_onset_after_branch>, nullptr,
       "asymmetry_onset minus first_branch_time: how soon after the first lasting branching the paths part "
       "(negative: before it)",
       "n/a", RunNeeds::DamageSnapshots},
      {"time_step", "time step", "ns", 1e9, T::None, time_step, nullptr, "the run's time step dt"},
      {"stable_time_step", "stable bound", "ns", 1e9, T::None, stable_time_step, nullptr,
       "Silling-Askari stability bound of the run's grid (scene/derived.cpp)"},
      {"crack_wave_change", "crack's wave at the right edge", "", 1, T::Required, crack_wave_change_at, nullptr,
       "max over the right-edge column of |u - u_twin| over max there of |u_twin|, u_twin the run's elastic twin (no "
       "bond breaks): how much the crack's growth has changed the edge's displacement at that snapshot",
       "n/a", RunNeeds::ElasticTwinDisplacement},
      {"crack_wave_arrival", "crack's wave reaches the edge", "µs", 1e6, T::None, crack_wave_arrival_of, nullptr,
       "earliest snapshot at which crack_wave_change reaches 1 %: the crack's waves have reached the right edge",
       "never", RunNeeds::ElasticTwinDisplacement},
  };
}

}  // namespace

std::optional<GrowthFit> fit_growth(const std::vector<double>& times, const std::vector<double>& values) {
  double n = 0, st = 0, sl = 0;
  for (size_t k = 0; k < times.size(); ++k)
    if (values[k] > 0) {
      n += 1;
      st += times[k];
      sl += std::log(values[k]);
    }
  if (n < 3) return std::nullopt;
  const double mt = st / n, ml = sl / n;
  double stt = 0, stl = 0, sll = 0;
  for (size_t k = 0; k < times.size(); ++k)
    if (values[k] > 0) {
      const double dt = times[k] - mt, dl = std::log(values[k]) - ml;
      stt += dt * dt;
      stl += dt * dl;
      sll += dl * dl;
    }
  if (stt == 0) return std::nullopt;
  GrowthFit fit;
  fit.rate = stl / stt;
  fit.r2 = sll > 0 ? stl * stl / (stt * sll) : 1.0;  // ln w constant: a perfect fit of rate 0
  fit.samples = int(n);
  return fit;
}

const std::vector<QuantityInfo>& quantities() {
  static const std::vector<QuantityInfo> table = build();
  return table;
}

const QuantityInfo* find_quantity(const std::string& name) {
  for (const auto& q : quantities())
    if (q.name == name) return &q;
  return nullptr;
}

std::vector<std::string> quantity_names() {
  std::vector<std::string> out;
  for (const auto& q : quantities()) out.push_back(q.name);
  return out;
}

Value measure(const RunOutputs& run, const std::string& name, std::optional<double> time) {
  const QuantityInfo* q = find_quantity(name);
  if (!q) throw InputError("quantity", "unknown quantity '" + name + "'");
  if (time && q->at_snapshot) return run.snapshot_index(*time) ? q->at_snapshot(run, *time) : std::nullopt;
  if (q->measure) return q->measure(run, time);
  // Only at a snapshot: like every crack quantity, none on a run without fracture.
  if (!crack(run)) return std::nullopt;
  throw std::logic_error("quantity " + name + " is listed but not measured");
}

std::string display_number(double v) {
  char text[32];
  const double a = std::abs(v);
  if (v == std::floor(v) && a < 1e7) std::snprintf(text, sizeof text, "%.0f", v);
  else if (a >= 1e-3 && a < 1e5) std::snprintf(text, sizeof text, "%.4g", v);
  else std::snprintf(text, sizeof text, "%.2e", v);
  return text;
}

std::string display_microseconds(double t) { return display_number(std::round(t * 1e9) / 1e3) + " µs"; }

std::string display(const QuantityInfo& q, std::optional<double> value, bool with_unit) {
  if (!value || !std::isfinite(*value)) return q.missing;
  const std::string number = display_number(*value * q.display_scale);
  return q.unit.empty() || !with_unit ? number : number + " " + q.unit;
}

}  // namespace brittle
