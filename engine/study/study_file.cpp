#include "study/study_file.hpp"

#include "core/errors.hpp"
#include "core/json_input.hpp"
#include "model/material.hpp"
#include "run/scene_hash.hpp"
#include "scene/schema.hpp"
#include "study/json_fields.hpp"
#include "study/quantities.hpp"
#include "study/same_sample_time.hpp"
#include "study/sweep.hpp"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <set>

namespace brittle {
namespace {

using json = nlohmann::json;
namespace fs = std::filesystem;

// The arithmetics a run can be measured against (a reference must carry more significand bits
// than its run: mantissa_bits, core/scalar.hpp).
bool is_reference_scalar(ScalarKind k) { return k == ScalarKind::Float128 || k == ScalarKind::DoubleDouble; }
void check_name(const std::string& name, const std::string& key, const std::string& where) {
  bool ok = !name.empty() && name.find("..") == std::string::npos;
  for (char c : name) ok = ok && (std::isalnum(static_cast<unsigned char>(c)) || c == '_' || c == '-' || c == '.');
  if (!ok)
    throw InputError(key, "'" + name + "' may use only letters, digits, '_', '-' and '.' (it names files) in " + where);
}

// A scene value as a match names it: what `--set KEY=VALUE` would make of the value's text.
json as_scene_value(const json& v) {
  if (!v.is_string()) return v;
  json parsed = json::parse(v.get<std::string>(), nullptr, false);
  return parsed.is_discarded() ? v : parsed;
}

const json* lookup(const json& doc, const std::string& dotted) {
  const json* node = &doc;
  size_t start = 0;
  for (;;) {
    const size_t dot = dotted.find('.', start);
    const std::string part = dotted.substr(start, dot == std::string::npos ? std::string::npos : dot - start);
    if (!node->is_object() || !node->contains(part)) return nullptr;
    node = &node->at(part);
    if (dot == std::string::npos) return node;
    start = dot + 1;
  }
}

const std::vector<std::string> kMapFields = {"damage", "energy_density"};
const std::vector<std::string> kFunctions = {"critical_stretch_ratio"};

class Loader {
 public:
  Loader(const std::string& path, const Overrides& overrides) {
    s_.file = path;
    s_.directory = fs::path(path).parent_path().string();
    s_.overrides = overrides;
    where_ = path;
  }

  Study load() {
    for (const auto& [key, value] : s_.overrides)
      if (!find_key(key)) {
        std::vector<std::string> keys;
        for (const auto& k : scene_schema()) keys.push_back(k.path);
        throw InputError("--set " + key, "unknown scene key; " + did_you_mean(key, keys));
      }
    const json doc = read_json_input(s_.file, "study");
    const JsonFields top(doc, "",
                         {"name", "title", "description", "order", "discussion", "paper", "claims_from", "set", "names", "runs",
                          "groups", "tables", "figures"},
                         where_);
    s_.name = top.text("name");
    check_name(s_.name, "name", where_);
    s_.title = top.text("title");
    s_.description = top.text_or("description", "");
    s_.order = top.integer_or("order", 0);
    s_.discussion = top.texts_or("discussion");
    load_runs(doc);
    load_groups(top);
    load_figures(top);
    load_tables(top);
    load_paper(top);
    return std::move(s_);
  }

 private:
  std::string relative(const std::string& p) const { return (fs::path(s_.directory) / p).lexically_normal().string(); }

  const StudyRun& run_named(const std::string& name, const std::string& key) const {
    if (const StudyRun* r = s_.run(name)) return *r;
    std::vector<std::string> names;
    for (const auto& r : s_.runs) names.push_back(r.name);
    throw InputError(key, "unknown run '" + name + "'" + (names.empty() ? " (this study has no runs)" : "; " + did_you_mean(name, names)) +
                              " in " + where_);
  }

  // A list of run names in which a group's name stands for its runs.
  std::vector<std::string> run_list(const JsonFields& f, const std::string& key) const {
    std::vector<std::string> out;
    const std::vector<std::string> names = f.texts_or(key);
    for (size_t k = 0; k < names.size(); ++k) {
      const auto g = s_.groups.find(names[k]);
      if (g != s_.groups.end()) {
        out.insert(out.end(), g->second.begin(), g->second.end());
        continue;
      }
      if (!s_.run(names[k])) {
        std::vector<std::string> known;
        for (const auto& r : s_.runs) known.push_back(r.name);
        for (const auto& [group, runs] : s_.groups) known.push_back(group);
        throw InputError(element_path(f.path(key), k), "unknown run or group '" + names[k] + "'" +
                                                           (known.empty() ? " (this study has no runs)" : "; " + did_you_mean(names[k], known)) +
                                                           " in " + where_);
      }
      out.push_back(names[k]);
    }
    return out;
  }

  static std::string times_list(const std::vector<double>& times) {
    std::string out;
    for (double t : times) out += (out.empty() ? "" : ", ") + display_number(t * 1e6);
    return out + " us";
  }

