#include "scene/scene.hpp"

#include "core/errors.hpp"
#include "core/json_input.hpp"
#include "discretization/stencil.hpp"
#include "scene/convention_preset.hpp"
#include "scene/derived.hpp"
#include "scene/schema.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>

namespace brittle {
namespace {

using json = nlohmann::json;

std::string describe(const json& v) {
  std::string s = v.dump(-1, ' ', false, json::error_handler_t::replace);
  if (s.size() > 60) s = s.substr(0, 57) + "...";
  return std::string(v.type_name()) + " " + s;
}

std::vector<std::string> known_paths() {
  std::vector<std::string> out;
  for (const auto& k : scene_schema()) out.push_back(k.path);
  return out;
}

// "conventions.vertex": a value of a key in the same section written as a key (vertex is a
// conventions.node_placement) names that key; anything else gets the nearest key's name.
std::string suggested_key(const std::string& path) {
  const auto dot = path.rfind('.');
  if (dot != std::string::npos)
    for (const auto& k : scene_schema())
      if (k.path.compare(0, dot + 1, path, 0, dot + 1) == 0 &&
          std::find(k.choices.begin(), k.choices.end(), path.substr(dot + 1)) != k.choices.end())
        return k.path;
  return nearest_key(path, known_paths());
}

[[noreturn]] void unknown_key(const std::string& path) {
  throw InputError(path, "unknown key; did you mean '" + suggested_key(path) + "'?");
}

bool is_section(const std::string& path) {
  for (const auto& k : scene_schema())
    if (k.path.rfind(path + ".", 0) == 0) return true;
  return false;
}

// Every key in the document must be a schema key (leaf) or a section leading to one.
void check_keys(const json& object, const std::string& prefix) {
  for (auto it = object.begin(); it != object.end(); ++it) {
    const std::string path = prefix.empty() ? it.key() : prefix + "." + it.key();
    if (find_key(path)) continue;
    if (!is_section(path)) unknown_key(path);
    if (!it.value().is_object())
      throw InputError(path, "expected an object (a section of keys), got " + describe(it.value()));
    check_keys(it.value(), path);
  }
}

const json* lookup(const json& doc, const std::string& path) {
  const json* node = &doc;
  std::stringstream parts(path);
  std::string part;
  while (std::getline(parts, part, '.')) {
    if (!node->is_object()) return nullptr;
    auto it = node->find(part);
    if (it == node->end()) return nullptr;
    node = &*it;
  }
  return node;
}

void check_number_range(const KeySpec& k, const std::string& where, double v) {
  if (!std::isfinite(v)) throw InputError(where, "must be finite; allowed: " + k.allowed);
  const bool low = k.has_min && (k.min_inclusive ? v < k.min : v <= k.min);
  const bool high = k.has_max && (k.max_inclusive ? v > k.max : v >= k.max);
  if (low || high) {
    std::ostringstream msg;
    msg << "got " << v << "; allowed: " << k.allowed;
    throw InputError(where, msg.str());
  }
}

// Type and range of one value against its schema row.
void check_value(const KeySpec& k, const json& v) {
  auto wrong = [&](const std::string& expected) {
    throw InputError(k.path, "expected " + expected + ", got " + describe(v));
  };
  switch (k.kind) {
    case ValueKind::Integer: {
      if (!v.is_number()) wrong("an integer");
      const double d = v.get<double>();
      if (!std::isfinite(d) || d != std::floor(d)) wrong("an integer");
      check_number_range(k, k.path, d);
      break;
    }
    case ValueKind::Number:
      if (!v.is_number()) wrong("a number");
      check_number_range(k, k.path, v.get<double>());
      break;
    case ValueKind::Boolean:
      if (!v.is_boolean()) wrong("true or false");
      break;
    case ValueKind::String:
      if (!v.is_string()) wrong("a string");
      break;
    case ValueKind::Choice:
      if (!v.is_string() || std::find(k.choices.begin(), k.choices.end(), v.get<std::string>()) == k.choices.end())
        wrong(k.allowed);
      break;
    case ValueKind::NumberList:
      if (!v.is_array()) wrong(k.allowed);
      for (size_t i = 0; i < v.size(); ++i) {
        const std::string where = k.path + "[" + std::to_string(i) + "]";
        if (!v[i].is_number()) throw InputError(where, "expected a number, got " + describe(v[i]));
        check_number_range(k, where, v[i].get<double>());
      }
      break;
    case ValueKind::ChoiceList:
      if (!v.is_array()) wrong(k.allowed);
      for (size_t i = 0; i < v.size(); ++i)
        if (!v[i].is_string() ||
            std::find(k.choices.begin(), k.choices.end(), v[i].get<std::string>()) == k.choices.end())
          throw InputError(k.path + "[" + std::to_string(i) + "]", "expected one of the allowed values, got " +
                                                                       describe(v[i]) + "; allowed: " + k.allowed);
      break;
    case ValueKind::Point:
      if (!v.is_array() || v.size() != 2 || !v[0].is_number() || !v[1].is_number()) wrong(k.allowed);
      for (int i = 0; i < 2; ++i)
        if (!std::isfinite(v[i].get<double>())) wrong("finite coordinates");
      break;
  }
}

bool is_whole_steps(double time, double dt) {
  const double steps = time / dt;
  return std::abs(steps - std::round(steps)) <= 1e-6;
}

void check_time_grid(const std::string& where, double time, double dt) {
  if (!is_whole_steps(time, dt)) {
    std::ostringstream msg;
    msg << "got " << time << " s, which is not a whole number of time steps (dt = " << dt << " s)";
    throw InputError(where, msg.str());
  }
}

void check_name(const std::string& name) {
  if (name.empty()) throw InputError("name", "must not be empty");
  if (name == "." || name == ".." || name.find("..") != std::string::npos)
    throw InputError("name", "must not contain '..' (it names files in the output directory); got '" + name + "'");
  for (char c : name)
    if (!(std::isalnum(static_cast<unsigned char>(c)) || c == '_' || c == '-' || c == '.'))
      throw InputError("name", "may use only letters, digits, '_', '-' and '.' (no path separators); got '" +
                                   name + "'");
}

void check_on_plate(const std::string& key, const Point& p, const Scene& s) {
  const GridShape g = grid_shape(s.grid);  // the grid's own spacings, cell-centred or vertex
  const double half_x = g.half_length(), half_y = g.half_width();
  if (std::abs(p.x) > half_x || std::abs(p.y) > half_y) {
    std::ostringstream msg;
    msg << "point [" << p.x << ", " << p.y << "] is off the plate; allowed: |x| <= " << half_x
        << " and |y| <= " << half_y << " m (symmetric frame, origin at the plate centre)";
    throw InputError(key, msg.str());
  }
}

// The controlled single-precision tests are tests of a double run, and each part has one meaning:
// a float sum of plain additions, a float copy of the difference-form stretch.
void check_single_precision(const Scene& s) {
  const auto& n = s.numerics;
  if (n.scalar != ScalarKind::Double) {
    if (n.single_precision_part != SinglePrecisionPart::None)
      throw InputError("numerics.single_precision_part", "applies to a double run (numerics.scalar = double); allowed here: none");
    if (n.single_constants.any())
      throw InputError("numerics.single_precision_constants", "applies to a double run (numerics.scalar = double); allowed here: []");
  }
  if (n.rounding == RoundingMode::Stochastic) {
    if (n.scalar != ScalarKind::Float && n.scalar != ScalarKind::Double)
      throw InputError("numerics.rounding", std::string("stochastic rounding is for float and double; with numerics.scalar = ") +
                                                scalar_name(n.scalar) + " allowed here: nearest");
    if (n.single_precision_part != SinglePrecisionPart::None || n.single_constants.any())
      throw InputError("numerics.rounding", "stochastic rounding applies to the whole run; with "
                                            "numerics.single_precision_part or numerics.single_precision_constants set allowed here: nearest");
  }
  if (n.single_precision_part == SinglePrecisionPart::ForceSums && n.accumulator != AccumulatorKind::Plain)
    throw InputError("numerics.single_precision_part", "force_sums stores a plain sum in float; with numerics.accumulator = "
                                                       "kahan allowed here: none|coordinates|displacements|stretch");
  if (n.single_precision_part == SinglePrecisionPart::Stretch && n.stretch != StretchForm::Difference)
    throw InputError("numerics.single_precision_part", "stretch stores the difference form's s in float; with "
                                                       "numerics.stretch = stable allowed here: none|coordinates|displacements|force_sums");
  if (n.integrator == Integrator::PositionVerlet && s.loading.mode == LoadingMode::Preloaded)
    throw InputError("numerics.integrator", "the preloaded start's load work is kept for velocity Verlet's kicks; with "
                                            "loading.mode = preloaded allowed here: velocity_verlet");
}

// Conventions the fast kernel's stencil cannot serve run on the reference kernel (same bits
// wherever both run); an explicit request for the fast one is refused rather than ignored.
void resolve_conventions(Scene& s, const json& doc) {
  s.grid.vertex = s.conventions.node_placement == NodePlacement::Vertex;
  check_single_precision(s);
  const json* kernel = lookup(doc, "numerics.kernel");
  const bool fast_asked = kernel && kernel->is_string() && kernel->get<std::string>() == "fast";
  const std::string why = reference_only_keys(s);
  if (why.empty()) return;
  if (fast_asked)
    throw InputError("numerics.kernel", "the fast kernel cannot serve " + why + "; allowed here: reference");
  if (s.loading.mode == LoadingMode::Preloaded)
    throw InputError("loading.mode", "the static preload is solved on the fast kernel's stencil, which cannot serve " +
                                         why + "; allowed here: sudden");
}

// Checks that involve more than one key.
void cross_validate(Scene& s, const json& doc) {
  check_name(s.name);
  resolve_conventions(s, doc);
  if (s.grid.ny % 2 != 0)
    throw InputError("grid.ny", "must be even so that no node lies on the crack line y = 0 (mirror pairs need "
                                "it); got " + std::to_string(s.grid.ny));
  // Node numbers are int (discretization/grid.hpp). Memory is the run's own limit
  // (run/memory_limit.hpp: each rank's need against its share of the machine it runs on).
  constexpr std::int64_t kMaxNodes = 2'147'483'647;
  if (std::int64_t(s.grid.nx) * s.grid.ny > kMaxNodes)
    throw InputError("grid.nx", "grid.nx * grid.ny = " + std::to_string(std::int64_t(s.grid.nx) * s.grid.ny) +
                                    " nodes; allowed: at most " + std::to_string(kMaxNodes));
  const int r = stencil_radius(s.grid.horizon_factor);
  const int min_nodes = 2 * r + 2;
  if (s.grid.nx < min_nodes || s.grid.ny < min_nodes)
    throw InputError(s.grid.nx < min_nodes ? "grid.nx" : "grid.ny",
                     "must be at least 2 floor(m) + 2 = " + std::to_string(min_nodes) +
                         " so that a complete family fits in the plate (m = grid.horizon_factor); got " +
                         std::to_string(s.grid.nx < min_nodes ? s.grid.nx : s.grid.ny));

  // A resolved scene (checkpoints, summaries) carries every key at its default, so only a
  // value other than the default asks for something.
  if (s.loading.mode == LoadingMode::Sudden) {
    if (s.loading.preload_fraction != 0)
      throw InputError("loading.preload_fraction", "applies only with loading.mode = preloaded; allowed here: 0");
    if (s.loading.rise_time != 0)
      throw InputError("loading.rise_time", "applies only with loading.mode = preloaded; allowed here: 0");
  }

  const double dt = s.numerics.time_step;
  const double bound = stable_time_step(s);
  if (dt > bound && !s.numerics.allow_unstable_time_step) {
    std::ostringstream msg;
    msg << "got " << dt << " s, above the Silling-Askari stability bound " << bound
        << " s for this grid; allowed: (0, " << bound
        << "], or set numerics.allow_unstable_time_step = true to run it anyway";
    throw InputError("numerics.time_step", msg.str());
  }

  const bool end_given = lookup(doc, "time.end") != nullptr;
  if (!end_given) {
    if (s.outputs.snapshots.empty())
      throw InputError("time.end", "required when outputs.snapshots is empty (nothing else says when to stop)");
    s.time.end = *std::max_element(s.outputs.snapshots.begin(), s.outputs.snapshots.end());
  }
  check_time_grid("time.end", s.time.end, dt);
  for (size_t i = 0; i < s.outputs.snapshots.size(); ++i) {
    const std::string where = "outputs.snapshots[" + std::to_string(i) + "]";
    const double t = s.outputs.snapshots[i];
    if (t > s.time.end * (1 + 1e-12)) {
      std::ostringstream msg;
      msg << "got " << t << " s, after time.end = " << s.time.end << " s; allowed: (0, time.end]";
      throw InputError(where, msg.str());
    }
    check_time_grid(where, t, dt);
  }
  std::sort(s.outputs.snapshots.begin(), s.outputs.snapshots.end());
  s.outputs.snapshots.erase(std::unique(s.outputs.snapshots.begin(), s.outputs.snapshots.end()),
                            s.outputs.snapshots.end());
  // The two kernels give the same bits wherever both run, so the choice changes the speed, not
  // the result.
  if (!kernel_reason(s).empty()) s.numerics.kernel = KernelKind::Reference;
  if (s.outputs.mirror_pair.enabled) {
    check_on_plate("outputs.mirror_pair.a", s.outputs.mirror_pair.a, s);
    check_on_plate("outputs.mirror_pair.b", s.outputs.mirror_pair.b, s);
  }
}

void set_path(json& doc, const std::string& path, const json& value) {
  json* node = &doc;
  std::stringstream parts(path);
  std::string part;
  std::vector<std::string> pieces;
  while (std::getline(parts, part, '.')) pieces.push_back(part);
  for (size_t i = 0; i + 1 < pieces.size(); ++i) {
    json& next = (*node)[pieces[i]];
    if (next.is_null()) next = json::object();
    if (!next.is_object()) throw InputError(path, "cannot set: '" + pieces[i] + "' is not a section in the scene");
    node = &next;
  }
  (*node)[pieces.back()] = value;
}

}  // namespace

bool Scene::wants_field(Field f) const {
  return std::find(outputs.fields.begin(), outputs.fields.end(), f) != outputs.fields.end();
}

std::pair<std::string, std::string> parse_override(const std::string& text) {
  const auto eq = text.find('=');
  if (eq == std::string::npos || eq == 0)
    throw InputError("--set", "expected KEY=VALUE (for example grid.nx=203), got '" + text + "'");
  return {text.substr(0, eq), text.substr(eq + 1)};
}

LoadedScene load_scene_json(const json& document, const Overrides& overrides) {
  if (!document.is_object()) throw InputError("scene", "expected a JSON object at the top level, got " + describe(document));
  json doc = document;
  for (const auto& [key, text] : overrides) {
    if (!find_key(key)) unknown_key(key);
    // VALUE is JSON if it parses as JSON (numbers, true/false, lists), otherwise a string,
    // so `--set numerics.scalar=long double` and `--set grid.nx=203` both work unquoted.
    json value = json::parse(text, nullptr, false);
    if (value.is_discarded()) {
      value = text;
      try {
        (void)value.dump();  // JSON strings are UTF-8; a scene file cannot hold anything else either
      } catch (const json::type_error&) {
        throw InputError(key, "the value is not valid UTF-8");
      }
    }
    set_path(doc, key, value);
  }
  check_keys(doc, "");

  LoadedScene out;
  out.resolved = json::object();
  for (const auto& k : scene_schema()) {
    const json* v = lookup(doc, k.path);
    if (!v || v->is_null()) {
      if (k.default_value.is_null()) {
        if (k.path == "time.end") continue;  // optional: resolved by cross_validate
        throw InputError(k.path, "required; allowed: " + k.allowed);
      }
      v = &k.default_value;
    }
    check_value(k, *v);
    k.apply(out.scene, *v);
    set_path(out.resolved, k.path, *v);
  }
  if (out.scene.conventions.preset == ConventionPreset::AuthorsCode)
    for (const auto& [path, value] : authors_code_preset())
      if (!lookup(doc, path)) {
        find_key(path)->apply(out.scene, value);
        set_path(out.resolved, path, value);
      }
  cross_validate(out.scene, doc);
  set_path(out.resolved, "time.end", out.scene.time.end);
  set_path(out.resolved, "numerics.kernel", kernel_name(out.scene.numerics.kernel));
  out.resolved["outputs"]["snapshots"] = out.scene.outputs.snapshots;
  return out;
}

LoadedScene load_scene_text(const std::string& text, const std::string& origin, const Overrides& overrides) {
  return load_scene_json(parse_json_input(text, origin, "scene"), overrides);
}

LoadedScene load_scene_file(const std::string& path, const Overrides& overrides) {
  return load_scene_json(read_json_input(path, "scene"), overrides);
}

const char* frame_name(Frame f) { return name_of(frame_names(), f).c_str(); }
const char* order_name(FamilyOrder o) { return name_of(family_order_names(), o).c_str(); }
const char* fracture_model_name(FractureModel m) { return name_of(fracture_model_names(), m).c_str(); }
const char* kernel_name(KernelKind k) { return name_of(kernel_names(), k).c_str(); }
const char* perturbation_kind_name(PerturbationKind k) { return name_of(perturbation_kind_names(), k).c_str(); }

std::string reference_only_keys(const Scene& s) {
  std::string why = s.conventions.reference_kernel_reason();
  auto add = [&](const std::string& key) { why += (why.empty() ? "" : ", ") + key; };
  if (s.grid.coordinate_decimals > 0) add("grid.coordinate_decimals > 0 (nodes off the uniform grid)");
  if (s.precrack.test == PrecrackTest::Segment) add("precrack.test = segment (decided on each bond's coordinates)");
  switch (s.numerics.single_precision_part) {
    case SinglePrecisionPart::Coordinates: add("numerics.single_precision_part = coordinates (nodes off the uniform grid)"); break;
    case SinglePrecisionPart::ForceSums: add("numerics.single_precision_part = force_sums (float sums in the bond loop)"); break;
    case SinglePrecisionPart::Stretch: add("numerics.single_precision_part = stretch (float stretches in the bond loop)"); break;
    default: break;
  }
  return why;
}

std::string kernel_reason(const Scene& s) {
  // The fast kernel keeps |xi| per row and slot and x per column of a uniform grid, which
  // per-node coordinate changes break; the reference kernel stores every bond's xi.
  if (s.perturbation.moves_nodes())
    return std::string("perturbation.kind = ") + perturbation_kind_name(s.perturbation.kind) + " moves nodes off the uniform grid the fast kernel assumes";
  const std::string reference_only = reference_only_keys(s);
  if (!reference_only.empty()) return "the fast kernel's stencil cannot serve " + reference_only;
  return "";
}

const char* field_name(Field f) { return name_of(field_names(), f).c_str(); }

}  // namespace brittle
