// The skip-if-up-to-date logic: a study reruns exactly the runs whose resolved scene or engine
// build changed, and the ones an interruption left without a summary; the rest are skipped and
// their outputs left untouched.
#include "core/build_info.hpp"
#include "core/errors.hpp"
#include "study/study_runner.hpp"
#include "study/up_to_date.hpp"
#include "support/test_support.hpp"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>

namespace brittle {
namespace {

using json = nlohmann::json;
namespace fs = std::filesystem;

// Three tiny runs (the test scene: 41 x 16 nodes, 10 steps) and no figures.
struct Fixture {
  test::TempDir dir;
  json study;
  StudyOptions options;
  Fixture() {
    test::write_json(dir, "scene.json", test::small_scene());
    study = {{"name", "skip"},
             {"title", "skip logic"},
             {"runs",
              {{{"name", "a"}, {"scene", "scene.json"}},
               {{"name", "b"}, {"scene", "scene.json"}, {"set", {"loading.traction=13e6"}}},
               {{"name", "c"}, {"scene", "scene.json"}, {"set", {"loading.traction=14e6"}}}}}};
    options.runs_dir = dir.file("runs");
    options.reports_dir = dir.file("reports");
    options.quiet = true;
    options.threads = 1;
  }
  StudyOutcome run(std::string* log_text = nullptr) {
    std::ostringstream log;
    const auto outcome = run_study(load_study(test::write_json(dir, "study.json", study), {}), options, log);
    if (log_text) *log_text = log.str();
    return outcome;
  }
  std::string summary(const std::string& run) const { return dir.file("runs/skip/" + run + ".summary.json"); }
  std::string text(const std::string& path) const { return test::read_file(path); }
};

TEST(UpToDate, SecondRunSkipsEverything) {
  Fixture f;
  const auto first = f.run();
  EXPECT_EQ(first.ran, 3);
  EXPECT_EQ(first.skipped, 0);
  const std::string before = f.text(f.summary("b"));
  std::string log;
  const auto second = f.run(&log);
  EXPECT_EQ(second.ran, 0);
  EXPECT_EQ(second.skipped, 3);
  EXPECT_NE(log.find("b: skip, up to date"), std::string::npos) << log;
  EXPECT_EQ(f.text(f.summary("b")), before);  // not rewritten (its wall time would differ)
}

TEST(UpToDate, ChangedSceneRerunsOnlyThatRun) {
  Fixture f;
  f.run();
  const std::string a = f.text(f.summary("a")), c = f.text(f.summary("c"));
  f.study["runs"][1]["set"] = {"loading.traction=15e6"};
  std::string log;
  const auto again = f.run(&log);
  EXPECT_EQ(again.ran, 1);
  EXPECT_EQ(again.skipped, 2);
  EXPECT_NE(log.find("b: run, scene changed"), std::string::npos) << log;
  EXPECT_EQ(f.text(f.summary("a")), a);
  EXPECT_EQ(f.text(f.summary("c")), c);
}

TEST(UpToDate, ChangedEngineBuildRerunsOnlyRunsMadeByAnotherBuild) {
  Fixture f;
  f.run();
  // Make c's summary look as if another engine build had written it.
  json s = json::parse(f.text(f.summary("c")));
  s["provenance"]["engine_id"] = std::string(64, '0');
  std::ofstream(f.summary("c")) << s.dump(2);
  std::string log;
  const auto again = f.run(&log);
  EXPECT_EQ(again.ran, 1);
  EXPECT_NE(log.find("c: run, engine build changed (summary 000000000000, this build " +
                     std::string(build::engine_id).substr(0, 12) + ")"),
            std::string::npos)
      << log;
  EXPECT_EQ(json::parse(f.text(f.summary("c")))["provenance"]["engine_id"], build::engine_id);
}

TEST(UpToDate, InterruptedRunResumes) {
  Fixture f;
  f.run();
  // An interruption after the HDF5 file but before the summary (which is written last).
  fs::remove(f.summary("a"));
  std::string log;
  const auto again = f.run(&log);
  EXPECT_EQ(again.ran, 1);
  EXPECT_EQ(again.skipped, 2);
  EXPECT_NE(log.find("a: run, interrupted before its summary was written"), std::string::npos) << log;
}

TEST(UpToDate, ForceRerunsEverything) {
  Fixture f;
  f.run();
  f.options.force = true;
  EXPECT_EQ(f.run().ran, 3);
}

TEST(UpToDate, DecisionReasons) {
  Fixture f;
  const Study s = load_study(test::write_json(f.dir, "study.json", f.study), {});
  const std::string dir = f.dir.file("out");
  fs::create_directories(dir);
  EXPECT_EQ(decide_run(s.runs[0], dir, build::engine_id, false).reason, "not run yet");
  // A summary whose scene hash is not the run's.
  std::ofstream(dir + "/a.summary.json") << json{{"scene_sha256", "ab"}, {"provenance", {{"engine_id", build::engine_id}}}}.dump();
  const auto d = decide_run(s.runs[0], dir, build::engine_id, false);
  EXPECT_TRUE(d.run);
  EXPECT_EQ(d.reason.rfind("scene changed (summary ab, now ", 0), 0u) << d.reason;
  // Same scene and build, but the HDF5 file is gone.
  std::ofstream(dir + "/a.summary.json") << json{{"scene_sha256", s.runs[0].scene_sha256}, {"provenance", {{"engine_id", build::engine_id}}}}.dump();
  EXPECT_EQ(decide_run(s.runs[0], dir, build::engine_id, false).reason.rfind("output ", 0), 0u);
  std::ofstream(dir + "/a.h5") << "x";
  std::ofstream(dir + "/a.xmf") << "x";
  EXPECT_FALSE(decide_run(s.runs[0], dir, build::engine_id, false).run);
  EXPECT_TRUE(decide_run(s.runs[0], dir, build::engine_id, true).run);  // --force
}

// --render-only draws the runs another engine build made, as they are, and runs nothing.
TEST(RenderOnly, DrawsRunsOfAnotherEngineBuildWithoutRunningThem) {
  Fixture f;
  f.run();
  json s = json::parse(f.text(f.summary("c")));
  s["provenance"]["engine_id"] = std::string(64, '0');
  std::ofstream(f.summary("c")) << s.dump(2);
  const std::string c = f.text(f.summary("c"));
  f.options.render_only = true;
  std::string log;
  const auto again = f.run(&log);
  EXPECT_EQ(again.ran, 0);
  EXPECT_EQ(again.skipped, 3);
  EXPECT_NE(log.find("c: skip, drawn as it is (engine 000000000000)"), std::string::npos) << log;
  EXPECT_EQ(f.text(f.summary("c")), c);  // not rerun
  EXPECT_TRUE(fs::exists(f.dir.file("reports/skip.md")));
}

// A summary written before a scene key existed records its scene without that key and another
// scene_sha256; its recorded scene, resolved by this build, is the run's scene.
TEST(RenderOnly, AcceptsASummaryWrittenBeforeAKeyExisted) {
  Fixture f;
  f.run();
  json s = json::parse(f.text(f.summary("a")));
  ASSERT_TRUE(s["scene"]["numerics"].contains("scalar"));  // a key with a default (scene/schema.cpp)
  s["scene"]["numerics"].erase("scalar");
  s["scene_sha256"] = std::string(64, 'f');
  std::ofstream(f.summary("a")) << s.dump(2);
  const Study study = load_study(test::write_json(f.dir, "study.json", f.study), {});
  const RunDecision d = decide_render(study.runs[0], f.dir.file("runs/skip"));
  EXPECT_FALSE(d.run) << d.reason;
  EXPECT_NE(d.reason.find("with this build's defaults"), std::string::npos) << d.reason;
  // Not so when the recorded scene differs in a value: b's traction on run a.
  s["scene"]["loading"]["traction"] = 13e6;
  std::ofstream(f.summary("a")) << s.dump(2);
  EXPECT_TRUE(decide_render(study.runs[0], f.dir.file("runs/skip")).run);
}

TEST(RenderOnly, RefusesAMissingRunAndWritesNoPage) {
  Fixture f;
  f.run();
  fs::remove(f.summary("b"));
  fs::remove(f.dir.file("reports/skip.md"));
  f.options.render_only = true;
  try {
    f.run();
    FAIL() << "a missing run was drawn";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("--render-only"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("run b: output"), std::string::npos) << e.what();
  }
  EXPECT_FALSE(fs::exists(f.dir.file("reports/skip.md")));
  EXPECT_FALSE(fs::exists(f.summary("b")));
}

}  // namespace
}  // namespace brittle