  void check_snapshot(const StudyRun& r, double time, const std::string& key) const {
    const auto& snaps = r.scene.scene.outputs.snapshots;
    const double dt = r.scene.scene.numerics.time_step;
    for (double t : snaps)
      if (same_sample_time(t, time, dt)) return;
    throw InputError(key, "run '" + r.name + "' has no snapshot at " + display_number(time * 1e6) + " us (its snapshots: " +
                              (snaps.empty() ? std::string("none") : times_list(snaps)) + ") in " + where_);
  }

  // A quantity used on a run, optionally at a time: known, time as the quantity needs it,
  // snapshot present if it reads one.
  void check_quantity(const std::string& run, const std::string& quantity, std::optional<double> time,
                      const std::string& key) const {
    const StudyRun& r = run_named(run, key);
    const QuantityInfo* q = find_quantity(quantity);
    if (!q) throw InputError(key, "unknown quantity '" + quantity + "'; " + did_you_mean(quantity, quantity_names()) + " in " + where_);
    if (q->time == TimeUse::None && time)
      throw InputError(key, "quantity '" + quantity + "' is a property of the whole run and takes no time, in " + where_);
    if (q->time == TimeUse::Required && !time)
      throw InputError(key, "quantity '" + quantity + "' needs a time (s), in " + where_);
    if (time && !(*time > 0 && *time <= r.scene.scene.time.end * (1 + 1e-12)))
      throw InputError(key, "time " + display_number(*time) + " s is outside run '" + run + "' (0, " +
                                display_number(r.scene.scene.time.end) + "] s, in " + where_);
    if (time && q->at_snapshot) check_snapshot(r, *time, key);
    if (q->needs == RunNeeds::DamageSnapshots) {
      if (r.scene.scene.outputs.snapshots.empty() || !r.scene.scene.wants_field(Field::Damage))
        throw InputError(key, "quantity '" + quantity + "' reads the damage snapshots of run '" + run +
                                  "', which has none (add snapshots and 'damage' to its outputs), in " + where_);
    }
    if (q->needs == RunNeeds::ElasticTwinDisplacement) {
      if (r.elastic_twin.empty())
        throw InputError(key, "quantity '" + quantity + "' needs run '" + run + "' to name an \"elastic_twin\" run, in " + where_);
      const StudyRun& twin = run_named(r.elastic_twin, key);
      for (const StudyRun* x : {&r, &twin}) {
        if (time) check_snapshot(*x, *time, key);
        if (!x->scene.scene.wants_field(Field::Displacement))
          throw InputError(key, "run '" + x->name + "' does not write 'displacement' (add it to its outputs.fields), in " + where_);
      }
      if (!time)
        for (double t : r.scene.scene.outputs.snapshots) check_snapshot(twin, t, key);
    }
    if (q->needs == RunNeeds::ReferenceDisplacement || q->needs == RunNeeds::ReferenceDamage) {
      if (r.reference.empty()) {
        if (is_reference_scalar(r.scene.scene.numerics.scalar)) return;  // a reference itself: shown as n/a
        throw InputError(key, "quantity '" + quantity + "' needs run '" + run + "' to name a \"reference\" run, in " + where_);
      }
      const Field field = q->needs == RunNeeds::ReferenceDisplacement ? Field::Displacement : Field::Damage;
      for (const StudyRun* x : {&r, &run_named(r.reference, key)}) {
        check_snapshot(*x, *time, key);
        if (!x->scene.scene.wants_field(field))
          throw InputError(key, "run '" + x->name + "' does not write '" + (field == Field::Displacement ? "displacement" : "damage") +
                                    "' (add it to its outputs.fields), in " + where_);
      }
    }
  }

  void load_runs(const json& doc) {
    const std::vector<RunEntry> entries = expand_runs(doc, where_);
    for (const RunEntry& e : entries) {
      StudyRun r;
      r.name = e.name;
      check_name(r.name, e.path + ".name", where_);
      r.label = e.label;
      r.reference = e.reference;
      r.elastic_twin = e.elastic_twin;
      r.ranks = e.ranks;
      r.scene_file = relative(e.scene);
      if (!fs::is_regular_file(r.scene_file))
        throw InputError(e.path + ".scene", "scene file '" + r.scene_file +
                                                "' does not exist (scene paths are relative to the study file) in " + where_);
      r.sets = e.sets;
      Overrides overrides{{"name", r.name}};
      for (const auto& set : r.sets) overrides.push_back(parse_override(set));
      overrides.insert(overrides.end(), s_.overrides.begin(), s_.overrides.end());
      try {
        r.scene = load_scene_file(r.scene_file, overrides);
      } catch (const InputError& x) {
        throw InputError(e.path + " (\"" + r.name + "\", scene " + r.scene_file + ")", x.what());
      }
      r.scene_sha256 = scene_sha256(r.scene);
      s_.runs.push_back(std::move(r));
    }
    for (size_t i = 0; i < s_.runs.size(); ++i) {
      check_reference(s_.runs[i], entries[i].path + ".reference");
      check_elastic_twin(s_.runs[i], entries[i].path + ".elastic_twin");
    }
  }

