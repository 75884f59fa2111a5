#pragma once
// The choices the paper leaves unstated and the authors' code makes (the facts and
// their sources are in docs/authors-code-conventions.md). Each default is brittle's reading of
// the paper, so a scene that names none of them computes what it always did.
#include "core/name_table.hpp"
#include "model/material.hpp"

#include <string>

namespace brittle {

enum class ConventionPreset { Paper, AuthorsCode };
inline const NameTable<ConventionPreset>& convention_preset_names() {
  static const NameTable<ConventionPreset> table = {{ConventionPreset::Paper, "paper"},
                                                    {ConventionPreset::AuthorsCode, "authors_code"}};
  return table;
}

enum class NodePlacement { CellCentred, Vertex };      // 1: dx = L/nx, or nodes on the vertices
inline const NameTable<NodePlacement>& node_placement_names() {
  static const NameTable<NodePlacement> table = {{NodePlacement::CellCentred, "cell_centred"},
                                                 {NodePlacement::Vertex, "vertex"}};
  return table;
}

enum class PartialVolume { None, Linear };             // 2: the (delta + r - |xi|) / (2 r) factor
inline const NameTable<PartialVolume>& partial_volume_names() {
  static const NameTable<PartialVolume> table = {{PartialVolume::None, "none"}, {PartialVolume::Linear, "linear"}};
  return table;
}

enum class MicromodulusForm { Eq8, Authors };          // 3: 9E or 13.5E / (pi delta^3)
inline const NameTable<MicromodulusForm>& micromodulus_form_names() {
  static const NameTable<MicromodulusForm> table = {{MicromodulusForm::Eq8, "eq8"},
                                                    {MicromodulusForm::Authors, "authors"}};
  return table;
}

enum class EdgeRows { Breakable, Unbreakable };        // 4: bonds with an end on a loaded row never fail
inline const NameTable<EdgeRows>& edge_rows_names() {
  static const NameTable<EdgeRows> table = {{EdgeRows::Breakable, "breakable"}, {EdgeRows::Unbreakable, "unbreakable"}};
  return table;
}

enum class DamagePair { MinCritical, MaxDamage };      // 5: eq. 11 of which end's damage
inline const NameTable<DamagePair>& damage_pair_names() {
  static const NameTable<DamagePair> table = {{DamagePair::MinCritical, "min_scrit"},
                                              {DamagePair::MaxDamage, "max_damage"}};
  return table;
}

enum class DamageUpdate { Lagged, InLoop };            // 6: damage refreshed as the node loop reaches it
inline const NameTable<DamageUpdate>& damage_update_names() {
  static const NameTable<DamageUpdate> table = {{DamageUpdate::Lagged, "lagged"}, {DamageUpdate::InLoop, "in_loop"}};
  return table;
}

enum class HorizonRule { Uniform, PerNode };           // delta = m max(dx, dy), or m h_i of each node's element edges
inline const NameTable<HorizonRule>& horizon_rule_names() {
  static const NameTable<HorizonRule> table = {{HorizonRule::Uniform, "uniform"}, {HorizonRule::PerNode, "per_node"}};
  return table;
}

struct Conventions {
  ConventionPreset preset = ConventionPreset::Paper;
  NodePlacement node_placement = NodePlacement::CellCentred;
  PartialVolume partial_volume = PartialVolume::None;
  MicromodulusForm micromodulus = MicromodulusForm::Eq8;
  EdgeRows edge_rows = EdgeRows::Breakable;
  DamagePair damage_pair = DamagePair::MinCritical;
  DamageUpdate damage_update = DamageUpdate::Lagged;
  // Not in the preset (it is read from the code after the preset was judged): the per-node horizon
  // of discretization/element_spacing.hpp, with the node's own c, s0 and family.
  HorizonRule horizon = HorizonRule::Uniform;
  // (7, pre-cut bonds count as damage, is precrack.counts_as_damage.)

  // Why the fast kernel cannot serve these conventions ("" if it can): its stencil keeps one
  // partner volume, one spacing and one decision per bond for the whole grid.
  std::string reference_kernel_reason() const {
    std::string why;
    auto add = [&](const char* key) { why += std::string(why.empty() ? "" : ", ") + key; };
    if (node_placement == NodePlacement::Vertex) add("conventions.node_placement = vertex (per-partner volumes, dx != dy)");
    if (partial_volume == PartialVolume::Linear) add("conventions.partial_volume = linear (per-partner volume factors)");
    if (edge_rows == EdgeRows::Unbreakable) add("conventions.edge_rows = unbreakable (per-node break flag)");
    if (damage_pair == DamagePair::MaxDamage) add("conventions.damage_pair = max_damage");
    if (damage_update == DamageUpdate::InLoop) add("conventions.damage_update = in_loop (sequential, per-end bond state)");
    if (horizon == HorizonRule::PerNode) add("conventions.horizon = per_node (per-node c, s0 and family)");
    return why;
  }
  bool is_paper() const { return reference_kernel_reason().empty() && micromodulus == MicromodulusForm::Eq8; }
};

// Convention 3. The authors' code builds c as 6E / (pi delta^3 (1 + nu)(1 - 2 nu)) at nu = 1/3
// (13.5 E / (pi delta^3)) and keeps G0 = c s0^2 delta^4 / 4, so s0 = sqrt(8 pi G0 / (27 E delta)).
template <class S> S micromodulus_of(MicromodulusForm form, const S& youngs_modulus, const S& delta) {
  if (form == MicromodulusForm::Eq8) return micromodulus<S>(youngs_modulus, delta);
  return S(27) * youngs_modulus / (S(2) * pi_of<S>() * delta * delta * delta);
}

template <class S>
S critical_stretch_of(MicromodulusForm form, const S& fracture_energy, const S& youngs_modulus, const S& delta) {
  if (form == MicromodulusForm::Eq8) return critical_stretch<S>(fracture_energy, youngs_modulus, delta);
  return sqrt(S(8) * pi_of<S>() * fracture_energy / (S(27) * youngs_modulus * delta));
}

}  // namespace brittle
