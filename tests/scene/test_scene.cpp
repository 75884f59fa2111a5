// Scene parsing and validation: defaults, overrides, and one clear error per bad input.
#include "core/errors.hpp"
#include "scene/schema.hpp"
#include "support/test_support.hpp"

#include <gtest/gtest.h>

#include <regex>

namespace {

using namespace brittle;
using nlohmann::json;

// The InputError a scene raises; fails the test if it loads.
InputError error_of(const json& scene, const Overrides& overrides = {}) {
  try {
    test::load(scene, overrides);
  } catch (const InputError& e) {
    return e;
  }
  ADD_FAILURE() << "scene loaded but should have been refused: " << scene.dump();
  return InputError("", "");
}

TEST(Scene, DefaultsAreTheBenchmark) {
  const Scene s = test::load({{"name", "x"}, {"time", {{"end", 1e-6}}}}).scene;
  EXPECT_EQ(s.material.density, 2235.0);           // paper Sec. 1.2: Duran 50
  EXPECT_EQ(s.material.youngs_modulus, 65e9);
  EXPECT_EQ(s.material.fracture_energy, 204.0);
  EXPECT_EQ(s.grid.nx, 404);                        // the medium grid of Fig. 4
  EXPECT_EQ(s.grid.ny, 162);
  EXPECT_EQ(s.grid.horizon_factor, 4.01);
  EXPECT_EQ(s.numerics.time_step, 25e-9);
  EXPECT_EQ(s.loading.traction, 12e6);
  EXPECT_EQ(s.fracture.model, FractureModel::Constant);
  EXPECT_FALSE(s.fracture.break_before_force);      // the authors' and LAMMPS's convention
  EXPECT_EQ(s.outputs.mirror_pair.a.x, 0.03);      // Table 1's probe pair
  EXPECT_EQ(s.outputs.mirror_pair.b.y, -0.01);
  EXPECT_EQ(s.outputs.crack.damage_threshold, 0.35);
}

TEST(Scene, OverridesUseTheDottedKeys) {
  const Scene s = test::load(test::small_scene(), {{"grid.nx", "203"},
                                                   {"grid.ny", "82"},
                                                   {"grid.frame", "biased"},
                                                   {"numerics.scalar", "long double"},
                                                   {"numerics.order", "mirrored"},
                                                   {"numerics.accumulator", "kahan"},
                                                   {"fracture.model", "damage_dependent"},
                                                   {"fracture.break_before_force", "true"},
                                                   {"material.density", "2500"},
                                                   {"material.youngs_modulus", "7e10"},
                                                   {"material.fracture_energy", "100"},
                                                   {"loading.traction", "2.7e7"},
                                                   {"time.end", "1e-6"},
                                                   {"outputs.snapshots", "[5e-7, 1e-6]"}})
                      .scene;
  EXPECT_EQ(s.grid.nx, 203);
  EXPECT_EQ(s.grid.ny, 82);
  EXPECT_EQ(s.grid.frame, Frame::Biased);
  EXPECT_EQ(s.numerics.scalar, ScalarKind::LongDouble);
  EXPECT_EQ(s.numerics.order, FamilyOrder::Mirrored);
  EXPECT_EQ(s.numerics.accumulator, AccumulatorKind::Kahan);
  EXPECT_EQ(s.fracture.model, FractureModel::DamageDependent);
  EXPECT_TRUE(s.fracture.break_before_force);
  EXPECT_EQ(s.material.density, 2500.0);
  EXPECT_EQ(s.material.youngs_modulus, 7e10);
  EXPECT_EQ(s.material.fracture_energy, 100.0);
  EXPECT_EQ(s.loading.traction, 2.7e7);
  EXPECT_EQ(s.time.end, 1e-6);
  EXPECT_EQ(s.outputs.snapshots, (std::vector<double>{5e-7, 1e-6}));
}

TEST(Scene, EndDefaultsToLastSnapshot) {
  json scene = test::small_scene();
  scene["time"].erase("end");
  scene["outputs"]["snapshots"] = {2.5e-7, 7.5e-7};
  EXPECT_EQ(test::load(scene).scene.time.end, 7.5e-7);
  scene["outputs"]["snapshots"] = json::array();
  EXPECT_EQ(error_of(scene).key(), "time.end");
}

TEST(Scene, UnknownKeySuggestsTheNearest) {
  json scene = test::small_scene();
  scene["grid"]["nz"] = 3;
  const auto e = error_of(scene);
  EXPECT_EQ(e.key(), "grid.nz");
  EXPECT_NE(std::string(e.what()).find("did you mean 'grid.nx'"), std::string::npos) << e.what();
  EXPECT_NE(std::string(error_of(test::small_scene(), {{"numerics.scaler", "float"}}).what()).find("numerics.scalar"),
            std::string::npos);
  json top = test::small_scene();
  top["materials"] = json::object();
  EXPECT_NE(std::string(error_of(top).what()).find("did you mean 'material'"), std::string::npos) << error_of(top).what();
}

TEST(Scene, UnknownKeyUnderAKnownSectionSuggestsASibling) {
  // Keys of the same section first: 'conventions.vertex' used to get 'numerics.kernel' (its
  // leaf is 3 edits from 'kernel'); 'vertex' is a value of conventions.node_placement.
  auto suggestion = [](const std::string& key) {
    return std::string(error_of(test::small_scene(), {{key, "1"}}).what());
  };
  EXPECT_NE(suggestion("conventions.vertex").find("did you mean 'conventions.node_placement'"), std::string::npos)
      << suggestion("conventions.vertex");
  EXPECT_NE(suggestion("conventions.damage_updte").find("did you mean 'conventions.damage_update'"), std::string::npos)
      << suggestion("conventions.damage_updte");
  EXPECT_NE(suggestion("conventions.edge_row").find("did you mean 'conventions.edge_rows'"), std::string::npos)
      << suggestion("conventions.edge_row");
  // A leaf in the wrong section still finds its key elsewhere.
  EXPECT_NE(suggestion("nx").find("did you mean 'grid.nx'"), std::string::npos) << suggestion("nx");
}

TEST(Scene, WrongTypesAreNamed) {
  EXPECT_EQ(error_of(test::small_scene(), {{"grid.nx", "\"many\""}}).key(), "grid.nx");
  EXPECT_EQ(error_of(test::small_scene(), {{"grid.nx", "40.5"}}).key(), "grid.nx");
  EXPECT_EQ(error_of(test::small_scene(), {{"fracture.break_before_force", "1"}}).key(), "fracture.break_before_force");
  EXPECT_EQ(error_of(test::small_scene(), {{"numerics.scalar", "half"}}).key(), "numerics.scalar");
  EXPECT_EQ(error_of(test::small_scene(), {{"outputs.snapshots", "[1e-7, \"x\"]"}}).key(), "outputs.snapshots[1]");
  json scene = test::small_scene();
  scene["grid"] = 5;
  EXPECT_EQ(error_of(scene).key(), "grid");
}

TEST(Scene, NonFiniteZeroAndNegativeValuesAreRefused) {
  for (const char* key : {"material.density", "material.youngs_modulus", "material.fracture_energy",
                          "numerics.time_step", "grid.length"}) {
    EXPECT_EQ(error_of(test::small_scene(), {{key, "0"}}).key(), key);
    EXPECT_EQ(error_of(test::small_scene(), {{key, "-1"}}).key(), key);
    EXPECT_EQ(error_of(test::small_scene(), {{key, "1e999"}}).key(), key);  // parses as infinity
    EXPECT_EQ(error_of(test::small_scene(), {{key, "nan"}}).key(), key);    // not JSON: a string
  }
  const std::string message = error_of(test::small_scene(), {{"material.density", "-1"}}).what();
  EXPECT_NE(message.find("allowed: a number > 0"), std::string::npos) << message;
  EXPECT_EQ(error_of(test::small_scene(), {{"loading.traction", "-1e6"}}).key(), "loading.traction");
}

TEST(Scene, OddNyIsRefused) {
  const auto e = error_of(test::small_scene(41, 17));
  EXPECT_EQ(e.key(), "grid.ny");
  EXPECT_NE(std::string(e.what()).find("even"), std::string::npos);
}

TEST(Scene, GridTooSmallForTheHorizonIsRefused) {
  // m = 4.01: a complete family needs 2*4 + 2 = 10 nodes across.
  EXPECT_EQ(error_of(test::small_scene(9, 16)).key(), "grid.nx");
  EXPECT_NO_THROW(test::load(test::small_scene(10, 10)));
  EXPECT_EQ(error_of(test::small_scene(41, 16), {{"grid.horizon_factor", "0.9"}}).key(), "grid.horizon_factor");
}

TEST(Scene, ProbeOffThePlateIsRefused) {
  const auto e = error_of(test::small_scene(), {{"outputs.mirror_pair.a", "[0.03, 0.5]"}});
  EXPECT_EQ(e.key(), "outputs.mirror_pair.a");
  EXPECT_NE(std::string(e.what()).find("off the plate"), std::string::npos);
}

// On a vertex grid the plate is grid.width wide whatever nx and ny (the authors' node placement,
// model/conventions.hpp): nodes on its edges at y = +-width / 2. Here 41 x 16 over L = 0.1 m with
// width 0.02 m: a probe on the edge row (y = 0.01 m) is on the plate, one just beyond it is not,
// though it lies within the cell-centred extent ny L / nx / 2 = 16 x 0.1 / 41 / 2 = 0.0195 m.
TEST(Scene, ProbeOnAVertexGridIsCheckedAgainstItsWidth) {
  const std::vector<std::pair<std::string, std::string>> vertex = {{"conventions.node_placement", "vertex"},
                                                                   {"grid.width", "0.02"}};
  auto with_probe = [&](const std::string& point) {
    auto set = vertex;
    set.push_back({"outputs.mirror_pair.a", point});
    return set;
  };
  EXPECT_NO_THROW(test::load(test::small_scene(), with_probe("[0.03, 0.01]")));
  EXPECT_EQ(error_of(test::small_scene(), with_probe("[0.03, 0.0101]")).key(), "outputs.mirror_pair.a");
}

TEST(Scene, UnstableTimeStepIsRefusedUnlessAllowed) {
  // 41 x 16 grid: bound ~ 6.6e-7 s; 1e-6 s is above it.
  const auto e = error_of(test::small_scene(), {{"numerics.time_step", "1e-6"}, {"time.end", "1e-5"}});
  EXPECT_EQ(e.key(), "numerics.time_step");
  EXPECT_NE(std::string(e.what()).find("stability bound"), std::string::npos);
  EXPECT_NO_THROW(test::load(test::small_scene(), {{"numerics.time_step", "1e-6"},
                                                   {"time.end", "1e-5"},
                                                   {"numerics.allow_unstable_time_step", "true"}}));
}

TEST(Scene, OutputTimesMustBeWholeSteps) {
  EXPECT_EQ(error_of(test::small_scene(), {{"time.end", "1.01e-7"}}).key(), "time.end");
  EXPECT_EQ(error_of(test::small_scene(), {{"outputs.snapshots", "[1.01e-7]"}}).key(), "outputs.snapshots[0]");
  EXPECT_EQ(error_of(test::small_scene(), {{"outputs.snapshots", "[5e-6]"}}).key(), "outputs.snapshots[0]");
}

TEST(Scene, NamesCannotEscapeTheOutputDirectory) {
  for (const char* name : {"../x", "a/b", "..", "", "a b"}) {
    json scene = test::small_scene();
    scene["name"] = name;
    EXPECT_EQ(error_of(scene).key(), "name") << name;
  }
}

TEST(Scene, ResolvedSceneHasEveryKey) {
  const auto loaded = test::load(test::small_scene());
  for (const auto& k : scene_schema()) {
    const auto pointer = json::json_pointer("/" + std::regex_replace(k.path, std::regex("\\."), "/"));
    EXPECT_TRUE(loaded.resolved.contains(pointer)) << k.path;
  }
}

}  // namespace

namespace {

TEST(Scene, PerturbationEpsilonOutsideItsRangeNamesTheKey) {
  const json s = {{"name", "x"}, {"time", {{"end", 1e-6}}}};
  // Up to a quarter of dx (schema.cpp says why); a sizeable fraction such as 0.1 is allowed.
  for (const char* bad : {"1e-17", "0.26", "0"}) {
    const auto e = error_of(s, {{"perturbation.epsilon", bad}});
    EXPECT_EQ(e.key(), "perturbation.epsilon") << bad;
    EXPECT_NE(std::string(e.what()).find("1e-16"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("<= 0.25"), std::string::npos) << e.what();
  }
  EXPECT_EQ(test::load(s, {{"perturbation.kind", "random_grid"}, {"perturbation.epsilon", "0.25"}}).scene.perturbation.kind,
            PerturbationKind::RandomGrid);
  EXPECT_EQ(error_of(s, {{"perturbation.kind", "random"}}).key(), "perturbation.kind");
  EXPECT_EQ(test::load(s).scene.perturbation.kind, PerturbationKind::None) << "default: today's computation";
}

}  // namespace