  // An elastic twin is another run of this study with the same scene except that no bond ever
  // breaks (fracture.model = none): the difference of the two displacement fields is then what
  // the crack's growth did, the waves it sends out included.
  void check_elastic_twin(const StudyRun& r, const std::string& key) const {
    if (r.elastic_twin.empty()) return;
    if (r.elastic_twin == r.name) throw InputError(key, "run '" + r.name + "' cannot be its own elastic twin, in " + where_);
    const StudyRun& twin = run_named(r.elastic_twin, key);
    const Scene &a = r.scene.scene, &b = twin.scene.scene;
    if (b.fracture.model != FractureModel::None)
      throw InputError(key, "elastic twin '" + twin.name + "' must set fracture.model = none, in " + where_);
    std::string differs;
    if (a.grid.nx != b.grid.nx || a.grid.ny != b.grid.ny) differs = "grid";
    else if (a.grid.frame != b.grid.frame) differs = "grid.frame";
    else if (a.grid.horizon_factor != b.grid.horizon_factor) differs = "grid.horizon_factor";
    else if (a.numerics.time_step != b.numerics.time_step) differs = "numerics.time_step";
    else if (a.numerics.scalar != b.numerics.scalar) differs = "numerics.scalar";
    else if (a.loading.traction != b.loading.traction) differs = "loading.traction";
    if (!differs.empty())
      throw InputError(key, "elastic twin '" + twin.name + "' differs from run '" + r.name + "' in " + differs +
                                "; a twin must be the same scene with fracture.model = none, in " + where_);
  }

  // "groups": {"NAME": [RUN | {SCENE_KEY: VALUE | [VALUES], ...}, ...]}: named lists of runs that
  // tables, figures and claims name instead of listing runs; an object stands for every run whose
  // resolved scene (as the study file writes it) has those values, in the order of the runs.
  void load_groups(const JsonFields& top) {
    if (!top.has("groups")) return;
    const json& groups = top.at("groups");
    if (!groups.is_object()) top.fail("groups", "expected an object from group name to its list of runs");
    for (auto it = groups.begin(); it != groups.end(); ++it) {
      const std::string path = "groups." + it.key();
      check_name(it.key(), path, where_);
      if (s_.run(it.key())) throw InputError(path, "a run has this name; a group needs a name of its own, in " + where_);
      if (!it->is_array() || it->empty()) throw InputError(path, "expected a non-empty list of runs and selections, in " + where_);
      std::vector<std::string> runs;
      for (size_t k = 0; k < it->size(); ++k) {
        const std::string item_path = element_path(path, k);
        const json& item = (*it)[k];
        std::vector<std::string> more;
        if (item.is_string()) more.push_back(run_named(item.get<std::string>(), item_path).name);
        else if (item.is_object()) more = selection(item, item_path);
        else throw InputError(item_path, "expected a run name or an object of scene keys and values, in " + where_);
        for (const auto& name : more) {
          if (std::find(runs.begin(), runs.end(), name) != runs.end())
            throw InputError(item_path, "run '" + name + "' is already in the group, in " + where_);
          runs.push_back(name);
        }
      }
      s_.groups[it.key()] = runs;
    }
  }

  // Run k's resolved scene as the study file writes it: without the study-level --set, so that a
  // group stands for the same runs whatever the command line overrides (make quick's grid).
  const json& scene_as_written(size_t k) const {
    if (s_.overrides.empty()) return s_.runs[k].scene.resolved;
    if (as_written_.empty())
      for (const auto& r : s_.runs) {
        Overrides overrides{{"name", r.name}};
        for (const auto& set : r.sets) overrides.push_back(parse_override(set));
        try {
          as_written_.push_back(load_scene_file(r.scene_file, overrides).resolved);
        } catch (const InputError& x) {  // valid only with the command line's --set
          throw InputError("groups", "run '" + r.name + "' as the study file writes it (without --set): " + x.what() + ", in " + where_);
        }
      }
    return as_written_[k];
  }

  // The runs whose resolved scenes (as the study file writes them) take, for each key, one of the
  // values listed.
  std::vector<std::string> selection(const json& item, const std::string& path) const {
    if (item.empty()) throw InputError(path, "expected scene keys and the values to select, such as {\"grid.nx\": 404}, in " + where_);
    for (auto it = item.begin(); it != item.end(); ++it)
      if (!find_key(it.key())) {
        std::vector<std::string> keys;
        for (const auto& k : scene_schema()) keys.push_back(k.path);
        throw InputError(path + "." + it.key(), "unknown scene key; " + did_you_mean(it.key(), keys) + " in " + where_);
      }
    std::vector<std::string> out;
    for (size_t k = 0; k < s_.runs.size(); ++k) {
      const StudyRun& r = s_.runs[k];
      bool all = true;
      for (auto it = item.begin(); it != item.end() && all; ++it) {
        const json* have = lookup(scene_as_written(k), it.key());
        const json wanted = it->is_array() ? *it : json::array({*it});
        all = have && std::any_of(wanted.begin(), wanted.end(), [&](const json& w) { return as_scene_value(w) == *have; });
      }
      if (all) out.push_back(r.name);
    }
    if (out.empty()) throw InputError(path, "selects no run (no run's resolved scene has these values), in " + where_);
    return out;
  }

