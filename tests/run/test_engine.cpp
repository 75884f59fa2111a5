// law_constants (run/engine_impl.hpp): the scene's choices that the loops read reach the law
// whole, so a key the kernels read needs no line here (model/law_constants.hpp says where it goes).
#include "run/engine.hpp"
#include "support/test_support.hpp"

#include <gtest/gtest.h>

#include <type_traits>

namespace brittle {
namespace {

static_assert(std::is_base_of_v<FractureChoices, Scene::Fracture>, "the fracture section holds the loops' choices");
static_assert(std::is_base_of_v<NumericsChoices, Scene::Numerics>, "the numerics section holds the loops' choices");
static_assert(std::is_base_of_v<PrecrackChoices, Scene::Precrack>, "the pre-crack section holds the loops' choices");

// Every choice away from its default (schema.cpp's defaults: constant, false, difference, false),
// then each must arrive in the law.
TEST(LawConstants, TheLoopsChoicesArriveWhole) {
  const LoadedScene l = test::load(test::small_scene(), {{"fracture.model", "damage_dependent"},
                                                         {"fracture.break_before_force", "true"},
                                                         {"numerics.stretch", "stable"},
                                                         {"precrack.counts_as_damage", "true"}});
  const Grid<double> grid = make_grid<double>(l.scene.grid);
  const LawConstants<double> law = law_constants<double>(l.scene, grid);
  EXPECT_EQ(law.fracture.model, FractureModel::DamageDependent);
  EXPECT_TRUE(law.fracture.break_before_force);
  EXPECT_EQ(law.numerics.stretch, StretchForm::Stable);
  EXPECT_TRUE(law.precrack.counts_as_damage);
  // The spacings are the grid's: V = dx dy, here dx = dy = L / nx (cell-centred).
  EXPECT_EQ(law.volume, grid.dx * grid.dy);
}

}  // namespace
}  // namespace brittle
