#pragma once
// Fracture effects as policies (CabanaPD's Fracture / NoFracture): an elastic scene compiles to
// a loop with no stretch checks and no bond bookkeeping, and a loop asks its effect for a bond's
// critical stretch instead of testing which effect it runs. Both kernels dispatch on them.
#include "core/name_table.hpp"
#include "model/conventions.hpp"  // DamagePair

#include <utility>

namespace brittle {

// Which critical stretch a scene asks for (fracture.model): none, s0, or eq. 11's s_crit(D).
enum class FractureModel { None, Constant, DamageDependent };
inline const NameTable<FractureModel>& fracture_model_names() {
  static const NameTable<FractureModel> table = {{FractureModel::None, "none"}, {FractureModel::Constant, "constant"},
                                                 {FractureModel::DamageDependent, "damage_dependent"}};
  return table;
}

// Each policy: `breaks` (whether bonds can break), `reads_node_critical` (whether it needs each
// node's s_crit(D), refreshed from the damage of the previous step), and
// critical<L>(s0, pair, rule), the bond's critical stretch, where pair() gives the two ends'
// s_crit(D) (called only by the policies that read them) and L is the lanes' operations
// (model/bond_law.hpp).
struct NoFracture {
  static constexpr bool breaks = false;
  static constexpr bool reads_node_critical = false;
};

struct ConstantCritical {
  static constexpr bool breaks = true;
  static constexpr bool reads_node_critical = false;
  template <class L, class V, class Pair>
  static inline __attribute__((always_inline)) V critical(const V& s0, Pair, DamagePair = DamagePair::MinCritical) {
    return s0;
  }
};

struct DamageDependentCritical {
  static constexpr bool breaks = true;
  static constexpr bool reads_node_critical = true;
  // min(s_crit(D_i), s_crit(D_j)): symmetric in the two ends. The authors' max-damage pairing
  // (convention 5), s_crit(max(D_i, D_j)), is the larger of the two, as s_crit(D) does not decrease.
  template <class L, class V, class Pair>
  static inline __attribute__((always_inline)) V critical(const V&, Pair pair, DamagePair rule = DamagePair::MinCritical) {
    const auto [own, partner] = pair();
    if (rule == DamagePair::MaxDamage) return L::select(L::greater(partner, own), partner, own);
    return L::minimum(own, partner);
  }
};

}  // namespace brittle