  // A reference is another run of this study, in float128 or double-double and wider than the
  // run, on the same grid, order and frame: the same computation in a wider type, so the
  // difference is the run's round-off.
  void check_reference(const StudyRun& r, const std::string& key) const {
    if (r.reference.empty()) return;
    if (r.reference == r.name) throw InputError(key, "run '" + r.name + "' cannot be its own reference, in " + where_);
    const StudyRun& ref = run_named(r.reference, key);
    const Scene &a = r.scene.scene, &b = ref.scene.scene;
    if (!is_reference_scalar(b.numerics.scalar))
      throw InputError(key, "reference '" + ref.name + "' computes in " + scalar_name(b.numerics.scalar) +
                                "; a reference must be a float128 or double-double run, in " + where_);
    if (mantissa_bits(a.numerics.scalar) >= mantissa_bits(b.numerics.scalar))
      throw InputError(key, "run '" + r.name + "' computes in " + scalar_name(a.numerics.scalar) + ", as wide as its reference '" +
                                ref.name + "' (" + scalar_name(b.numerics.scalar) + ") or wider; a reference must be wider, in " + where_);
    std::string differs;
    if (a.grid.nx != b.grid.nx || a.grid.ny != b.grid.ny) differs = "grid";
    else if (a.grid.frame != b.grid.frame) differs = "grid.frame";
    else if (a.numerics.order != b.numerics.order) differs = "numerics.order";
    if (!differs.empty())
      throw InputError(key, "reference '" + ref.name + "' differs from run '" + r.name + "' in " + differs +
                                "; a reference must be the same scene in a wider type, in " + where_);
  }

  void load_figures(const JsonFields& top) {
    const json& figures = top.array_or_empty("figures");
    for (size_t i = 0; i < figures.size(); ++i) {
      const std::string path = element_path("figures", i);
      const JsonFields f(figures[i], path,
                         {"name", "kind", "title", "caption", "columns", "panels", "field", "series", "runs", "log_y",
                          "paper", "function", "parameters", "x", "y", "log_x"},
                         where_);
      StudyFigure fig;
      fig.name = f.text("name");
      check_name(fig.name, f.path("name"), where_);
      if (s_.figure(fig.name)) f.fail("name", "duplicate figure name '" + fig.name + "' (it names the image file)");
      fig.kind = f.choice("kind", figure_kinds(), "figure kind");
      fig.title = f.text_or("title", "");
      fig.caption = f.text_or("caption", "");
      fig.columns = f.integer_or("columns", 0);
      if (fig.columns < 0) f.fail("columns", "must be >= 0");
      using K = FigureKind;
      // Keys only some kinds take: "only 'curves' and 'scatter' figures take this key" otherwise.
      auto only_for = [&](std::initializer_list<const char*> keys, std::initializer_list<K> kinds) {
        std::string names;
        size_t k = 0;
        for (K kind : kinds)
          names += (k++ == 0 ? "" : k == kinds.size() ? " and " : ", ") + ("'" + name_of(figure_kinds(), kind) + "'");
        for (const char* key : keys)
          if (f.has(key) && std::find(kinds.begin(), kinds.end(), fig.kind) == kinds.end())
            f.fail(key, "only " + names + " figures take this key");
      };
      only_for({"panels", "field"}, {K::Maps});
      only_for({"series", "paper"}, {K::Curves});
      only_for({"x", "y", "log_x"}, {K::Scatter});
      only_for({"log_y"}, {K::Curves, K::Scatter});
      only_for({"function", "parameters"}, {K::Function});
      only_for({"runs"}, {K::Curves, K::Energies, K::Scatter});
      switch (fig.kind) {
        case K::Maps: load_maps(f, fig); break;
        case K::Curves:
        case K::Energies: load_curve_runs(f, fig); break;
        case K::Function: load_function(f, fig); break;
        case K::Scatter: load_scatter(f, fig); break;
      }
      s_.figures.push_back(std::move(fig));
    }
  }

  void load_maps(const JsonFields& f, StudyFigure& fig) {
    const std::string default_field = f.text_or("field", "damage");
    const json& panels = f.array("panels");
    if (panels.empty()) f.fail("panels", "a maps figure needs at least one panel");
    for (size_t k = 0; k < panels.size(); ++k) {
      const std::string path = element_path(f.path("panels"), k);
      const JsonFields p(panels[k], path, {"run", "time", "field", "label", "pick", "among", "by", "by_time"}, where_);
      MapPanelSpec spec;
      spec.time = p.number("time");
      spec.field = p.text_or("field", default_field);
      if (std::find(kMapFields.begin(), kMapFields.end(), spec.field) == kMapFields.end())
        p.fail("field", "cannot draw '" + spec.field + "'; " + did_you_mean(spec.field, kMapFields));
      const Field wanted = spec.field == "damage" ? Field::Damage : Field::EnergyDensity;
      std::vector<std::string> candidates;
      if (p.has("pick")) {
        if (p.has("run")) p.fail("run", "give either 'run' or 'pick' (with 'among' and 'by'), not both");
        spec.pick = p.text("pick");
        if (spec.pick != "min" && spec.pick != "max") p.fail("pick", "allowed: min or max (of 'by' among the runs of 'among')");
        spec.among = run_list(p, "among");
        if (spec.among.empty()) p.fail("among", "expected a non-empty list of run names");
        spec.by = p.text("by");
        spec.by_time = p.number_if("by_time");
        for (size_t c = 0; c < spec.among.size(); ++c) check_quantity(spec.among[c], spec.by, spec.by_time, element_path(p.path("among"), c));
        candidates = spec.among;
      } else {
        for (const char* key : {"among", "by", "by_time"})
          if (p.has(key)) p.fail(key, "only a panel with 'pick' takes this key");
        spec.run = p.text("run");
        candidates = {spec.run};
      }
      for (const auto& name : candidates) {
        const StudyRun& r = run_named(name, p.path(spec.pick.empty() ? "run" : "among"));
        check_snapshot(r, spec.time, p.path("time"));
        if (!r.scene.scene.wants_field(wanted))
          p.fail("field", "run '" + r.name + "' does not write '" + spec.field + "' (add it to its outputs.fields)");
      }
      spec.label = p.text_or("label", "");
      fig.panels.push_back(spec);
    }
  }

