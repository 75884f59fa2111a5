#pragma once
// Fracture effects as tag types (CabanaPD's Fracture / NoFracture): an elastic scene
// compiles to a loop with no stretch checks and no bond bookkeeping. Both kernels dispatch
// on them.
namespace brittle {

// Which critical stretch a scene asks for (fracture.model): none, s0, or eq. 11's s_crit(D).
enum class FractureModel { None, Constant, DamageDependent };

struct NoFracture {};
struct ConstantCritical {};
struct DamageDependentCritical {};

}  // namespace brittle
