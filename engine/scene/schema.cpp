#include "scene/schema.hpp"

#include <algorithm>
#include <limits>
#include <sstream>

namespace brittle {
namespace {

using json = nlohmann::json;

// Small builders so the table below reads as one row per key.
KeySpec number(std::string path, json def, double lo, bool lo_incl, double hi, bool hi_incl,
               std::string doc, std::function<void(Scene&, double)> set) {
  KeySpec k;
  k.path = std::move(path);
  k.kind = ValueKind::Number;
  k.default_value = std::move(def);
  k.min = lo; k.min_inclusive = lo_incl; k.has_min = true;
  k.max = hi; k.max_inclusive = hi_incl; k.has_max = std::isfinite(hi);
  std::ostringstream allowed;
  allowed << "a number " << (lo_incl ? ">= " : "> ") << lo;
  if (k.has_max) allowed << " and " << (hi_incl ? "<= " : "< ") << hi;
  k.allowed = allowed.str();
  k.doc = std::move(doc);
  k.apply = [set](Scene& s, const json& v) { set(s, v.get<double>()); };
  return k;
}

KeySpec integer(std::string path, json def, long lo, long hi, std::string doc,
                std::function<void(Scene&, int)> set) {
  KeySpec k;
  k.path = std::move(path);
  k.kind = ValueKind::Integer;
  k.default_value = std::move(def);
  k.min = double(lo); k.has_min = true;
  k.max = double(hi); k.has_max = true;
  k.allowed = "an integer from " + std::to_string(lo) + " to " + std::to_string(hi);
  k.doc = std::move(doc);
  k.apply = [set](Scene& s, const json& v) { set(s, v.get<int>()); };
  return k;
}

KeySpec boolean(std::string path, bool def, std::string doc, std::function<void(Scene&, bool)> set) {
  KeySpec k;
  k.path = std::move(path);
  k.kind = ValueKind::Boolean;
  k.default_value = def;
  k.allowed = "true or false";
  k.doc = std::move(doc);
  k.apply = [set](Scene& s, const json& v) { set(s, v.get<bool>()); };
  return k;
}

KeySpec text(std::string path, json def, std::string doc, std::function<void(Scene&, const std::string&)> set) {
  KeySpec k;
  k.path = std::move(path);
  k.kind = ValueKind::String;
  k.default_value = std::move(def);
  k.allowed = "a string";
  k.doc = std::move(doc);
  k.apply = [set](Scene& s, const json& v) { set(s, v.get<std::string>()); };
  return k;
}

std::string join_choices(const std::vector<std::string>& choices) {
  std::string out;
  for (size_t i = 0; i < choices.size(); ++i) out += (i ? "|" : "") + choices[i];
  return out;
}

KeySpec choice(std::string path, std::string def, std::vector<std::string> choices, std::string doc,
               std::function<void(Scene&, const std::string&)> set) {
  KeySpec k;
  k.path = std::move(path);
  k.kind = ValueKind::Choice;
  k.default_value = std::move(def);
  k.allowed = "one of " + join_choices(choices);
  k.choices = std::move(choices);
  k.doc = std::move(doc);
  k.apply = [set](Scene& s, const json& v) { set(s, v.get<std::string>()); };
  return k;
}

// A key whose values are the names of an enumeration's values (its one name table).
template <class E, class Set>
KeySpec choice(std::string path, const NameTable<E>& table, E def, std::string doc, Set set) {
  return choice(std::move(path), name_of(table, def), names_of(table), std::move(doc),
                [&table, set](Scene& s, const std::string& v) { set(s, *value_named(table, v)); });
}

KeySpec number_list(std::string path, json def, std::string doc,
                    std::function<void(Scene&, const std::vector<double>&)> set) {
  KeySpec k;
  k.path = std::move(path);
  k.kind = ValueKind::NumberList;
  k.default_value = std::move(def);
  k.min = 0; k.min_inclusive = false; k.has_min = true;
  k.allowed = "a list of numbers > 0";
  k.doc = std::move(doc);
  k.apply = [set](Scene& s, const json& v) { set(s, v.get<std::vector<double>>()); };
  return k;
}

KeySpec point(std::string path, json def, std::string doc, std::function<void(Scene&, Point)> set) {
  KeySpec k;
  k.path = std::move(path);
  k.kind = ValueKind::Point;
  k.default_value = std::move(def);
  k.allowed = "a point [x, y] in metres (symmetric frame: origin at the plate centre)";
  k.doc = std::move(doc);
  k.apply = [set](Scene& s, const json& v) { set(s, Point{v.at(0).get<double>(), v.at(1).get<double>()}); };
  return k;
}

constexpr double kInf = std::numeric_limits<double>::infinity();

std::vector<KeySpec> build_schema() {
  std::vector<KeySpec> t;
  t.push_back(text("name", nullptr, "run name: output files are NAME.h5, NAME.summary.json, NAME.xmf",
                   [](Scene& s, const std::string& v) { s.name = v; }));
  t.push_back(text("description", "", "free text, copied into the outputs",
                   [](Scene& s, const std::string& v) { s.description = v; }));

  t.push_back(number("material.density", 2235.0, 0, false, kInf, false, "mass density rho, kg/m^3 (Duran 50: 2235)",
                     [](Scene& s, double v) { s.material.density = v; }));
  t.push_back(number("material.youngs_modulus", 65e9, 0, false, kInf, false, "Young's modulus E, Pa (Duran 50: 65 GPa)",
                     [](Scene& s, double v) { s.material.youngs_modulus = v; }));
  t.push_back(number("material.fracture_energy", 204.0, 0, false, kInf, false, "fracture energy G0, J/m^2 (Duran 50: 204)",
                     [](Scene& s, double v) { s.material.fracture_energy = v; }));

  t.push_back(integer("grid.nx", 404, 4, 100000, "nodes along x (coarse 203, medium 404, fine 803)",
                      [](Scene& s, int v) { s.grid.nx = v; }));
  t.push_back(integer("grid.ny", 162, 4, 100000, "nodes along y, even (coarse 82, medium 162, fine 322)",
                      [](Scene& s, int v) { s.grid.ny = v; }));
  t.push_back(number("grid.length", 0.1, 0, false, kInf, false, "plate length L along x, m; dx = L / nx",
                     [](Scene& s, double v) { s.grid.length = v; }));
  t.push_back(choice("grid.frame", frame_names(), Frame::Symmetric,
                     "symmetric: origin at the plate centre; biased: origin at the lower-left corner",
                     [](Scene& s, Frame v) { s.grid.frame = v; }));
  t.push_back(number("grid.horizon_factor", 4.01, 1.0, true, 8.0, true, "m: horizon delta = m dx",
                     [](Scene& s, double v) { s.grid.horizon_factor = v; }));
  t.push_back(integer("grid.coordinate_decimals", 0, 0, 17,
                      "coordinates as a node file stores them: printed with this many decimals (m, in the run's "
                      "frame; the authors' deck: 8) and read back; 0: exact (reference kernel)",
                      [](Scene& s, int v) { s.grid.coordinate_decimals = v; }));

  t.push_back(boolean("precrack.enabled", true, "cut every bond crossing y = 0 at x <= 0 (left edge to plate centre)",
                      [](Scene& s, bool v) { s.precrack.enabled = v; }));
  t.push_back(boolean("precrack.counts_as_damage", false,
                      "count the never-created pre-crack bonds as broken in the damage index",
                      [](Scene& s, bool v) { s.precrack.counts_as_damage = v; }));
  t.push_back(choice("precrack.test", precrack_test_names(), PrecrackTest::Lattice,
                     "lattice: exact integer test on the grid indices; segment: the authors' segment-intersection "
                     "test on the run's coordinates, cross products rounded to float (reference kernel)",
                     [](Scene& s, PrecrackTest v) { s.precrack.test = v; }));

  t.push_back(number("loading.traction", 12e6, 0, true, kInf, false,
                     "traction sigma on the top and bottom rows, Pa (body force +-sigma/dx): from t = 0 on (sudden), or reached at the end of the pulse (preloaded)",
                     [](Scene& s, double v) { s.loading.traction = v; }));
  // The loading history (the alternative of the paper's Sec. 4.1): a quasi-static preload, then a pulse up to loading.traction.
  t.push_back(choice("loading.mode", loading_mode_names(), LoadingMode::Sudden,
                     "sudden: loading.traction from t = 0 on; preloaded: start at rest in static equilibrium "
                     "under the preload, then raise the traction to loading.traction over loading.rise_time",
                     [](Scene& s, LoadingMode v) { s.loading.mode = v; }));
  t.push_back(number("loading.preload_fraction", 0.0, 0, true, 1, false,
                     "preloaded only: preload as a fraction of sigma_crit, the largest static traction that "
                     "breaks no bond (computed for the grid)",
                     [](Scene& s, double v) { s.loading.preload_fraction = v; }));
  t.push_back(number("loading.rise_time", 0.0, 0, true, kInf, false,
                     "preloaded only: time over which the traction rises linearly from the preload to "
                     "loading.traction, s (0: a step)",
                     [](Scene& s, double v) { s.loading.rise_time = v; }));

  t.push_back(choice("fracture.model", fracture_model_names(), FractureModel::Constant,
                     "none: elastic only; constant: s_crit = s0; damage_dependent: eq. 11",
                     [](Scene& s, FractureModel v) { s.fracture.model = v; }));
  t.push_back(boolean("fracture.break_before_force", false,
                      "false: a bond over s_crit still pulls in that force evaluation; true: it is dropped at once",
                      [](Scene& s, bool v) { s.fracture.break_before_force = v; }));
  t.push_back(number("fracture.alpha", 0.2, 0, true, 1, false, "eq. 11 alpha (damage above which s_crit grows)",
                     [](Scene& s, double v) { s.fracture.alpha = v; }));
  t.push_back(number("fracture.beta", 0.2, 0, true, kInf, false, "eq. 11 beta",
                     [](Scene& s, double v) { s.fracture.beta = v; }));
  t.push_back(number("fracture.gamma", 1.4, 1, true, kInf, false, "eq. 11 gamma (cap of s_crit / s0)",
                     [](Scene& s, double v) { s.fracture.gamma = v; }));

  // The authors' code's unstated choices (model/conventions.hpp): each default is
  // today's behaviour; conventions.preset = authors_code selects the code's set, and a key
  // given explicitly overrides the preset (scene/convention_preset.hpp).
  t.push_back(choice("conventions.preset", convention_preset_names(), ConventionPreset::Paper,
                     "paper: every conventions.* key as brittle reads the paper; authors_code: the authors' code's "
                     "set (every key below and precrack.counts_as_damage = true), explicit keys overriding it",
                     [](Scene& s, ConventionPreset v) { s.conventions.preset = v; }));
  t.push_back(choice("conventions.node_placement", node_placement_names(), NodePlacement::CellCentred,
                     "cell_centred: dx = L/nx, every volume dx^2; vertex: nodes edge to edge, dx = L/(nx-1), "
                     "dy = grid.width/(ny-1), volumes halved on edges and quartered at corners, delta = m max(dx, dy), "
                     "strict |xi| < delta (reference kernel)",
                     [](Scene& s, NodePlacement v) { s.conventions.node_placement = v; }));
  t.push_back(number("grid.width", 0.04, 0, false, kInf, false,
                     "plate width W, m; read only with conventions.node_placement = vertex (cell_centred: ny dx)",
                     [](Scene& s, double v) { s.grid.width = v; }));
  t.push_back(choice("conventions.partial_volume", partial_volume_names(), PartialVolume::None,
                     "none: whole partner volumes; linear: partner volume times (delta + r - |xi|) / (2 r), "
                     "r = max(dx, dy) / 2, where |xi| > delta - r (reference kernel)",
                     [](Scene& s, PartialVolume v) { s.conventions.partial_volume = v; }));
  t.push_back(choice("conventions.micromodulus", micromodulus_form_names(), MicromodulusForm::Eq8,
                     "eq8: c = 9E/(pi delta^3), s0 of eq. 10; authors: c = 13.5E/(pi delta^3), "
                     "s0 = sqrt(8 pi G0/(27 E delta)) (same G0 = c s0^2 delta^4/4)",
                     [](Scene& s, MicromodulusForm v) { s.conventions.micromodulus = v; }));
  t.push_back(choice("conventions.edge_rows", edge_rows_names(), EdgeRows::Breakable,
                     "unbreakable: no bond with an end on the loaded top or bottom row ever breaks (reference kernel)",
                     [](Scene& s, EdgeRows v) { s.conventions.edge_rows = v; }));
  t.push_back(choice("conventions.damage_pair", damage_pair_names(), DamagePair::MinCritical,
                     "eq. 11 per bond: min_scrit: the smaller s_crit of the two ends; max_damage: s_crit of "
                     "max(D_i, D_j) (reference kernel)",
                     [](Scene& s, DamagePair v) { s.conventions.damage_pair = v; }));
  t.push_back(choice("conventions.damage_update", damage_update_names(), DamageUpdate::Lagged,
                     "lagged: s_crit from the previous step's damage; in_loop: a node's damage is refreshed as the "
                     "node loop (index order, bottom to top) passes it, bond state per end (sequential, reference kernel)",
                     [](Scene& s, DamageUpdate v) { s.conventions.damage_update = v; }));
  t.push_back(choice("conventions.horizon", horizon_rule_names(), HorizonRule::Uniform,
                     "uniform: delta = m max(dx, dy) everywhere; per_node: the authors' delta_i = m h_i, h_i the "
                     "longest of the element edges node i measures (corners: one edge), with the node's own c, s0, "
                     "family and partner radius h_j / 2; not part of the preset (reference kernel)",
                     [](Scene& s, HorizonRule v) { s.conventions.horizon = v; }));

  t.push_back(choice("numerics.scalar", scalar_names(), ScalarKind::Double,
                     "arithmetic of the whole run (double-double: two doubles, about 106 bits)",
                     [](Scene& s, ScalarKind v) { s.numerics.scalar = v; }));
  t.push_back(choice("numerics.rounding", rounding_names(), RoundingMode::Nearest,
                     "nearest: every operation rounded to nearest; stochastic: each operation of the bond law and the "
                     "integrator rounded to one of its two neighbours at random, the farther with probability "
                     "distance / gap (float and double)",
                     [](Scene& s, RoundingMode v) { s.numerics.rounding = v; }));
  t.push_back(integer("numerics.rounding_seed", 0, 0, 2147483647L,
                      "the stochastic rounding's seed: the run's bits depend on it alone (any threads, ranks, machine)",
                      [](Scene& s, int v) { s.numerics.rounding_seed = std::uint64_t(v); }));
  t.push_back(choice("numerics.order", family_order_names(), FamilyOrder::Search,
                     "family order: search (paper Fig. 3) or mirrored below the crack line",
                     [](Scene& s, FamilyOrder v) { s.numerics.order = v; }));
  t.push_back(choice("numerics.accumulator", accumulator_names(), AccumulatorKind::Plain,
                     "force sums: plain += or compensated (Neumaier)",
                     [](Scene& s, AccumulatorKind v) { s.numerics.accumulator = v; }));
  t.push_back(choice("numerics.kernel", kernel_names(), KernelKind::Fast,
                     "bond loop: fast (stencil kernel) or reference (straightforward gather); same bits",
                     [](Scene& s, KernelKind v) { s.numerics.kernel = v; }));
  t.push_back(choice("numerics.stretch", stretch_form_names(), StretchForm::Difference,
                     "bond stretch, r = xi + eta: difference (len r - len xi) / len xi, or stable (2 xi.eta + "
                     "eta.eta) / (len xi (len r + len xi)), the same number without cancellation at small strain",
                     [](Scene& s, StretchForm v) { s.numerics.stretch = v; }));
  t.push_back(number("numerics.time_step", 25e-9, 0, false, kInf, false, "time step dt, s (paper: 25 ns)",
                     [](Scene& s, double v) { s.numerics.time_step = v; }));
  t.push_back(boolean("numerics.allow_unstable_time_step", false,
                      "accept a time step above the Silling-Askari stability bound",
                      [](Scene& s, bool v) { s.numerics.allow_unstable_time_step = v; }));
  t.push_back(choice("numerics.integrator", integrator_names(), Integrator::VelocityVerlet,
                     "velocity_verlet (the paper's and the authors' code's); position_verlet: Stormer-Verlet with a "
                     "forward-Euler first step, the alternative the authors' code has commented out",
                     [](Scene& s, Integrator v) { s.numerics.integrator = v; }));
  t.push_back(choice("numerics.single_precision_part", single_precision_part_names(), SinglePrecisionPart::None,
                     "a double run with one part stored in float, as a Fortran `real` variable in double code: "
                     "the reference coordinates, u after every drift, each node's running force sum, or each "
                     "bond's stretch (numerics.scalar = double; reference kernel except displacements)",
                     [](Scene& s, SinglePrecisionPart v) { s.numerics.single_precision_part = v; }));
  {
    KeySpec k;
    k.path = "numerics.single_precision_constants";
    k.kind = ValueKind::ChoiceList;
    k.default_value = json::array();
    k.choices = {"delta", "micromodulus", "critical_stretch", "time_step", "traction"};
    k.allowed = "a list of " + join_choices(k.choices);
    k.doc = "constants written as single-precision literals in a double run: each one listed is rounded to float "
            "where it is made (c and s0 from the rounded delta), then used in double (numerics.scalar = double)";
    k.apply = [](Scene& s, const json& v) {
      SingleConstants& c = s.numerics.single_constants;
      c = SingleConstants{};
      for (const auto& item : v) {
        const auto name = item.get<std::string>();
        (name == "delta"          ? c.delta
         : name == "micromodulus" ? c.micromodulus
         : name == "time_step"    ? c.time_step
         : name == "traction"     ? c.traction
                                  : c.critical_stretch) = true;
      }
    };
    t.push_back(k);
  }

  // Controlled perturbations, run/perturbation.hpp.
  t.push_back(choice("perturbation.kind", perturbation_kind_names(), PerturbationKind::None,
                     "mirror-asymmetric perturbation of the upper half: none; coordinates (x, y += epsilon dx p; "
                     "runs on the reference kernel); traction (top row b_y *= 1 + epsilon p); velocity (v(0) = epsilon "
                     "sigma / sqrt(rho E) p); p: a fixed hash of the node index, max |p| = 1; random_grid: x, y += "
                     "epsilon dx p on every node of both halves, each independently of its mirror (reference kernel)",
                     [](Scene& s, PerturbationKind v) { s.perturbation.kind = v; }));
  // Up to a quarter: a node then stays within a quarter spacing of its lattice site, so no two
  // nodes meet and every bond keeps at least 1 - 2 sqrt(2) / 4 = 0.29 of its length (the
  // stability bound counts that, scene/derived.cpp).
  t.push_back(number("perturbation.epsilon", 1e-12, 1e-16, true, 0.25, true,
                     "relative size of the perturbation: largest change over its scale (dx, sigma / dx or "
                     "sigma / sqrt(rho E)); unused with kind none",
                     [](Scene& s, double v) { s.perturbation.epsilon = v; }));

  t.push_back(number("time.end", nullptr, 0, false, kInf, false,
                     "end time, s; if absent, the last snapshot time",
                     [](Scene& s, double v) { s.time.end = v; }));

  t.push_back(number_list("outputs.snapshots", json::array(), "times of field snapshots, s",
                          [](Scene& s, const std::vector<double>& v) { s.outputs.snapshots = v; }));
  {
    KeySpec k;
    k.path = "outputs.fields";
    k.kind = ValueKind::ChoiceList;
    k.default_value = json::array({"damage", "displacement"});
    k.choices = {"damage", "displacement", "velocity", "energy_density"};
    k.allowed = "a list of " + join_choices(k.choices);
    k.doc = "fields written at every snapshot (energy_density: eq. 7's W_i, costs one bond pass)";
    k.apply = [](Scene& s, const json& v) {
      s.outputs.fields.clear();
      for (const auto& f : v) {
        const auto name = f.get<std::string>();
        s.outputs.fields.push_back(name == "damage"         ? Field::Damage
                                   : name == "displacement" ? Field::Displacement
                                   : name == "velocity"     ? Field::Velocity
                                                            : Field::EnergyDensity);
      }
    };
    t.push_back(k);
  }
  t.push_back(boolean("outputs.mirror_pair.enabled", true, "record the mirror-pair probe (Table 1)",
                      [](Scene& s, bool v) { s.outputs.mirror_pair.enabled = v; }));
  t.push_back(point("outputs.mirror_pair.a", json::array({0.03, 0.01}), "probe node a: nearest node to this point",
                    [](Scene& s, Point p) { s.outputs.mirror_pair.a = p; }));
  t.push_back(point("outputs.mirror_pair.b", json::array({0.03, -0.01}), "probe node b: nearest node to this point",
                    [](Scene& s, Point p) { s.outputs.mirror_pair.b = p; }));
  t.push_back(number("outputs.mirror_pair.every", 0.5e-6, 0, false, kInf, false,
                     "probe sampling interval, s (5, 10, 30, 40 us are always sampled)",
                     [](Scene& s, double v) { s.outputs.mirror_pair.every = v; }));
  t.push_back(number("outputs.energies.every", 0.0, 0, true, kInf, false,
                     "energy sampling interval, s; 0 = energies not computed",
                     [](Scene& s, double v) { s.outputs.energies.every = v; }));
  t.push_back(number("outputs.crack.damage_threshold", 0.35, 0, false, 1, true, "nodes with D >= this form the crack",
                     [](Scene& s, double v) { s.outputs.crack.damage_threshold = v; }));
  t.push_back(number("outputs.crack.every", 0.5e-6, 0, false, kInf, false, "crack-tip sampling interval, s",
                     [](Scene& s, double v) { s.outputs.crack.every = v; }));
  t.push_back(number("outputs.crack.smoothing", 1e-6, 0, true, kInf, false, "tip-speed moving-average window, s",
                     [](Scene& s, double v) { s.outputs.crack.smoothing = v; }));
  t.push_back(number("outputs.crack.min_branch_length", 0.004, 0, false, kInf, false,
                     "a side branch shorter than this (m) is an arrested attempt, not a lasting branch",
                     [](Scene& s, double v) { s.outputs.crack.min_branch_length = v; }));
  return t;
}

size_t edit_distance(const std::string& a, const std::string& b) {
  std::vector<size_t> prev(b.size() + 1), cur(b.size() + 1);
  for (size_t j = 0; j <= b.size(); ++j) prev[j] = j;
  for (size_t i = 1; i <= a.size(); ++i) {
    cur[0] = i;
    for (size_t j = 1; j <= b.size(); ++j)
      cur[j] = std::min({prev[j] + 1, cur[j - 1] + 1, prev[j - 1] + (a[i - 1] == b[j - 1] ? 0 : 1)});
    std::swap(prev, cur);
  }
  return prev[b.size()];
}

std::string last_segment(const std::string& path) {
  const auto dot = path.rfind('.');
  return dot == std::string::npos ? path : path.substr(dot + 1);
}

}  // namespace

const std::vector<KeySpec>& scene_schema() {
  static const std::vector<KeySpec> schema = build_schema();
  return schema;
}

const KeySpec* find_key(const std::string& path) {
  for (const auto& k : scene_schema())
    if (k.path == path) return &k;
  return nullptr;
}

std::string nearest_key(const std::string& path, const std::vector<std::string>& known) {
  // A leaf under a section that exists ("conventions.vertex") is one of that section's keys
  // misspelt: only they are candidates (else a key elsewhere with a similar leaf, such as
  // numerics.kernel, could win).
  const auto section_end = path.rfind('.');
  if (section_end != std::string::npos) {
    const std::string section = path.substr(0, section_end + 1);
    std::vector<std::string> siblings;
    for (const auto& k : known)
      if (k.rfind(section, 0) == 0) siblings.push_back(k);
    if (!siblings.empty() && siblings.size() < known.size()) return nearest_key(path.substr(section.size()), siblings);
  }
  // Sections ("material", "outputs.crack") are candidates too, for a misspelt section name.
  std::vector<std::string> candidates = known;
  for (const auto& k : known)
    for (auto dot = k.find('.'); dot != std::string::npos; dot = k.find('.', dot + 1)) candidates.push_back(k.substr(0, dot));
  std::string best;
  size_t best_distance = std::numeric_limits<size_t>::max();
  for (const auto& candidate : candidates) {
    // A misspelt leaf under the right section ("grid.nz") and a leaf in the wrong section
    // ("nx") should both find their key: take the better of the two distances.
    const size_t d = std::min(edit_distance(path, candidate),
                              edit_distance(last_segment(path), last_segment(candidate)) + 1);
    if (d < best_distance) {
      best_distance = d;
      best = candidate;
    }
  }
  return best;
}

std::string schema_markdown() {
  std::ostringstream out;
  out << "| key | default | allowed | meaning |\n|---|---|---|---|\n";
  for (const auto& k : scene_schema()) {
    out << "| `" << k.path << "` | " << (k.default_value.is_null() ? "required" : "`" + k.default_value.dump() + "`")
        << " | " << k.allowed << " | " << k.doc << " |\n";
  }
  return out.str();
}

}  // namespace brittle