  void load_curve_runs(const JsonFields& f, StudyFigure& fig) {
    fig.runs = run_list(f, "runs");
    if (fig.runs.empty()) f.fail("runs", "expected a non-empty list of run names");
    if (fig.kind == FigureKind::Curves) {
      fig.series = f.choice("series", series_kinds(), "series");
      fig.log_y = f.flag_or("log_y", false);
      const json& paper = f.array_or_empty("paper");
      for (size_t k = 0; k < paper.size(); ++k) {
        const JsonFields p(paper[k], element_path(f.path("paper"), k), {"label", "times", "values"}, where_);
        fig.paper.push_back({p.text("label"), p.text("times"), p.text("values")});
      }
    }
    for (size_t k = 0; k < fig.runs.size(); ++k) {
      const std::string key = element_path(f.path("runs"), k);
      const Scene& sc = run_named(fig.runs[k], key).scene.scene;
      if (fig.kind == FigureKind::Energies && !(sc.outputs.energies.every > 0))
        throw InputError(key, "run '" + fig.runs[k] + "' records no energies (outputs.energies.every = 0), in " + where_);
      const bool curves = fig.kind == FigureKind::Curves;
      if (curves && (fig.series == SeriesKind::Divergence || fig.series == SeriesKind::WholeField) &&
          !sc.outputs.mirror_pair.enabled)
        throw InputError(key, "run '" + fig.runs[k] + "' records no mirror pair (outputs.mirror_pair.enabled = false), in " + where_);
      if (curves && (fig.series == SeriesKind::TipSpeed || fig.series == SeriesKind::CrackLength) && !sc.has_fracture())
        throw InputError(key, "run '" + fig.runs[k] + "' has no fracture (fracture.model = none), in " + where_);
    }
  }

  QuantityColumn axis_quantity(const JsonFields& f, const char* key) const {
    const JsonFields a(f.at(key), f.path(key), {"quantity", "time", "label"}, where_);
    return {a.text("quantity"), a.number_if("time"), a.text_or("label", "")};
  }

  void load_scatter(const JsonFields& f, StudyFigure& fig) {
    fig.runs = run_list(f, "runs");
    if (fig.runs.empty()) f.fail("runs", "expected a non-empty list of run names");
    fig.x = axis_quantity(f, "x");
    fig.y = axis_quantity(f, "y");
    fig.log_x = f.flag_or("log_x", false);
    fig.log_y = f.flag_or("log_y", false);
    for (size_t k = 0; k < fig.runs.size(); ++k) {
      check_quantity(fig.runs[k], fig.x.quantity, fig.x.time, f.path("x"));
      check_quantity(fig.runs[k], fig.y.quantity, fig.y.time, f.path("y"));
    }
  }

  void load_function(const JsonFields& f, StudyFigure& fig) {
    fig.function = f.text("function");
    if (std::find(kFunctions.begin(), kFunctions.end(), fig.function) == kFunctions.end())
      f.fail("function", "unknown function '" + fig.function + "'; " + did_you_mean(fig.function, kFunctions));
    const JsonFields p(f.at("parameters"), f.path("parameters"), {"alpha", "beta", "gamma"}, where_);
    fig.alpha = p.number("alpha");
    fig.beta = p.number("beta");
    fig.gamma = p.number("gamma");
    if (!(fig.alpha >= 0 && fig.alpha < 1)) p.fail("alpha", "allowed: 0 <= alpha < 1 (as fracture.alpha)");
    if (!(fig.beta >= 0)) p.fail("beta", "allowed: beta >= 0 (as fracture.beta)");
    if (!(fig.gamma >= 1)) p.fail("gamma", "allowed: gamma >= 1 (as fracture.gamma)");
  }

