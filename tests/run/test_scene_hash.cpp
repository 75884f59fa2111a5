// scene_sha256 is the one recipe for a scene's identity: the summary of a run records it and a
// study recomputes it to skip runs that are up to date. These tests tie the two uses together,
// so a change to either side shows here instead of silently rerunning (or skipping) runs.
#include "core/build_info.hpp"
#include "run/runner.hpp"
#include "run/scene_hash.hpp"
#include "study/study_file.hpp"
#include "study/up_to_date.hpp"
#include "support/test_support.hpp"

#include <gtest/gtest.h>

namespace brittle {
namespace {

using json = nlohmann::json;

// A one-run study of the test scene (41 x 16 nodes, a few steps).
Study one_run_study(const test::TempDir& dir, const json& scene) {
  test::write_json(dir, "scene.json", scene);
  const json study = {{"name", "hash"}, {"title", "scene hash"}, {"runs", {{{"name", "a"}, {"scene", "scene.json"}}}}};
  return load_study(test::write_json(dir, "study.json", study), {});
}

TEST(SceneHash, SummaryRecordsWhatTheStudyComputes) {
  test::TempDir dir;
  const Study study = one_run_study(dir, test::small_scene());
  const StudyRun& run = study.runs.at(0);
  EXPECT_EQ(run.scene_sha256, scene_sha256(run.scene));
  RunOptions options;
  options.out_dir = dir.file("runs");
  options.quiet = true;
  options.threads = 1;
  const json summary = run_scene(run.scene, options);
  EXPECT_EQ(summary.at("scene_sha256").get<std::string>(), run.scene_sha256);
  EXPECT_EQ(json::parse(test::read_file(run_paths(options.out_dir, run.name).summary)).at("scene_sha256"),
            run.scene_sha256);
  // And so the skip logic sees the run as done.
  const RunDecision decision = decide_run(run, options.out_dir, build::engine_id, false);
  EXPECT_FALSE(decision.run) << decision.reason;
}

TEST(SceneHash, IsTheResolvedSceneNotTheFileText) {
  const LoadedScene plain = test::load(test::small_scene());
  // The same scene with one key given explicitly at its default: the resolved JSON is the same.
  json explicit_default = test::small_scene();
  explicit_default["precrack"]["enabled"] = true;  // schema default (scene/schema.cpp)
  EXPECT_EQ(scene_sha256(test::load(explicit_default)), scene_sha256(plain));
  // A changed value is a different scene.
  EXPECT_NE(scene_sha256(test::load(test::small_scene(), {{"loading.traction", "13e6"}})), scene_sha256(plain));
  EXPECT_EQ(scene_sha256(plain).size(), 64u);  // hex SHA-256
}

}  // namespace
}  // namespace brittle
