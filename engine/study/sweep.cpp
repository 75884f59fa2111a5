#include "study/sweep.hpp"

#include "core/errors.hpp"
#include "scene/schema.hpp"
#include "study/json_fields.hpp"

#include <algorithm>
#include <functional>
#include <map>
#include <optional>
#include <set>
#include <stdexcept>

namespace brittle {
namespace {

using json = nlohmann::json;

// More runs than any study here by two orders of magnitude: a sweep beyond it is a mistake.
constexpr double kMaxRunsPerSweep = 10000;

std::string listed(const std::vector<std::string>& items) {
  std::string out;
  for (const auto& item : items) out += (out.empty() ? "" : ", ") + item;
  return out;
}

// A value as it stands after '=' in KEY=VALUE: a string as written, a number or true/false as JSON.
std::string value_text(const json& v) { return v.is_string() ? v.get<std::string>() : v.dump(); }
bool is_plain(const json& v) { return v.is_string() || v.is_number() || v.is_boolean(); }

struct Setting {
  std::string text, path;  // "KEY=VALUE" and where the file writes it
};

std::vector<Setting> settings(const JsonFields& f, const std::string& key) {
  std::vector<Setting> out;
  const std::vector<std::string> texts = f.texts_or(key);
  for (size_t k = 0; k < texts.size(); ++k) out.push_back({texts[k], element_path(f.path(key), k)});
  return out;
}

std::string setting_key(const Setting& s, const std::string& where) {
  const auto eq = s.text.find('=');
  if (eq == std::string::npos || eq == 0)
    throw InputError(s.path, "expected KEY=VALUE (for example grid.nx=203), got '" + s.text + "' in " + where);
  return s.text.substr(0, eq);
}

// A run's overrides, one per key: a key set again keeps its first place and takes the last value
// (what the scene loader would make of the longer list anyway: the last value wins).
class OverrideList {
 public:
  explicit OverrideList(const std::string& where) : where_(where) {}
  void add(const Setting& s) {
    const std::string key = setting_key(s, where_);
    if (key == "name") throw InputError(s.path, "the run's name is its study name; do not set it, in " + where_);
    const std::string value = s.text.substr(key.size() + 1);
    for (auto& [k, v] : items_)
      if (k == key) {
        v = value;
        return;
      }
    items_.push_back({key, value});
  }
  void add(const std::vector<Setting>& list) {
    for (const auto& s : list) add(s);
  }
  std::vector<std::string> texts() const {
    std::vector<std::string> out;
    for (const auto& [k, v] : items_) out.push_back(k + "=" + v);
    return out;
  }

 private:
  std::string where_;
  std::vector<std::pair<std::string, std::string>> items_;
};

// The study's "names": for a scene key, the short form a value takes in run names.
class ShortNames {
 public:
  ShortNames(const json& study, const std::string& where) : where_(where) {
    if (!study.contains("names")) return;
    const json& names = study.at("names");
    if (!names.is_object())
      throw InputError("names", "expected an object from scene key to {value: name in run names} in " + where);
    for (auto it = names.begin(); it != names.end(); ++it) {
      const std::string path = "names." + it.key();
      if (!find_key(it.key())) throw InputError(path, "unknown scene key; " + did_you_mean(it.key(), scene_keys()) + " in " + where);
      if (!it->is_object()) throw InputError(path, "expected an object from value to its form in run names, in " + where);
      for (auto v = it->begin(); v != it->end(); ++v) {
        if (!v->is_string()) throw InputError(path + "." + v.key(), "expected the value's form in run names (a string), in " + where);
        forms_[it.key()][v.key()] = v->get<std::string>();
      }
    }
  }
  std::string of(const std::string& key, const std::string& value) {
    const auto k = forms_.find(key);
    if (k == forms_.end() || !k->second.count(value)) return value;
    used_.insert({key, value});
    return k->second.at(value);
  }
  // A form no sweep used names a value no sweep takes: a typo, or a value since removed.
  void check_all_used() const {
    for (const auto& [key, forms] : forms_)
      for (const auto& [value, form] : forms)
        if (!used_.count({key, value}))
          throw InputError("names." + key, "no sweep gives " + key + " the value '" + value + "' (named '" + form + "'), in " + where_);
  }
  static std::vector<std::string> scene_keys() {
    std::vector<std::string> keys;
    for (const auto& k : scene_schema()) keys.push_back(k.path);
    return keys;
  }

