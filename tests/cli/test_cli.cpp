// The `brittle` command: help, version, check, and one clear error (exit status 2, no output
// files) for every class of bad input.
#include "support/test_support.hpp"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <set>
#include <sstream>

#include <sys/wait.h>

namespace {

using namespace brittle;
using nlohmann::json;

struct BadInput {
  const char* what;
  json scene;              // written to scene.json (null: use `raw` instead)
  std::string raw;         // scene text when `scene` is null
  std::string extra_args;  // appended to `run scene.json --out DIR`
  std::string message;     // must appear in the error
};

std::vector<BadInput> bad_inputs() {
  auto with = [](const char* path, json value) {
    json s = test::small_scene(41, 16, "bad");
    json::json_pointer p(path);
    s[p] = value;
    return s;
  };
  json no_name = test::small_scene();
  no_name.erase("name");
  return {
      {"malformed JSON", nullptr, "{\"name\": \"x\",\n \"grid\": {\"nx\": 40,,}}", "", "malformed JSON"},
      {"unknown key", with("/grid/nz", 3), "", "", "did you mean 'grid.nx'"},
      {"wrong type", with("/grid/nx", "forty"), "", "", "grid.nx: expected an integer"},
      {"non-finite number in a file", nullptr, "{\"name\": \"x\", \"material\": {\"density\": 1e999}}", "", "invalid JSON"},
      {"non-finite override", test::small_scene(41, 16, "bad"), "", "--set material.density=nan", "material.density: expected a number"},
      {"zero value", with("/material/youngs_modulus", 0), "", "", "material.youngs_modulus: got 0; allowed: a number > 0"},
      {"negative value", with("/material/density", -2235), "", "", "material.density: got -2235; allowed: a number > 0"},
      {"odd ny", test::small_scene(41, 17, "bad"), "", "", "grid.ny: must be even"},
      {"probe off the plate", with("/outputs/mirror_pair/b", {0.03, -0.3}), "", "", "outputs.mirror_pair.b: point"},
      {"snapshot after the end", with("/outputs/snapshots", {1e-3}), "", "", "after time.end"},
      {"unstable time step", with("/numerics/time_step", 1e-6), "", "--set time.end=1e-5", "stability bound"},
      {"missing required key", no_name, "", "", "name: required"},
      {"name with a path separator", with("/name", "../escape"), "", "", "name: must not contain '..'"},
      {"override without '='", test::small_scene(41, 16, "bad"), "", "--set grid.nx", "expected KEY=VALUE"},
      {"unknown override key", test::small_scene(41, 16, "bad"), "", "--set grid.frmae=biased", "did you mean 'grid.frame'"},
      {"unwritable output directory", test::small_scene(41, 16, "bad"), "", "--out /proc/brittle-cannot-write-here",
       "cannot create output directory"},
  };
}

// A refused command: exit status 2 and one line carrying `message`.
void expect_refused(const test::CommandResult& r, const std::string& message, const std::string& what) {
  EXPECT_EQ(r.status, 2) << what << ": " << r.output;
  EXPECT_NE(r.output.find(message), std::string::npos) << what << ": " << r.output;
  EXPECT_EQ(r.output.find("\n", r.output.find("error")), r.output.size() - 1) << what << ", one line: " << r.output;
}

TEST(Cli, EveryBadInputExitsTwoWithItsMessageAndWritesNothing) {
  for (const auto& bad : bad_inputs()) {
    test::TempDir dir;
    const std::string scene_path = dir.file("scene.json");
    if (bad.scene.is_null()) std::ofstream(scene_path) << bad.raw;
    else std::ofstream(scene_path) << bad.scene.dump(2);
    const std::string out = dir.file("out");
    for (const char* command : {"run", "check"}) {
      std::string args = std::string(command) + " " + scene_path + " " + bad.extra_args;
      if (std::string(command) == "run" && bad.extra_args.find("--out") == std::string::npos) args += " --out " + out;
      const auto r = test::run_brittle(args);
      if (std::string(command) == "check" && bad.extra_args.find("--out") != std::string::npos) continue;  // run-only
      expect_refused(r, bad.message, std::string(bad.what) + " (" + command + ")");
      EXPECT_EQ(test::list_files(dir.path()), std::vector<std::string>{"scene.json"}) << bad.what;
    }
  }
}

// The README's "Errors" table lists each class of bad input once, by the name its test uses.
TEST(Cli, ReadmeErrorTableNamesTestedCases) {
  const std::string readme = test::read_file(std::string(BRITTLE_SOURCE_DIR) + "/README.md");
  const auto start = readme.find("## Errors");
  ASSERT_NE(start, std::string::npos);
  std::set<std::string> tested;
  for (const auto& bad : bad_inputs()) tested.insert(bad.what);
  // Classes tested by their own tests below and in run/test_checkpoint.cpp.
  for (const char* name : {"missing scene file", "existing output without --force", "full output directory",
                           "too little free space", "too little memory", "unusable checkpoint", "checkpoint name taken"})
    tested.insert(name);
  std::set<std::string> listed;
  std::istringstream lines(readme.substr(start));
  std::string line;
  while (std::getline(lines, line)) {
    if (line.rfind("| ", 0) != 0 || line.rfind("| bad input", 0) == 0) continue;
    if (line.rfind("## ", 0) == 0 && !listed.empty()) break;
    listed.insert(line.substr(2, line.find(" |") - 2));
  }
  EXPECT_EQ(listed, tested);
}

TEST(Cli, MissingSceneFile) {
  test::TempDir dir;
  const std::string missing = dir.file("nothing.json");
  expect_refused(test::run_brittle("check " + missing), "scene: cannot read '" + missing + "'", "check");
  expect_refused(test::run_brittle("run " + missing + " --out " + dir.file("out")), "scene: cannot read '" + missing + "'", "run");
  EXPECT_EQ(test::list_files(dir.path()), std::vector<std::string>{});
}

TEST(Cli, ExistingOutputsNeedForce) {
  test::TempDir dir;
  const auto scene = test::write_json(dir, "scene.json", test::small_scene(41, 16, "twice"));
  ASSERT_EQ(test::run_brittle("run " + scene + " --quiet --out " + dir.file("out")).status, 0);
  const auto before = test::directory_contents(dir.path());
  expect_refused(test::run_brittle("run " + scene + " --quiet --out " + dir.file("out")),
                 "--out: '" + dir.file("out") + "/twice.h5' exists; pass --force to overwrite it", "second run");
  EXPECT_EQ(test::directory_contents(dir.path()), before);  // same files, same bytes
  EXPECT_EQ(test::run_brittle("run " + scene + " --quiet --force --out " + dir.file("out")).status, 0);
}

// A directory where a checkpoint goes would fail the run at its end (a finished run removes its
// checkpoints) or at a signal: refused before the first step.
TEST(Cli, CheckpointNameTakenByADirectory) {
  test::TempDir dir;
  const auto scene = test::write_json(dir, "scene.json", test::small_scene(41, 16, "taken"));
  std::filesystem::create_directories(dir.file("out/taken.checkpoint.h5"));
  const auto before = test::directory_contents(dir.path());
  expect_refused(test::run_brittle("run " + scene + " --quiet --checkpoint-every 5 --out " + dir.file("out")),
                 "--out: '" + dir.file("out") +
                     "/taken.checkpoint.h5' is not a file; the run's checkpoints are written there: move it away",
                 "checkpoint directory");
  EXPECT_EQ(test::directory_contents(dir.path()), before);
}

TEST(Cli, HelpAndVersion) {
  const auto help = test::run_brittle("--help");
  EXPECT_EQ(help.status, 0);
  for (const char* word : {"run", "check", "keys"}) EXPECT_NE(help.output.find(word), std::string::npos) << help.output;
  const auto run_help = test::run_brittle("run --help");
  EXPECT_EQ(run_help.status, 0);
  for (const char* word : {"--out", "--threads", "--set", "--quiet"}) EXPECT_NE(run_help.output.find(word), std::string::npos);
  const auto version = test::run_brittle("--version");
  EXPECT_EQ(version.status, 0);
  EXPECT_NE(version.output.find("commit"), std::string::npos) << version.output;
  EXPECT_NE(version.output.find("dirty"), std::string::npos) << version.output;
}

TEST(Cli, CheckPrintsDerivedQuantities) {
  const auto r = test::run_brittle("check " + std::string(BRITTLE_SOURCE_DIR) + "/studies/scenes/fig4a.json");
  EXPECT_EQ(r.status, 0) << r.output;
  for (const char* word : {"dx = 0.000247525", "delta = 0.000992574", "s0 = 2.101167e-03", "stable bound", "3080216",
                           "1840 steps", "MiB"})
    EXPECT_NE(r.output.find(word), std::string::npos) << word << "\n" << r.output;
}

TEST(Cli, EveryStudySceneIsValid) {
  for (const char* name : {"table1", "fig4a", "fig4b", "fig4c", "fig7a", "fig7b", "fig7c", "fig9a", "fig9b", "fig9c", "fig9d",
                           "fig10", "fig11"}) {
    const auto r = test::run_brittle("check " + std::string(BRITTLE_SOURCE_DIR) + "/studies/scenes/" + name + ".json");
    EXPECT_EQ(r.status, 0) << name << ": " << r.output;
  }
}

TEST(Cli, RunShowsAOneLineResult) {
  test::TempDir dir;
  const auto scene = test::write_json(dir, "scene.json", test::small_scene(41, 16, "line"));
  const auto r = test::run_brittle("run " + scene + " --out " + dir.file("out") + " --set time.end=5e-7");
  EXPECT_EQ(r.status, 0) << r.output;
  EXPECT_NE(r.output.find("ns per bond update"), std::string::npos) << r.output;
}

}  // namespace

