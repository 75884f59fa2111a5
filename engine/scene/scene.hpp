#pragma once
// A scene: what to simulate, in SI units, after parsing and validation. Every value here has
// passed the schema (scene/schema.cpp); nothing downstream re-checks user input.
#include "core/name_table.hpp"
#include "core/scalar.hpp"
#include "core/single_precision.hpp"
#include "core/summation.hpp"
#include "discretization/grid.hpp"
#include "discretization/precrack.hpp"
#include "discretization/stencil.hpp"
#include "integrator/position_verlet.hpp"
#include "model/conventions.hpp"
#include "model/fracture_effects.hpp"  // FractureModel
#include "model/law_constants.hpp"     // the sections' choices the kernels read
#include "model/stretch_form.hpp"

#include <nlohmann/json.hpp>

#include <string>
#include <utility>
#include <vector>

namespace brittle {

enum class KernelKind { Reference, Fast };
inline const NameTable<KernelKind>& kernel_names() {
  static const NameTable<KernelKind> table = {{KernelKind::Fast, "fast"}, {KernelKind::Reference, "reference"}};
  return table;
}

enum class Field { Damage, Displacement, Velocity, EnergyDensity };
inline const NameTable<Field>& field_names() {
  static const NameTable<Field> table = {{Field::Damage, "damage"}, {Field::Displacement, "displacement"},
                                         {Field::Velocity, "velocity"}, {Field::EnergyDensity, "energy_density"}};
  return table;
}

enum class PerturbationKind { None, Coordinates, Traction, Velocity, RandomGrid };
inline const NameTable<PerturbationKind>& perturbation_kind_names() {
  static const NameTable<PerturbationKind> table = {{PerturbationKind::None, "none"},
                                                    {PerturbationKind::Coordinates, "coordinates"},
                                                    {PerturbationKind::Traction, "traction"},
                                                    {PerturbationKind::Velocity, "velocity"},
                                                    {PerturbationKind::RandomGrid, "random_grid"}};
  return table;
}

enum class LoadingMode { Sudden, Preloaded };
inline const NameTable<LoadingMode>& loading_mode_names() {
  static const NameTable<LoadingMode> table = {{LoadingMode::Sudden, "sudden"}, {LoadingMode::Preloaded, "preloaded"}};
  return table;
}

struct Scene {
  std::string name;
  std::string description;

  struct Material {
    double density = 0;          // kg/m^3
    double youngs_modulus = 0;   // Pa
    double fracture_energy = 0;  // J/m^2
  } material;

  struct Grid : GridSpec {       // nx, ny, length (m, along x; dx = length / nx), frame
    double horizon_factor = 0;   // m: delta = m * dx
    int coordinate_decimals = 0; // > 0: coordinates printed with this many decimals and read back
  } grid;

  struct Precrack : PrecrackChoices {  // and counts_as_damage
    bool enabled = true;
    PrecrackTest test = PrecrackTest::Lattice;
  } precrack;

  struct Loading {
    double traction = 0;         // Pa, on the top (+y) and bottom (-y) node rows
    // preloaded: start from the static equilibrium under preload_fraction * sigma_crit at
    // rest, then raise the traction linearly to `traction` over rise_time.
    LoadingMode mode = LoadingMode::Sudden;
    double preload_fraction = 0;  // of sigma_crit, the largest static traction that breaks no bond
    double rise_time = 0;         // s
  } loading;

  struct Fracture : FractureChoices {  // and model, break_before_force
    double alpha = 0, beta = 0, gamma = 1;  // eq. 11 of the paper
  } fracture;

  Conventions conventions;  // the authors' code's unstated choices (model/conventions.hpp)

  struct Numerics : NumericsChoices {  // and stretch
    ScalarKind scalar = ScalarKind::Double;
    RoundingMode rounding = RoundingMode::Nearest;
    std::uint64_t rounding_seed = 0;  // the stochastic rounding's draws (core/stochastic_rounding.hpp)
    FamilyOrder order = FamilyOrder::Search;
    AccumulatorKind accumulator = AccumulatorKind::Plain;
    KernelKind kernel = KernelKind::Fast;
    double time_step = 0;                   // s
    bool allow_unstable_time_step = false;  // explicit override of the stability check
    // Controlled tests of single precision inside a double run (core/single_precision.hpp).
    SinglePrecisionPart single_precision_part = SinglePrecisionPart::None;
    SingleConstants single_constants;
    Integrator integrator = Integrator::VelocityVerlet;
  } numerics;

  // A mirror-asymmetric perturbation of relative size epsilon (run/perturbation.hpp).
  struct Perturbation {
    PerturbationKind kind = PerturbationKind::None;
    double epsilon = 0;
    // Coordinates and random_grid move nodes off the uniform grid.
    bool moves_nodes() const { return kind == PerturbationKind::Coordinates || kind == PerturbationKind::RandomGrid; }
  } perturbation;

  struct Time {
    double end = 0;  // s; the scene's time.end, or the last time an output needs
  } time;

  struct Outputs {
    std::vector<double> snapshots;  // s
    std::vector<Field> fields;      // written at every snapshot
    struct MirrorPair {
      bool enabled = true;
      Point a, b;                   // m, symmetric frame
      double every = 0;             // s
    } mirror_pair;
    struct Energies {
      double every = 0;             // s; 0 = not computed
    } energies;
    struct Crack {
      double damage_threshold = 0;  // nodes with D >= this form the crack
      double every = 0;             // s; tip sampling interval
      double smoothing = 0;         // s; window of the tip-speed moving average
      double min_branch_length = 0; // m; shorter side branches are attempts, not lasting branches
    } crack;
  } outputs;

  bool has_fracture() const { return fracture.model != FractureModel::None; }
  bool wants_field(Field f) const;
};

// Parsed scene plus the fully resolved JSON (every key, defaults filled in) it came from.
struct LoadedScene {
  Scene scene;
  nlohmann::json resolved;
};

// `KEY=VALUE` overrides from the command line, applied before validation.
using Overrides = std::vector<std::pair<std::string, std::string>>;

LoadedScene load_scene_file(const std::string& path, const Overrides& overrides);
LoadedScene load_scene_json(const nlohmann::json& document, const Overrides& overrides);
// `origin` names the text in messages (a file name).
LoadedScene load_scene_text(const std::string& text, const std::string& origin, const Overrides& overrides);
// Parses "KEY=VALUE" (the form --set takes); throws InputError if it has no '='.
std::pair<std::string, std::string> parse_override(const std::string& text);

const char* frame_name(Frame f);
const char* order_name(FamilyOrder o);
const char* fracture_model_name(FractureModel m);
const char* kernel_name(KernelKind k);
const char* field_name(Field f);
const char* perturbation_kind_name(PerturbationKind k);
// Why the fast kernel cannot run the scene ("" if it can): the one statement of it, which
// cross-validation follows (such scenes run on the reference kernel), `brittle check` prints and
// the kernel's construction asserts.
std::string kernel_reason(const Scene& s);
// The keys in force that only the reference kernel serves, named for a message ("" if none):
// the conventions' and the controlled numerics tests' (node coordinates off the uniform grid,
// per-node horizons, the segment pre-crack test, single-precision sums or stretches).
std::string reference_only_keys(const Scene& s);

}  // namespace brittle
