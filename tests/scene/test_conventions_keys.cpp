// The conventions.* keys (issue 19): defaults are the paper's reading, the preset selects the
// authors' code's set, explicit keys override it, and the kernel follows what the set needs.
#include "core/errors.hpp"
#include "support/test_support.hpp"

#include <gtest/gtest.h>

namespace {

using namespace brittle;

TEST(ConventionKeys, DefaultsAreThePaperReadingOnTheFastKernel) {
  const LoadedScene l = test::load(test::small_scene());
  const Conventions& c = l.scene.conventions;
  EXPECT_TRUE(c.is_paper());
  EXPECT_FALSE(l.scene.grid.vertex);
  EXPECT_FALSE(l.scene.precrack.counts_as_damage);
  EXPECT_EQ(l.scene.numerics.kernel, KernelKind::Fast);
  EXPECT_EQ(l.resolved["conventions"]["preset"], "paper");
  EXPECT_EQ(l.resolved["conventions"]["damage_update"], "lagged");
}

TEST(ConventionKeys, PresetSelectsTheAuthorsSetAndExplicitKeysWin) {
  const LoadedScene l = test::load(test::small_scene(), {{"conventions.preset", "authors_code"}});
  const Conventions& c = l.scene.conventions;
  EXPECT_EQ(c.node_placement, NodePlacement::Vertex);
  EXPECT_EQ(c.partial_volume, PartialVolume::Linear);
  EXPECT_EQ(c.micromodulus, MicromodulusForm::Authors);
  EXPECT_EQ(c.edge_rows, EdgeRows::Unbreakable);
  EXPECT_EQ(c.damage_pair, DamagePair::MaxDamage);
  EXPECT_EQ(c.damage_update, DamageUpdate::InLoop);
  EXPECT_TRUE(l.scene.precrack.counts_as_damage);
  EXPECT_TRUE(l.scene.grid.vertex);
  EXPECT_EQ(l.scene.numerics.kernel, KernelKind::Reference);
  // The resolved scene records what is in force, so a summary's scene reloads to the same run.
  EXPECT_EQ(l.resolved["conventions"]["damage_update"], "in_loop");
  EXPECT_EQ(test::load(l.resolved).scene.conventions.damage_pair, DamagePair::MaxDamage);

  const LoadedScene o = test::load(test::small_scene(), {{"conventions.preset", "authors_code"},
                                                         {"conventions.damage_update", "lagged"},
                                                         {"precrack.counts_as_damage", "false"}});
  EXPECT_EQ(o.scene.conventions.damage_update, DamageUpdate::Lagged);
  EXPECT_FALSE(o.scene.precrack.counts_as_damage);
  EXPECT_EQ(o.scene.conventions.damage_pair, DamagePair::MaxDamage);  // still the preset's
}

TEST(ConventionKeys, TheMicromodulusAloneStaysOnTheFastKernel) {
  EXPECT_EQ(test::load(test::small_scene(), {{"conventions.micromodulus", "authors"}}).scene.numerics.kernel,
            KernelKind::Fast);
  EXPECT_EQ(test::load(test::small_scene(), {{"conventions.damage_pair", "max_damage"}}).scene.numerics.kernel,
            KernelKind::Reference);
}

TEST(ConventionKeys, BadValuesAndImpossibleKernelsAreRefusedWithTheKey) {
  const std::string bad = test::refusal({{"conventions.damage_update", "eventually"}});
  EXPECT_EQ(bad.rfind("conventions.damage_update |", 0), 0u) << bad;
  EXPECT_NE(bad.find("lagged|in_loop"), std::string::npos) << bad;
  const std::string preset = test::refusal({{"conventions.preset", "fortran"}});
  EXPECT_NE(preset.find("paper|authors_code"), std::string::npos) << preset;
  const std::string fast = test::refusal({{"conventions.partial_volume", "linear"}, {"numerics.kernel", "fast"}});
  EXPECT_EQ(fast.rfind("numerics.kernel |", 0), 0u) << fast;
  EXPECT_NE(fast.find("allowed here: reference"), std::string::npos) << fast;
}

}  // namespace