  void load_tables(const JsonFields& top) {
    const json& tables = top.array_or_empty("tables");
    for (size_t i = 0; i < tables.size(); ++i) {
      const std::string path = element_path("tables", i);
      const JsonFields f(tables[i], path,
                         {"kind", "title", "runs", "quantities", "times", "columns", "baseline", "quantity", "paper", "factor", "rows"},
                         where_);
      StudyTable t;
      t.kind = f.choice("kind", table_kinds(), "table kind");
      t.title = f.text_or("title", "");
      if (t.kind != TableKind::Runs && f.has("baseline")) f.fail("baseline", "only 'runs' tables take this key");
      if (t.kind != TableKind::VersusPaper)
        for (const char* k : {"quantity", "paper", "factor"})
          if (f.has(k)) f.fail(k, "only 'versus_paper' tables take this key");
      if (t.kind != TableKind::Pivot && t.kind != TableKind::Spread && t.kind != TableKind::Digits && f.has("rows"))
        f.fail("rows", "only 'pivot', 'spread' and 'digits' tables take this key");
      if (t.kind == TableKind::VersusPaper) {
        load_versus_paper(f, t);
      } else if (t.kind == TableKind::Pivot) {
        load_pivot(f, t);
      } else if (t.kind == TableKind::Spread || t.kind == TableKind::Digits) {
        load_spread(f, t);
      } else if (t.kind == TableKind::Runs) {
        t.runs = run_list(f, "runs");
        if (t.runs.empty())
          for (const auto& r : s_.runs) t.runs.push_back(r.name);
        t.quantities = quantity_columns(f);
        for (size_t k = 0; k < t.quantities.size(); ++k)
          for (const auto& run : t.runs)
            check_quantity(run, t.quantities[k].quantity, t.quantities[k].time, element_path(f.path("quantities"), k));
        t.baseline = f.text_or("baseline", "");
        if (!t.baseline.empty()) run_named(t.baseline, f.path("baseline"));
        if (f.has("times") || f.has("columns")) f.fail(f.has("times") ? "times" : "columns", "only 'at_times' tables take this key");
      } else {
        t.times = f.numbers("times");
        const json& cols = f.array("columns");
        for (size_t k = 0; k < cols.size(); ++k) {
          const std::string key = element_path(f.path("columns"), k);
          const JsonFields c(cols[k], key, {"label", "run", "quantity", "paper"}, where_);
          StudyTable::Column col{c.text("label"), c.text_or("run", ""), c.text_or("quantity", ""), c.text_or("paper", "")};
          if (col.paper.empty() == col.run.empty()) c.fail("run", "give either 'run' and 'quantity', or 'paper'");
          if (!col.run.empty())
            for (double t : t.times) check_quantity(col.run, col.quantity, t, key);
          t.columns.push_back(col);
        }
        if (f.has("runs") || f.has("quantities")) f.fail(f.has("runs") ? "runs" : "quantities", "only 'runs' tables take this key");
      }
      s_.tables.push_back(std::move(t));
    }
  }

  // A "quantities" list: names, or {"quantity", "time", "label"} objects.
  std::vector<QuantityColumn> quantity_columns(const JsonFields& f) const {
    std::vector<QuantityColumn> out;
    const json& qs = f.array("quantities");
    for (size_t k = 0; k < qs.size(); ++k) {
      QuantityColumn c;
      if (qs[k].is_string()) {
        c.quantity = qs[k].get<std::string>();
      } else {
        const JsonFields q(qs[k], element_path(f.path("quantities"), k), {"quantity", "time", "label"}, where_);
        c.quantity = q.text("quantity");
        c.time = q.number_if("time");
        c.label = q.text_or("label", "");
      }
      out.push_back(c);
    }
    return out;
  }

  void load_pivot(const JsonFields& f, StudyTable& t) {
    for (const char* k : {"runs", "times", "baseline"})
      if (f.has(k)) f.fail(k, "a pivot table names its runs in 'rows'");
    t.headings = f.texts_or("columns");
    if (t.headings.empty()) f.fail("columns", "expected a non-empty list of column headings");
    t.quantities = quantity_columns(f);
    if (t.quantities.empty()) f.fail("quantities", "expected at least one quantity per cell");
    const json& rows = f.array("rows");
    if (rows.empty()) f.fail("rows", "expected at least one row");
    for (size_t r = 0; r < rows.size(); ++r) {
      const JsonFields row(rows[r], element_path(f.path("rows"), r), {"label", "runs"}, where_);
      StudyTable::PivotRow pr{row.text("label"), row.texts_or("runs")};
      if (pr.runs.size() != t.headings.size())
        row.fail("runs", "has " + std::to_string(pr.runs.size()) + " runs for " + std::to_string(t.headings.size()) +
                             " columns (\"\" for a cell without a run)");
      for (size_t c = 0; c < pr.runs.size(); ++c) {
        if (pr.runs[c].empty()) continue;
        for (const auto& q : t.quantities) check_quantity(pr.runs[c], q.quantity, q.time, element_path(row.path("runs"), c));
      }
      t.pivot_rows.push_back(std::move(pr));
    }
  }