 private:
  std::string where_;
  std::map<std::string, std::map<std::string, std::string>> forms_;
  std::set<std::pair<std::string, std::string>> used_;
};

struct AxisValue {
  std::string text;   // what `except` and `where` name it by: the value, or the object's name
  std::string name;   // its form in names, scenes and references
  std::string label;  // its form in labels
  std::vector<Setting> sets;
};

struct Axis {
  std::string key;
  bool scene_key = false;
  std::vector<AxisValue> values;
  std::vector<std::string> texts() const {
    std::vector<std::string> out;
    for (const auto& v : values) out.push_back(v.text);
    return out;
  }
};

Axis parse_axis(const std::string& key, const json& values, const std::string& path, ShortNames& names, const std::string& where) {
  Axis a{key, find_key(key) != nullptr, {}};
  if (key.find_first_of("{}") != std::string::npos) throw InputError(path, "a swept key cannot hold '{' or '}', in " + where);
  if (!values.is_array() || values.empty()) throw InputError(path, "expected a non-empty list of values, in " + where);
  for (size_t k = 0; k < values.size(); ++k) {
    const std::string value_path = element_path(path, k);
    AxisValue v;
    if (a.scene_key) {
      if (!is_plain(values[k]))
        throw InputError(value_path, "a scene key takes plain values (strings, numbers, true or false); objects {name, label, set} "
                                     "go under a key of one's own, in " + where);
      v.text = v.label = value_text(values[k]);
      v.name = names.of(key, v.text);
      v.sets = {{key + "=" + v.text, value_path}};
    } else {
      if (!values[k].is_object())
        throw InputError(path, "unknown scene key; " + did_you_mean(key, ShortNames::scene_keys()) +
                                   " (a matrix key is a scene key with a list of values, or a name of one's own with a list of "
                                   "objects {name, label, set}), in " + where);
      const JsonFields f(values[k], value_path, {"name", "label", "set"}, where);
      v.text = v.name = f.text("name");
      v.label = f.text_or("label", v.name);
      v.sets = settings(f, "set");
    }
    for (const auto& earlier : a.values)
      if (earlier.text == v.text) throw InputError(value_path, "'" + v.text + "' is listed twice, in " + where);
    a.values.push_back(v);
  }
  return a;
}

// The keys a template names, in order: "c-{numerics.scalar}-{grid.frame}".
std::vector<std::string> template_keys(const std::string& t, const std::string& path, const std::string& where) {
  std::vector<std::string> keys;
  for (size_t i = 0; i < t.size();) {
    if (t[i] == '}') throw InputError(path, "'}' without '{' in '" + t + "', in " + where);
    if (t[i] != '{') {
      ++i;
      continue;
    }
    const size_t close = t.find('}', i);
    const std::string key = close == std::string::npos ? "" : t.substr(i + 1, close - i - 1);
    if (key.empty() || key.find('{') != std::string::npos)
      throw InputError(path, "expected {KEY}, a swept key in braces, in '" + t + "', in " + where);
    keys.push_back(key);
    i = close + 1;
  }
  return keys;
}

std::string fill(const std::string& t, const std::function<std::string(const std::string&)>& value_of) {
  std::string out;
  for (size_t i = 0; i < t.size();) {
    if (t[i] != '{') {
      out += t[i++];
      continue;
    }
    const size_t close = t.find('}', i);
    out += value_of(t.substr(i + 1, close - i - 1));
    i = close + 1;
  }
  return out;
}

// Cells that take, for some swept keys, one of the values listed.
struct Match {
  std::vector<std::pair<size_t, std::vector<size_t>>> terms;  // axis, its values
  std::string path;
  bool used = false;
  bool operator()(const std::vector<size_t>& cell) const {
    for (const auto& [axis, values] : terms)
      if (std::find(values.begin(), values.end(), cell[axis]) == values.end()) return false;
    return true;
  }
};

// "ranks": how many ranks of `mpirun -np N brittle study` may share the run (fewer if N is
// smaller). The bits are the same for any count, so it is no part of the scene or its hash.
constexpr int kMaxRunRanks = 1 << 20;
int run_ranks(const JsonFields& f) {
  if (!f.has("ranks")) return 1;
  const json& v = f.at("ranks");
  if (!v.is_number_integer() || v.get<long long>() < 1 || v.get<long long>() > kMaxRunRanks)
    f.fail("ranks", "allowed: an integer from 1 to " + std::to_string(kMaxRunRanks) +
                        " (the most ranks of mpirun -np N that may share the run; it gets min(ranks, N))");
  return v.get<int>();
}

struct WhereRule {
  std::string path;
  Match match;
  std::vector<Setting> sets;
  std::optional<std::string> label, reference;
};

class Sweep {
 public:
  Sweep(const JsonFields& f, const std::string& path, ShortNames& names, const std::string& where) : path_(path), where_(where) {
    name_ = f.text("name");
    scene_ = f.text("scene");
    label_ = f.text_or("label", "");
    reference_ = f.text_or("reference", "");
    elastic_twin_ = f.text_or("elastic_twin", "");
    ranks_ = run_ranks(f);
    sets_ = settings(f, "set");
    const json& matrix = f.at("matrix");
    if (!matrix.is_object() || matrix.empty())
      f.fail("matrix", "expected an object from swept key to its list of values, such as {\"grid.frame\": [\"symmetric\", \"biased\"]}");
    std::vector<Axis> axes;
    for (auto it = matrix.begin(); it != matrix.end(); ++it)
      axes.push_back(parse_axis(it.key(), *it, f.path("matrix") + "." + it.key(), names, where));
    // The name orders the keys: the cells run as its keys read, the first slowest.
    for (const auto& key : template_keys(name_, f.path("name"), where)) {
      const auto a = std::find_if(axes.begin(), axes.end(), [&](const Axis& x) { return x.key == key; });
      if (a == axes.end()) not_swept(key, name_, f.path("name"), axes);
      if (std::none_of(axes_.begin(), axes_.end(), [&](const Axis& x) { return x.key == key; })) axes_.push_back(*a);
    }
    for (const auto& a : axes)
      if (std::none_of(axes_.begin(), axes_.end(), [&](const Axis& x) { return x.key == a.key; }))
        throw InputError(f.path("matrix") + "." + a.key, "swept but not in the name '" + name_ +
                                                             "': two runs would have one name (a key with one value goes in 'set'), in " + where);
    check_template(label_, f.path("label"));
    check_template(scene_, f.path("scene"));
    check_template(reference_, f.path("reference"));
    check_template(elastic_twin_, f.path("elastic_twin"));
    for (const auto& a : axes_)
      for (const auto& v : a.values)
        if (!a.scene_key) check_not_swept(v.sets);
    check_not_swept(sets_);
    const json& excepts = f.array_or_empty("except");
    for (size_t k = 0; k < excepts.size(); ++k) except_.push_back(match(excepts[k], element_path(f.path("except"), k)));
    const json& wheres = f.array_or_empty("where");
    for (size_t k = 0; k < wheres.size(); ++k) {
      const JsonFields w(wheres[k], element_path(f.path("where"), k), {"match", "set", "label", "reference"}, where);
      WhereRule rule{element_path(f.path("where"), k), match(w.at("match"), w.path("match")), settings(w, "set"), std::nullopt,
                     std::nullopt};
      if (w.has("label")) check_template(*(rule.label = w.text("label")), w.path("label"));
      if (w.has("reference")) check_template(*(rule.reference = w.text("reference")), w.path("reference"));
      if (rule.sets.empty() && !rule.label && !rule.reference) w.fail("match", "a where rule changes its runs: give it set, label or reference");
      check_not_swept(rule.sets);
      where_rules_.push_back(rule);
    }
    double cells = 1;
    for (const auto& a : axes_) cells *= double(a.values.size());
    if (cells > kMaxRunsPerSweep)
      f.fail("matrix", "gives " + display_count(cells) + " cells; a sweep may give at most " + display_count(kMaxRunsPerSweep) + " runs");
  }

