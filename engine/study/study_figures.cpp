#include "study/study_figures.hpp"

#include "core/errors.hpp"
#include "io/atomic_file.hpp"
#include "render/csv_table.hpp"
#include "render/field_image.hpp"
#include "render/figures.hpp"
#include "render/png_image.hpp"
#include "study/quantities.hpp"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <limits>

namespace brittle {
namespace {

using json = nlohmann::json;
namespace fs = std::filesystem;
constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

const RunOutputs& run_of(const RunSet& runs, const std::string& name) {
  const auto it = runs.find(name);
  if (it == runs.end()) throw RunFailure("run " + name + " has no outputs to draw");
  return it->second;
}

std::string label_of(const Study& study, const std::string& run) {
  const StudyRun* r = study.run(run);
  return r && r->label != r->name ? r->name + ": " + r->label : run;
}

std::string time_tag(double t) {
  char text[32];
  std::snprintf(text, sizeof text, "%gus", std::round(t * 1e9) / 1e3);
  return text;
}

// Series of several runs on a shared time axis (times from the same dt agree exactly; the key
// is rounded to picoseconds so that they also agree as numbers).
CsvTable wide_table(const std::vector<std::string>& names, const std::vector<std::vector<double>>& times,
                    const std::vector<std::vector<double>>& values) {
  std::map<long long, std::vector<double>> rows;
  for (size_t r = 0; r < names.size(); ++r)
    for (size_t k = 0; k < times[r].size(); ++k) {
      auto& row = rows[std::llround(times[r][k] * 1e12)];
      if (row.empty()) row.assign(names.size() + 1, kNaN);
      row[0] = times[r][k];
      row[r + 1] = values[r][k];
    }
  CsvTable t;
  t.header.push_back("time_s");
  t.header.insert(t.header.end(), names.begin(), names.end());
  for (auto& [key, row] : rows) t.rows.push_back(row);
  return t;
}

std::vector<double> numbers(const json& list) {
  std::vector<double> out;
  for (const auto& v : list) out.push_back(v.is_number() ? v.get<double>() : kNaN);
  return out;
}

struct SeriesInfo {
  const char* section;  // summary section
  const char* times;    // times within it
  const char* values;
  const char* axis;     // y-axis label
  double y_scale;
};

SeriesInfo series_info(SeriesKind series) {
  switch (series) {
    case SeriesKind::TipSpeed: return {"crack", "series.times", "series.tip_speed", "tip speed of the longest branch (m/s)", 1};
    case SeriesKind::CrackLength:
      return {"crack", "series.times", "series.main_path_length", "main crack path length (mm)", 1e3};
    case SeriesKind::Divergence: return {"mirror_pair", "times", "divergence", "|d_y(a) + d_y(b)| / |d_y(a)|", 1};
    case SeriesKind::WholeField: break;
  }
  return {"mirror_pair", "times", "whole_field", "whole-field mirror divergence", 1};
}

const json& dig(const json& j, const std::string& dotted) {
  const json* node = &j;
  size_t start = 0;
  while (true) {
    const size_t dot = dotted.find('.', start);
    node = &node->at(dotted.substr(start, dot == std::string::npos ? std::string::npos : dot - start));
    if (dot == std::string::npos) return *node;
    start = dot + 1;
  }
}

struct Picked {
  std::string run;
  std::optional<double> value;
  int ties = 0;
};

// The run among spec.among with the smallest or largest spec.by; runs without a value are passed over.
Picked pick_run(const MapPanelSpec& spec, const RunSet& runs) {
  Picked best;
  for (const auto& name : spec.among) {
    const auto v = measure(run_of(runs, name), spec.by, spec.by_time);
    if (!v || !std::isfinite(*v)) continue;
    if (best.value && *v == *best.value) {
      ++best.ties;
      continue;
    }
    if (!best.value || (spec.pick == "min" ? *v < *best.value : *v > *best.value)) best = {name, v, 1};
  }
  if (!best.value) throw RunFailure("no run of the 'among' list has a value of " + spec.by + " to pick by");
  return best;
}

std::string axis_label(const QuantityColumn& c) {
  const QuantityInfo& q = *find_quantity(c.quantity);
  std::string label = c.label.empty() ? q.label : c.label;
  if (c.time) label += " at " + display_microseconds(*c.time);
  if (!q.unit.empty()) label += " (" + q.unit + ")";
  return label;
}

// The run's numerics section as its summary records the scene (stretch form, rounding, scalar).
nlohmann::json numerics_of(const RunOutputs& run) {
  return run.summary().at("scene").value("numerics", nlohmann::json::object());
}

// One point per run: its colour says the arithmetic (scalar and accumulator), its shape the
// family order and frame, so that the runs of one arithmetic read as one cloud. Runs without
// both values (or with a value a log axis cannot show) are listed in the caption instead.
RenderedFigure draw_scatter_figure(const Study& study, const StudyFigure& fig, const RunSet& runs, const std::string& dir) {
  RenderedFigure out{fig.name, fig.name + ".png", {fig.name + ".csv"}, fig.caption};
  const QuantityInfo &qx = *find_quantity(fig.x.quantity), &qy = *find_quantity(fig.y.quantity);
  // run names are letters, digits, '-', '_', '.': no quoting needed
  std::string csv = "run,x,y,colour,shape\n";
  std::vector<std::string> left_out;
  ScatterPanel panel{fig.title.empty() ? study.title : fig.title, axis_label(fig.x), axis_label(fig.y), fig.log_x, fig.log_y,
                     fig.name + ".csv", {}, {}};
  auto index_of = [](std::vector<std::string>& list, const std::string& key) {
    const auto it = std::find(list.begin(), list.end(), key);
    if (it != list.end()) return int(it - list.begin());
    list.push_back(key);
    return int(list.size()) - 1;
  };
  bool perturbed = false;
  for (const auto& name : fig.runs) {
    const RunOutputs& run = run_of(runs, name);
    const auto x = measure(run, fig.x.quantity, fig.x.time), y = measure(run, fig.y.quantity, fig.y.time);
    const bool shown = x && y && std::isfinite(*x) && std::isfinite(*y) && (!fig.log_x || *x > 0) && (!fig.log_y || *y > 0);
    if (!shown) {
      left_out.push_back("`" + name + "` (" + display(qx, x) + ", " + display(qy, y) + ")");
      continue;
    }
    const auto& sum = run.summary();
    // A perturbed run's colour names its perturbation too (perturbation.kind), so ladders of different kinds part.
    const std::string kind = sum.at("scene").value("perturbation", nlohmann::json::object()).value("kind", "none");
    perturbed = perturbed || kind != "none";
    const RunSummary& typed = run.typed_summary();
    // The stretch form and the rounding name a colour of their own only when they are not the
    // defaults, so that pages without them keep their legends.
    const nlohmann::json numerics = numerics_of(run);
    const std::string stretch = numerics.value("stretch", "difference"), rounding = numerics.value("rounding", "nearest");
    const int colour = index_of(panel.colours, typed.scalar.value_or("?") + ", " + typed.accumulator.value_or("?") +
                                                   (stretch == "difference" ? "" : ", " + stretch + " stretch") +
                                                   (rounding == "nearest" ? "" : ", " + rounding + " rounding") +
                                                   (kind == "none" ? "" : ", " + kind + " perturbation"));
    const int shape = index_of(panel.shapes, typed.order.value_or("?") + " order, " + typed.frame.value_or("?") + " frame");
    char row[200];
    std::snprintf(row, sizeof row, "%s,%.9g,%.9g,%d,%d\n", name.c_str(), *x * qx.display_scale, *y * qy.display_scale, colour,
                  shape);
    csv += row;
  }
  write_file_atomically((fs::path(dir) / (fig.name + ".csv")).string(), csv);
  draw_scatter(dir, out.image, panel);
  out.caption += (out.caption.empty() ? "" : " ") +
                 std::string("One point per run (names and values in the CSV); colour: scalar and accumulator (and the stretch form "
                             "and rounding where they are not the defaults); shape: "
                             "family order and frame.");
  if (perturbed) out.caption += " A perturbed run's colour also names its perturbation kind.";
  if (!left_out.empty()) {
    std::string list;
    for (size_t k = 0; k < left_out.size(); ++k) list += (k ? "; " : "") + left_out[k];
    out.caption += " Not drawn (no value, or zero on a log axis): " + list + ".";
  }
  return out;
}

RenderedFigure draw_maps_figure(const Study& study, const StudyFigure& fig, const RunSet& runs, const std::string& dir) {
  RenderedFigure out{fig.name, fig.name + ".png", {}, fig.caption};
  fs::create_directories(fs::path(dir) / "maps");
  std::vector<MapPanel> panels;
  const int columns = fig.columns > 0 ? fig.columns : int(fig.panels.size());
  bool has_energy = false;
  for (size_t k = 0; k < fig.panels.size(); ++k) {
    MapPanelSpec spec = fig.panels[k];
    if (!spec.pick.empty()) {
      const Picked p = pick_run(spec, runs);
      spec.run = p.run;
      const QuantityInfo& q = *find_quantity(spec.by);
      const std::string what = q.label + (spec.by_time ? " at " + display_microseconds(*spec.by_time) : "") + " = " + display(q, p.value);
      // The title keeps the panel's own label; what it was picked by goes in the caption (titles must fit a panel).
      out.caption += (out.caption.empty() ? "" : " ") + std::string("Panel ") + std::to_string(k + 1) + ": `" + p.run +
                     "`, the run with the " + (spec.pick == "min" ? "smallest " : "largest ") + what + " among " +
                     std::to_string(spec.among.size()) + " runs" +
                     (p.ties > 1 ? " (" + std::to_string(p.ties) + " tie; the first listed is drawn)" : "") + ".";
    }
    const RunOutputs& run = run_of(runs, spec.run);
    const GridShape g = run.grid();
    const bool energy = spec.field == "energy_density";
    has_energy = has_energy || energy;
    const ColourScale scale = energy ? energy_scale(run) : damage_scale();
    const std::string raw = "maps/" + spec.run + "-" + spec.field + "-" + time_tag(spec.time) + ".png";
    write_png((fs::path(dir) / raw).string(), field_image(g, run.field(spec.field, spec.time), scale));
    out.data.push_back(raw);
    MapPanel p;
    p.image = raw;
    p.width = g.nx;
    p.height = g.ny;
    p.pixel = g.dx * 1e3;
    p.x0 = g.sym_x(0) * 1e3;
    p.y0 = g.sym_y(0) * 1e3;
    p.title = (spec.label.empty() ? "" : spec.label + "  ") + label_of(study, spec.run) + ", t = " + display_microseconds(spec.time);
    p.scale = scale;
    p.colour_label = energy ? "strain energy density W (J/m^3)" : "damage D";
    // One colour bar per run of same-field panels in a row: on the last of them.
    const bool row_end = (k + 1) % size_t(columns) == 0 || k + 1 == fig.panels.size();
    p.colour_bar = row_end || fig.panels[k + 1].field != spec.field;
    const bool precrack = run.summary().at("scene").at("precrack").at("enabled").get<bool>();
    p.precrack_length = precrack ? 0.5 * g.nx * g.dx * 1e3 : 0.0;
    panels.push_back(p);
  }
  draw_maps(dir, out.image, panels, columns);
  std::string scales = "Damage D on one fixed linear scale, 0 (intact) to 1 (every bond broken), for every damage map";
  if (has_energy)
    scales += "; strain energy density W on a log scale from a tenth of the far-field sigma^2/(2E) to 1.5 E s0^2 "
              "(the energy density of a homogeneous stretch at s0)";
  out.caption += (out.caption.empty() ? "" : " ") + scales +
                 ". Black line: the pre-crack. Symmetric frame (origin at the plate centre), plate aspect kept, "
                 "one pixel per node.";
  return out;
}

RenderedFigure draw_curves_figure(const Study& study, const StudyFigure& fig, const RunSet& runs, const std::string& dir) {
  RenderedFigure out{fig.name, fig.name + ".png", {fig.name + ".csv"}, fig.caption};
  const SeriesInfo info = series_info(fig.series);
  std::vector<std::vector<double>> times, values;
  for (const auto& name : fig.runs) {
    const json& s = run_of(runs, name).summary().at(info.section);
    times.push_back(numbers(dig(s, info.times)));
    values.push_back(numbers(dig(s, info.values)));
  }
  write_csv((fs::path(dir) / (fig.name + ".csv")).string(), wide_table(fig.runs, times, values));
  CurvePanel panel{fig.title.empty() ? study.title : fig.title, "time (µs)", info.axis, fig.log_y, {}};
  for (size_t r = 0; r < fig.runs.size(); ++r)
    panel.series.push_back({label_of(study, fig.runs[r]), fig.name + ".csv", 1, int(r) + 2, 1e6, info.y_scale, false});
  // More curves than a legend can name (stochastic-rounding draws): one line type and one legend
  // entry per arithmetic (scalar and rounding), with its number of runs.
  constexpr size_t kLegendEntries = 14;
  int next_type = 1;
  if (fig.runs.size() > kLegendEntries) {
    std::vector<std::string> keys, families;
    for (const auto& name : fig.runs) {
      const nlohmann::json numerics = numerics_of(run_of(runs, name));
      keys.push_back(numerics.value("scalar", "?") + ", " +
                     (numerics.value("rounding", "nearest") == "nearest" ? "round to nearest" : "stochastic rounding"));
    }
    for (size_t r = 0; r < keys.size(); ++r) {
      auto at = std::find(families.begin(), families.end(), keys[r]);
      CurveSeries& s = panel.series[r];
      s.titled = at == families.end();
      if (s.titled) at = families.insert(families.end(), keys[r]);
      s.line_type = int(at - families.begin()) + 1;
      const long count = std::count(keys.begin(), keys.end(), keys[r]);
      if (count > 1) s.title = keys[r] + " (" + std::to_string(count) + " runs)";
    }
    next_type = int(families.size()) + 1;
  }
  if (!fig.paper.empty()) {
    std::vector<std::string> names;
    std::vector<std::vector<double>> pt, pv;
    for (const auto& ps : fig.paper) {
      names.push_back(ps.label);
      pt.push_back(paper_numbers(study.paper, ps.times, "paper.times"));
      pv.push_back(paper_numbers(study.paper, ps.values, "paper.values"));
    }
    const std::string file = fig.name + "-paper.csv";
    write_csv((fs::path(dir) / file).string(), wide_table(names, pt, pv));
    out.data.push_back(file);
    for (size_t r = 0; r < names.size(); ++r) {
      panel.series.push_back({names[r], file, 1, int(r) + 2, 1e6, info.y_scale, true});
      if (fig.runs.size() > kLegendEntries) panel.series.back().line_type = next_type++;
    }
  }
  draw_curves(dir, out.image, {panel}, 1);
  return out;
}

RenderedFigure draw_energies_figure(const Study& study, const StudyFigure& fig, const RunSet& runs, const std::string& dir) {
  RenderedFigure out{fig.name, fig.name + ".png", {}, fig.caption};
  std::vector<CurvePanel> panels;
  // Log scale: the work of the loads and the kinetic energy of the opening flanks outgrow the
  // elastic and fracture energies by orders of magnitude; |balance| on the same axis shows how
  // far below them the integrator's error stays.
  const char* columns[] = {"kinetic", "elastic", "external_work", "broken", "balance"};
  const char* titles[] = {"kinetic", "elastic", "work of the loads", "fracture (broken bonds)",
                          "|balance| = |kinetic + elastic + fracture - work|"};
  for (const auto& name : fig.runs) {
    const json& e = run_of(runs, name).typed_summary().energies.value();
    CsvTable t;
    t.header = {"time_s", "kinetic", "elastic", "external_work", "broken", "balance", "abs_balance"};
    const auto time = numbers(e.at("times"));
    std::vector<std::vector<double>> cols;
    for (const char* c : columns) cols.push_back(numbers(e.at(c)));
    for (size_t k = 0; k < time.size(); ++k) {
      std::vector<double> row{time[k]};
      for (const auto& c : cols) row.push_back(c[k]);
      row.push_back(std::abs(cols[4][k]));
      t.rows.push_back(row);
    }
    const std::string file = fig.name + "-" + name + ".csv";
    write_csv((fs::path(dir) / file).string(), t);
    out.data.push_back(file);
    CurvePanel p{label_of(study, name), "time (µs)", "energy per unit thickness (J/m)", true, {}};
    for (int c = 0; c < 5; ++c) p.series.push_back({titles[c], file, 1, c < 4 ? c + 2 : 7, 1e6, 1, false});
    panels.push_back(p);
  }
  draw_curves(dir, out.image, panels, fig.columns > 0 ? fig.columns : std::min<int>(2, int(panels.size())));
  return out;
}

RenderedFigure draw_function_figure(const Study& study, const StudyFigure& fig, const std::string& dir) {
  RenderedFigure out{fig.name, fig.name + ".png", {fig.name + ".csv"}, fig.caption};
  CsvTable t;
  t.header = {"damage", "s_crit_over_s0"};
  constexpr int kSamples = 200;  // D = 0, 0.005, ..., 1
  for (int k = 0; k <= kSamples; ++k) {
    const double d = double(k) / kSamples;
    t.rows.push_back({d, function_value(fig, d)});
  }
  write_csv((fs::path(dir) / (fig.name + ".csv")).string(), t);
  char title[160];
  std::snprintf(title, sizeof title, "eq. 11: alpha = %g, beta = %g, gamma = %g", fig.alpha, fig.beta, fig.gamma);
  CurvePanel p{fig.title.empty() ? std::string(title) : fig.title + " (" + title + ")", "damage index D",
               "s_crit(D) / s0", false, {{"s_crit / s0", fig.name + ".csv", 1, 2, 1, 1, false}}};
  // From just below 1 to just above the cap, so that the flat parts do not hide in the frame.
  p.y_min = 0.9;
  p.y_max = std::max(1.1, fig.gamma + 0.1);
  (void)study;
  draw_curves(dir, out.image, {p}, 1);
  return out;
}

}  // namespace

ColourScale damage_scale() { return {&damage_colours(), 0.0, 1.0, false}; }

ColourScale energy_scale(const RunOutputs& run) {
  const auto& scene = run.summary().at("scene");
  const double sigma = scene.at("loading").at("traction").get<double>();
  const double e = scene.at("material").at("youngs_modulus").get<double>();
  const double s0 = run.summary().at("derived").at("critical_stretch").get<double>();
  const double hi = 1.5 * e * s0 * s0;
  const double lo = sigma > 0 ? 0.1 * sigma * sigma / (2 * e) : 1e-4 * hi;
  return {&energy_colours(), lo, hi, true};
}

double function_value(const StudyFigure& fig, double x) {
  return critical_stretch_ratio(x, fig.alpha, fig.beta, fig.gamma);
}

RenderedFigure draw_figure(const Study& study, const StudyFigure& fig, const RunSet& runs, const std::string& dir) {
  fs::create_directories(dir);
  switch (fig.kind) {
    case FigureKind::Maps: return draw_maps_figure(study, fig, runs, dir);
    case FigureKind::Curves: return draw_curves_figure(study, fig, runs, dir);
    case FigureKind::Energies: return draw_energies_figure(study, fig, runs, dir);
    case FigureKind::Scatter: return draw_scatter_figure(study, fig, runs, dir);
    case FigureKind::Function: break;
  }
  return draw_function_figure(study, fig, dir);
}

}  // namespace brittle