  void load_spread(const JsonFields& f, StudyTable& t) {
    for (const char* k : {"runs", "times", "baseline", "columns"})
      if (f.has(k)) f.fail(k, "a spread or digits table names its runs in 'rows'");
    t.quantities = quantity_columns(f);
    if (t.quantities.empty()) f.fail("quantities", "expected at least one quantity");
    const json& rows = f.array("rows");
    if (rows.empty()) f.fail("rows", "expected at least one row");
    for (size_t r = 0; r < rows.size(); ++r) {
      const JsonFields row(rows[r], element_path(f.path("rows"), r), {"label", "runs"}, where_);
      StudyTable::PivotRow pr{row.text("label"), run_list(row, "runs")};
      if (pr.runs.empty()) row.fail("runs", "expected at least one run or group");
      for (const auto& run : pr.runs)
        for (const auto& q : t.quantities) check_quantity(run, q.quantity, q.time, row.path("runs"));
      t.pivot_rows.push_back(std::move(pr));
    }
  }

  void load_versus_paper(const JsonFields& f, StudyTable& t) {
    t.quantity = f.text("quantity");
    t.times = f.numbers("times");
    t.runs = run_list(f, "runs");
    if (t.runs.empty())
      for (const auto& r : s_.runs) t.runs.push_back(r.name);
    for (size_t k = 0; k < t.runs.size(); ++k)
      for (double time : t.times) check_quantity(t.runs[k], t.quantity, time, element_path(f.path("runs"), k));
    const json& paper = f.at("paper");
    if (!paper.is_object() || paper.empty())
      f.fail("paper", "expected an object from frame name (symmetric, biased) to a path into the paper section");
    for (auto it = paper.begin(); it != paper.end(); ++it) {
      if (!value_named(frame_names(), it.key()))
        throw InputError(f.path("paper") + "." + it.key(), "unknown frame; " + did_you_mean(it.key(), names_of(frame_names())) +
                                                            " in " + where_);
      if (!it->is_string()) throw InputError(f.path("paper") + "." + it.key(), "expected a path such as \"data.divergence.symmetric\"");
      t.paper_by_frame.push_back({it.key(), it->get<std::string>()});
    }
    for (size_t k = 0; k < t.runs.size(); ++k) {
      const std::string frame = frame_name(s_.run(t.runs[k])->scene.scene.grid.frame);
      bool found = false;
      for (const auto& [fr, path] : t.paper_by_frame) found = found || fr == frame;
      if (!found)
        throw InputError(element_path(f.path("runs"), k), "run '" + t.runs[k] + "' is in the " + frame +
                                                              " frame and the table's paper has no such column, in " + where_);
    }
    t.factor = f.has("factor") ? f.number("factor") : 10.0;
    if (!(t.factor > 1)) f.fail("factor", "allowed: a number > 1");
  }

  // Another section's claims evaluated on this study's runs, as another configuration of their
  // statements: every claim of the section whose runs are all mapped.
  void load_claims_from(const JsonFields& top, const json& doc, const std::vector<Claim>& all) {
    const json& list = top.array_or_empty("claims_from");
    for (size_t i = 0; i < list.size(); ++i) {
      const JsonFields f(list[i], element_path("claims_from", i), {"section", "configuration", "runs"}, where_);
      const std::string section = f.text("section");
      if (!doc.contains(section) || !doc.at(section).is_object())
        f.fail("section", "'" + s_.paper_file + "' has no section '" + section + "'");
      const std::string configuration = f.text("configuration");
      if (!valid_configuration(configuration))
        f.fail("configuration", "'" + configuration + "' may use only lower-case letters, digits, '_' and '-'");
      const json& runs = f.at("runs");
      if (!runs.is_object() || runs.empty()) f.fail("runs", "expected an object from the section's run names to this study's runs");
      std::map<std::string, std::string> mapping;
      for (auto it = runs.begin(); it != runs.end(); ++it) {
        const std::string key = f.path("runs") + "." + it.key();
        if (!it->is_string()) throw InputError(key, "expected the name of one of this study's runs, in " + where_);
        run_named(it->get<std::string>(), key);
        mapping[it.key()] = it->get<std::string>();
      }
      int taken = 0;
      for (const auto& c : all) {
        if (c.section != section) continue;
        const auto reads = claim_runs(c);
        bool mapped = !reads.empty();
        for (const auto& r : reads) mapped = mapped && mapping.count(r);
        if (!mapped) continue;
        Claim borrowed = with_runs(c, mapping, configuration);
        for (const auto& other : s_.claims)
          if (other.key() == borrowed.key())
            f.fail("configuration", "claim '" + borrowed.key() + "' is evaluated twice in this study");
        s_.claims.push_back(std::move(borrowed));
        ++taken;
      }
      if (taken == 0) f.fail("runs", "no claim of section '" + section + "' has all its runs mapped");
    }
  }