  // The sweep's runs, each with its cell ("numerics.scalar=float, grid.frame=biased") for messages.
  void expand(const std::vector<Setting>& study_set, std::vector<std::pair<RunEntry, std::string>>& out) {
    std::vector<size_t> cell(axes_.size(), 0);
    for (;;) {
      bool left_out = false;
      for (auto& e : except_)
        if (e(cell)) left_out = e.used = true;
      if (!left_out) out.push_back({run(cell, study_set), describe(cell)});
      size_t k = axes_.size();  // the next cell: the last key fastest
      while (k > 0 && ++cell[k - 1] == axes_[k - 1].values.size()) cell[--k] = 0;
      if (k == 0) break;
    }
    for (const auto& w : where_rules_)
      if (!w.match.used)
        throw InputError(w.path, "matches no run of this sweep ('except' leaves out every cell it names), in " + where_);
  }

 private:
  [[noreturn]] void not_swept(const std::string& key, const std::string& t, const std::string& path, const std::vector<Axis>& axes) const {
    std::vector<std::string> keys;
    for (const auto& a : axes) keys.push_back(a.key);
    throw InputError(path, "'" + t + "' names {" + key + "}, which is not swept here (swept: " + listed(keys) + "), in " + where_);
  }
  // A setting of a swept key would overrule the cell's own value.
  void check_not_swept(const std::vector<Setting>& sets) const {
    for (const auto& s : sets) {
      const std::string key = setting_key(s, where_);
      if (std::any_of(axes_.begin(), axes_.end(), [&](const Axis& a) { return a.scene_key && a.key == key; }))
        throw InputError(s.path, "sets " + key + ", which this sweep sweeps (each cell takes its own value), in " + where_);
    }
  }
  void check_template(const std::string& t, const std::string& path) const {
    for (const auto& key : template_keys(t, path, where_))
      if (std::none_of(axes_.begin(), axes_.end(), [&](const Axis& a) { return a.key == key; })) not_swept(key, t, path, axes_);
  }
  static std::string display_count(double n) { return std::to_string(static_cast<long long>(std::min(n, 1e18))); }