namespace {

// Runs a shell command line; returns exit status and output.
test::CommandResult shell(const std::string& command) {
  test::CommandResult r;
  FILE* pipe = popen((command + " 2>&1").c_str(), "r");
  char buffer[4096];
  size_t n;
  while ((n = fread(buffer, 1, sizeof buffer, pipe)) > 0) r.output.append(buffer, n);
  const int status = pclose(pipe);
  r.status = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  return r;
}

TEST(Cli, AFullOutputDirectoryExitsTwoAndLeavesNothing) {
  // A file-size limit makes every write past 8 KiB fail with EFBIG, as a full disk fails with ENOSPC.
  test::TempDir dir;
  const auto scene = test::write_json(dir, "scene.json", test::small_scene(41, 16, "full"));
  const auto r = shell("sh -c 'ulimit -f 8; exec " + std::string(BRITTLE_BIN) + " run " + scene + " --quiet --out " +
                       dir.file("out") + " --set outputs.snapshots=[2.5e-7]'");
  expect_refused(r, "--out: cannot write the outputs in '" + dir.file("out") + "' (is it full?)", "ulimit -f 8");
  EXPECT_EQ(test::list_files(dir.path()), std::vector<std::string>{"scene.json"});
}

TEST(Cli, TooLittleFreeSpaceIsRefusedBeforeRunning) {
  // BRITTLE_TEST_FREE_BYTES stands in for the file system's free space (the engine's test hook
  // in io/atomic_file.cpp), so this runs on any machine: 64 KiB free. The need is the runner's
  // estimate (run/runner_impl.hpp, output_bytes_estimate) for 41 x 16 = 656 nodes in double with
  // one snapshot of damage and displacement: 656 x (1 + 2 + 3) x 8 (snapshot: damage, the
  // displacement and its 3-component viewer copy) + 656 x 56 (grid: x, y, the viewers' xyz in
  // double, and x, y native) + 1 MiB of margin = 1116800 bytes = 1090 KiB (rounded down, as the
  // message rounds).
  test::TempDir dir;
  const auto scene = test::write_json(dir, "scene.json", test::small_scene(41, 16, "big"));
  const std::string run = " run " + scene + " --quiet --out " + dir.file("out") + " --set outputs.snapshots=[2.5e-7]";
  expect_refused(shell("BRITTLE_TEST_FREE_BYTES=65536 " + std::string(BRITTLE_BIN) + run),
                 "--out: output directory '" + dir.file("out") + "' has 64 KiB free; this run's outputs need about 1090 KiB",
                 "64 KiB free");
  EXPECT_EQ(test::list_files(dir.path()), std::vector<std::string>{"scene.json"});
  // With the file system's own answer the same run goes ahead: the hook, not the scene, refused it.
  EXPECT_EQ(shell(std::string(BRITTLE_BIN) + run).status, 0);
}

TEST(Cli, ARunNeedingMoreMemoryThanTheMachineHasIsRefusedBeforeRunning) {
  // BRITTLE_TEST_MACHINE_MEMORY stands in for the machine's memory (run/memory_limit.cpp): 1 MiB,
  // less than any run's fixed part (scene/rank_memory.cpp), so the run is refused, exit 2, one line
  // naming grid.nx and `brittle check --ranks 1`, and nothing written.
  test::TempDir dir;
  const auto scene = test::write_json(dir, "scene.json", test::small_scene(41, 16, "big"));
  const std::string run = " run " + scene + " --quiet --out " + dir.file("out");
  const auto refused = shell("BRITTLE_TEST_MACHINE_MEMORY=1048576 " + std::string(BRITTLE_BIN) + run);
  expect_refused(refused, "grid.nx: 41 x 16 needs about", "a machine of 1 MiB");
  EXPECT_NE(refused.output.find("on rank 0 of 1 (brittle check --ranks 1), and this machine has 1.0 MiB for each of its ranks; "
                                "allowed: a grid whose every rank fits"),
            std::string::npos)
      << refused.output;
  EXPECT_EQ(test::list_files(dir.path()), std::vector<std::string>{"scene.json"});
  // check says so too, and with the machine's own memory the run goes ahead.
  const auto check = shell("BRITTLE_TEST_MACHINE_MEMORY=1048576 " + std::string(BRITTLE_BIN) + " check " + scene);
  EXPECT_EQ(check.status, 0) << check.output;
  EXPECT_NE(check.output.find("1.0 MiB for each of 1 rank(s) on it: brittle run refuses it here (grid.nx)"), std::string::npos)
      << check.output;
  // Asked for 4 ranks from a plain shell, check shares the machine among the 4: 4 MiB, 1 each.
  const auto four = shell("BRITTLE_TEST_MACHINE_MEMORY=4194304 " + std::string(BRITTLE_BIN) + " check " + scene + " --ranks 4");
  EXPECT_NE(four.output.find("1.0 MiB for each of 4 rank(s) on it"), std::string::npos) << four.output;
  EXPECT_EQ(shell(std::string(BRITTLE_BIN) + run).status, 0);
}

}  // namespace
