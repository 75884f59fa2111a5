#pragma once
// The law's constants in the run's scalar type (CabanaPD keeps the law apart from the loop).
#include "model/material.hpp"
#include "model/fracture_effects.hpp"  // FractureModel
#include "model/stretch_form.hpp"

namespace brittle {

// The scene's choices that the bond loops read, one struct per section of the scene. The scene's
// sections derive from them (scene/scene.hpp) and the law receives them whole (law_constants in
// run/engine_impl.hpp), so a scene key the kernels read is a field here, its entry in
// scene/schema.cpp, and its use in the loops.
struct FractureChoices {
  FractureModel model = FractureModel::Constant;
  bool break_before_force = false;
};
struct NumericsChoices {
  StretchForm stretch = StretchForm::Difference;
};
struct PrecrackChoices {
  bool counts_as_damage = false;  // count the never-created pre-crack bonds in D's denominator
};

template <class S> struct LawConstants {
  S c_volume{0};  // c V_j: every partner has the same volume dx^2
  S volume{0};
  S density{0};
  S s0{0};
  DamageDependentCriticalStretch<S> damage_dependent{};
  FractureChoices fracture;
  NumericsChoices numerics;
  PrecrackChoices precrack;
};

}  // namespace brittle