  Match match(const json& m, const std::string& path) const {
    if (!m.is_object() || m.empty())
      throw InputError(path, "expected an object of swept keys and their values, such as {\"grid.frame\": \"biased\"}, in " + where_);
    Match out;
    out.path = path;
    for (auto it = m.begin(); it != m.end(); ++it) {
      const std::string key_path = path + "." + it.key();
      const auto a = std::find_if(axes_.begin(), axes_.end(), [&](const Axis& x) { return x.key == it.key(); });
      if (a == axes_.end()) {
        std::vector<std::string> keys;
        for (const auto& x : axes_) keys.push_back(x.key);
        throw InputError(key_path, "not swept here (swept: " + listed(keys) + "), in " + where_);
      }
      const json values = it->is_array() ? *it : json::array({*it});
      if (values.empty()) throw InputError(key_path, "expected a value or a non-empty list of values, in " + where_);
      std::vector<size_t> indices;
      for (const auto& v : values) {
        const std::vector<std::string> texts = a->texts();
        const auto at = is_plain(v) ? std::find(texts.begin(), texts.end(), value_text(v)) : texts.end();
        if (at == texts.end())
          throw InputError(key_path, (is_plain(v) ? "'" + value_text(v) + "'" : std::string("a ") + v.type_name()) +
                                         " is not one of its values (" + listed(texts) + "), in " + where_);
        indices.push_back(size_t(at - texts.begin()));
      }
      out.terms.push_back({size_t(a - axes_.begin()), indices});
    }
    return out;
  }

  RunEntry run(const std::vector<size_t>& cell, const std::vector<Setting>& study_set) {
    OverrideList sets(where_);
    sets.add(study_set);
    for (size_t a = 0; a < axes_.size(); ++a) sets.add(axes_[a].values[cell[a]].sets);
    sets.add(sets_);
    std::string label = label_, reference = reference_;
    for (auto& w : where_rules_)
      if (w.match(cell)) {
        w.match.used = true;
        sets.add(w.sets);
        if (w.label) label = *w.label;
        if (w.reference) reference = *w.reference;
      }
    auto value = [&](const std::string& key) -> const AxisValue& {
      for (size_t a = 0; a < axes_.size(); ++a)
        if (axes_[a].key == key) return axes_[a].values[cell[a]];
      throw std::logic_error("template key not checked: " + key);
    };
    auto name_of = [&](const std::string& key) { return value(key).name; };
    RunEntry r;
    r.name = fill(name_, name_of);
    r.label = label.empty() ? r.name : fill(label, [&](const std::string& key) { return value(key).label; });
    r.scene = fill(scene_, name_of);
    r.reference = fill(reference, name_of);
    r.elastic_twin = fill(elastic_twin_, name_of);
    r.ranks = ranks_;
    r.sets = sets.texts();
    r.path = path_;
    return r;
  }