  void load_paper(const JsonFields& top) {
    if (!top.has("paper")) {
      if (top.has("claims_from")) top.fail("claims_from", "needs the study's 'paper' file");
      return;
    }
    const JsonFields p(top.at("paper"), "paper", {"file", "section"}, where_);
    s_.paper_file = relative(p.text("file"));
    s_.paper_section = p.text_or("section", "");
    const json doc = read_json_input(s_.paper_file, "paper.file");
    const std::string paper_where = s_.paper_file;
    const std::vector<Claim> all = parse_paper_claims(doc, paper_where);  // the links between sections, checked
    if (!s_.paper_section.empty()) {
      if (!doc.is_object() || !doc.contains(s_.paper_section))
        p.fail("section", "'" + s_.paper_file + "' has no section '" + s_.paper_section + "'");
      s_.paper = doc.at(s_.paper_section);
      // The study's own claims again, with its groups of runs expanded (the same claims as in `all`).
      s_.claims = parse_claims(s_.paper, s_.paper_section, paper_where, s_.groups);
    } else if (!top.has("claims_from")) {
      p.fail("section", "give the paper file's section of this study (or 'claims_from')");
    }
    load_claims_from(top, doc, all);
    // Claims name this study's runs and figures: check them here, before anything runs.
    for (const auto& c : s_.claims)
      for (const auto* list : {&c.values, &c.than})
        for (const auto& op : *list) {
          if (!op.figure.empty()) {
            const StudyFigure* fig = s_.figure(op.figure);
            if (!fig || fig->kind != FigureKind::Function)
              throw InputError(op.path + ".figure", "study '" + s_.name + "' has no function figure '" + op.figure + "' (claim " +
                                                        c.id + " in " + paper_where + ")");
            continue;
          }
          try {
            check_quantity(op.run, op.quantity, op.time, op.path);
          } catch (const InputError& e) {
            throw InputError("", std::string(e.what()) + " (claim " + c.key() + " in " + paper_where + ")");
          }
        }
    for (const auto& t : s_.tables) {
      for (const auto& col : t.columns)
        if (!col.paper.empty()) paper_numbers(s_.paper, col.paper, "tables: column '" + col.label + "'");
      for (const auto& [frame, path] : t.paper_by_frame)
        if (paper_numbers(s_.paper, path, "tables: paper." + frame).size() != t.times.size())
          throw InputError("tables: paper." + frame, "'" + path + "' does not have one number per time of the table");
    }
    for (const auto& fig : s_.figures)
      for (const auto& ps : fig.paper) {
        const auto times = paper_numbers(s_.paper, ps.times, "figures." + fig.name + ".paper.times");
        const auto values = paper_numbers(s_.paper, ps.values, "figures." + fig.name + ".paper.values");
        if (times.size() != values.size())
          throw InputError("figures." + fig.name + ".paper", "'" + ps.times + "' and '" + ps.values + "' differ in length");
      }
  }

  Study s_;
  std::string where_;
  mutable std::vector<json> as_written_;  // see scene_as_written
};

}  // namespace

const StudyRun* Study::run(const std::string& n) const {
  for (const auto& r : runs)
    if (r.name == n) return &r;
  return nullptr;
}

std::vector<std::string> Study::runs_named(const std::vector<std::string>& names, const std::string& key) const {
  std::set<std::string> wanted;
  for (const auto& n : names) {
    const auto g = groups.find(n);
    if (g != groups.end()) wanted.insert(g->second.begin(), g->second.end());
    else if (run(n)) wanted.insert(n);
    else {
      std::vector<std::string> known;
      for (const auto& r : runs) known.push_back(r.name);
      for (const auto& [group, members] : groups) known.push_back(group);
      throw InputError(key, "unknown run or group '" + n + "'" + (known.empty() ? " (this study has no runs)" : "; " + did_you_mean(n, known)) +
                                " in " + file);
    }
  }
  std::vector<std::string> out;
  for (const auto& r : runs)
    if (wanted.count(r.name)) out.push_back(r.name);
  return out;
}

const NameTable<TableKind>& table_kinds() {
  static const NameTable<TableKind> table = {
      {TableKind::Runs, "runs"}, {TableKind::AtTimes, "at_times"}, {TableKind::VersusPaper, "versus_paper"}, {TableKind::Pivot, "pivot"},
      {TableKind::Spread, "spread"}, {TableKind::Digits, "digits"}};
  return table;
}

const NameTable<SeriesKind>& series_kinds() {
  static const NameTable<SeriesKind> table = {{SeriesKind::TipSpeed, "tip_speed"},
                                              {SeriesKind::Divergence, "divergence"},
                                              {SeriesKind::WholeField, "whole_field"},
                                              {SeriesKind::CrackLength, "crack_length"}};
  return table;
}

const NameTable<FigureKind>& figure_kinds() {
  static const NameTable<FigureKind> table = {{FigureKind::Maps, "maps"},
                                              {FigureKind::Curves, "curves"},
                                              {FigureKind::Energies, "energies"},
                                              {FigureKind::Function, "function"},
                                              {FigureKind::Scatter, "scatter"}};
  return table;
}

const StudyFigure* Study::figure(const std::string& n) const {
  for (const auto& f : figures)
    if (f.name == n) return &f;
  return nullptr;
}

Study load_study(const std::string& path, const Overrides& overrides) { return Loader(path, overrides).load(); }

double critical_stretch_ratio(double damage, double alpha, double beta, double gamma) {
  // The engine's own eq. 11, with s0 = 1: the figure shows exactly what the runs use.
  return DamageDependentCriticalStretch<double>{1.0, alpha, beta, gamma}(damage);
}

}  // namespace brittle
