#pragma once
// Fracture effects as tag types (CabanaPD's Fracture / NoFracture): an elastic scene
// compiles to a loop with no stretch checks and no bond bookkeeping. Both kernels dispatch
// on them.
namespace brittle {

struct NoFracture {};
struct ConstantCritical {};
struct DamageDependentCritical {};

}  // namespace brittle
