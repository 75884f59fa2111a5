// The keys of the controlled runs of the double-precision puzzle (studies/puzzle.json): defaults are
// today's behaviour, each key goes to the kernel that can serve it, and what has no meaning is
// refused with the key's name.
#include "core/errors.hpp"
#include "support/test_support.hpp"

#include <gtest/gtest.h>

namespace {

using namespace brittle;

TEST(PuzzleKeys, DefaultsAreTodaysBehaviourOnTheFastKernel) {
  const LoadedScene l = test::load(test::small_scene());
  EXPECT_EQ(l.scene.numerics.single_precision_part, SinglePrecisionPart::None);
  EXPECT_FALSE(l.scene.numerics.single_constants.any());
  EXPECT_EQ(l.scene.numerics.integrator, Integrator::VelocityVerlet);
  EXPECT_EQ(l.scene.grid.coordinate_decimals, 0);
  EXPECT_EQ(l.scene.precrack.test, PrecrackTest::Lattice);
  EXPECT_EQ(l.scene.conventions.horizon, HorizonRule::Uniform);
  EXPECT_EQ(l.scene.numerics.kernel, KernelKind::Fast);
  EXPECT_EQ(reference_only_keys(l.scene), "");
  EXPECT_EQ(l.resolved["numerics"]["single_precision_constants"], nlohmann::json::array());
  EXPECT_EQ(l.resolved["conventions"]["horizon"], "uniform");
}

TEST(PuzzleKeys, EachKeyRunsOnAKernelThatServesIt) {
  auto kernel = [](const Overrides& set) { return test::load(test::small_scene(), set).scene.numerics.kernel; };
  // engine-side: the fast kernel serves them
  EXPECT_EQ(kernel({{"numerics.single_precision_part", "displacements"}}), KernelKind::Fast);
  EXPECT_EQ(kernel({{"numerics.single_precision_constants", "[\"delta\",\"traction\"]"}}), KernelKind::Fast);
  EXPECT_EQ(kernel({{"numerics.integrator", "position_verlet"}}), KernelKind::Fast);
  // in the bond loop or off the uniform grid: the reference kernel
  for (const Overrides& set : std::vector<Overrides>{{{"numerics.single_precision_part", "coordinates"}},
                                                     {{"numerics.single_precision_part", "force_sums"}},
                                                     {{"numerics.single_precision_part", "stretch"}},
                                                     {{"grid.coordinate_decimals", "8"}},
                                                     {{"precrack.test", "segment"}},
                                                     {{"conventions.horizon", "per_node"}}})
    EXPECT_EQ(kernel(set), KernelKind::Reference) << set[0].first;
  const std::string fast = test::refusal({{"precrack.test", "segment"}, {"numerics.kernel", "fast"}});
  EXPECT_EQ(fast.rfind("numerics.kernel |", 0), 0u) << fast;
  EXPECT_NE(fast.find("precrack.test = segment"), std::string::npos) << fast;
}

TEST(PuzzleKeys, ConstantsListParsesEachName) {
  const SingleConstants c =
      test::load(test::small_scene(), {{"numerics.single_precision_constants", "[\"micromodulus\",\"time_step\"]"}})
          .scene.numerics.single_constants;
  EXPECT_FALSE(c.delta);
  EXPECT_TRUE(c.micromodulus);
  EXPECT_FALSE(c.critical_stretch);
  EXPECT_TRUE(c.time_step);
  EXPECT_FALSE(c.traction);
}

TEST(PuzzleKeys, MeaninglessCombinationsAreRefusedWithTheKey) {
  const std::string not_double = test::refusal({{"numerics.scalar", "float"}, {"numerics.single_precision_part", "stretch"}});
  EXPECT_EQ(not_double.rfind("numerics.single_precision_part |", 0), 0u) << not_double;
  EXPECT_NE(not_double.find("allowed here: none"), std::string::npos) << not_double;
  const std::string constants = test::refusal({{"numerics.scalar", "long double"}, {"numerics.single_precision_constants", "[\"delta\"]"}});
  EXPECT_EQ(constants.rfind("numerics.single_precision_constants |", 0), 0u) << constants;
  const std::string kahan = test::refusal({{"numerics.accumulator", "kahan"}, {"numerics.single_precision_part", "force_sums"}});
  EXPECT_EQ(kahan.rfind("numerics.single_precision_part |", 0), 0u) << kahan;
  const std::string stable = test::refusal({{"numerics.stretch", "stable"}, {"numerics.single_precision_part", "stretch"}});
  EXPECT_EQ(stable.rfind("numerics.single_precision_part |", 0), 0u) << stable;
  const std::string preload = test::refusal({{"loading.mode", "preloaded"}, {"numerics.integrator", "position_verlet"}});
  EXPECT_EQ(preload.rfind("numerics.integrator |", 0), 0u) << preload;
  const std::string unknown = test::refusal({{"numerics.single_precision_constants", "[\"density\"]"}});
  EXPECT_EQ(unknown.rfind("numerics.single_precision_constants[0] |", 0), 0u) << unknown;
  const std::string decimals = test::refusal({{"grid.coordinate_decimals", "18"}});
  EXPECT_EQ(decimals.rfind("grid.coordinate_decimals |", 0), 0u) << decimals;
  const std::string part = test::refusal({{"numerics.single_precision_part", "velocities"}});
  EXPECT_NE(part.find("none|coordinates|displacements|force_sums|stretch"), std::string::npos) << part;
}

}  // namespace