  std::string describe(const std::vector<size_t>& cell) const {
    std::vector<std::string> parts;
    for (size_t a = 0; a < axes_.size(); ++a) parts.push_back(axes_[a].key + "=" + axes_[a].values[cell[a]].text);
    return listed(parts);
  }

  std::string path_, where_;
  std::string name_, scene_, label_, reference_, elastic_twin_;
  int ranks_ = 1;
  std::vector<Setting> sets_;
  std::vector<Axis> axes_;  // in the order the name names them
  std::vector<Match> except_;
  std::vector<WhereRule> where_rules_;
};

RunEntry plain_run(const JsonFields& f, const std::vector<Setting>& study_set, const std::string& path, const std::string& where) {
  for (const char* key : {"except", "where"})
    if (f.has(key)) f.fail(key, "only a run with a 'matrix' takes this key");
  OverrideList sets(where);
  sets.add(study_set);
  sets.add(settings(f, "set"));
  RunEntry r;
  r.name = f.text("name");
  r.label = f.text_or("label", r.name);
  r.scene = f.text("scene");
  r.reference = f.text_or("reference", "");
  r.elastic_twin = f.text_or("elastic_twin", "");
  r.ranks = run_ranks(f);
  r.sets = sets.texts();
  r.path = path;
  return r;
}

}  // namespace

std::vector<RunEntry> expand_runs(const json& study, const std::string& where) {
  std::vector<Setting> study_set;
  if (study.contains("set")) {
    const json& set = study.at("set");
    if (!set.is_array()) throw InputError("set", "expected a list of KEY=VALUE overrides for every run, in " + where);
    for (size_t k = 0; k < set.size(); ++k) {
      if (!set[k].is_string()) throw InputError(element_path("set", k), "expected a KEY=VALUE string, in " + where);
      study_set.push_back({set[k].get<std::string>(), element_path("set", k)});
    }
  }
  ShortNames names(study, where);
  std::vector<std::pair<RunEntry, std::string>> runs;  // each with its cell ("" for a run written out)
  if (study.contains("runs")) {
    const json& list = study.at("runs");
    if (!list.is_array()) throw InputError("runs", "expected a list of runs, in " + where);
    for (size_t i = 0; i < list.size(); ++i) {
      const std::string path = element_path("runs", i);
      const JsonFields f(list[i], path, {"name", "scene", "set", "label", "reference", "elastic_twin", "ranks", "matrix", "except", "where"},
                         where);
      if (f.has("matrix"))
        Sweep(f, path, names, where).expand(study_set, runs);
      else
        runs.push_back({plain_run(f, study_set, path, where), ""});
    }
  }
  names.check_all_used();
  std::map<std::string, size_t> first;  // run name -> index in runs
  for (size_t k = 0; k < runs.size(); ++k) {
    const auto& [r, cell] = runs[k];
    const auto [at, fresh] = first.insert({r.name, k});
    if (fresh) continue;
    const auto& [other, other_cell] = runs[at->second];
    if (other.path == r.path)
      throw InputError(r.path + ".name", "two cells are named '" + r.name + "' (" + other_cell + "; " + cell +
                                             "): give their values different forms in names, in " + where);
    throw InputError(r.path + ".name", "duplicate run name '" + r.name + "' (also " + other.path + ".name" +
                                           (other_cell.empty() ? "" : ", the cell " + other_cell) +
                                           "); run names name the output files and must be unique, in " + where);
  }
  std::vector<RunEntry> out;
  for (auto& [r, cell] : runs) out.push_back(std::move(r));
  return out;
}

}  // namespace brittle
