#pragma once
// Helpers shared by the tests: small scenes, the brittle binary, temporary directories.
#include "scene/scene.hpp"

#include <nlohmann/json.hpp>

#include <map>
#include <set>
#include <string>
#include <vector>

namespace brittle::test {

// Committed report pages written before the present page format and claim metadata by studies
// that are long to run (make audit, make conventions, make sensitivity, make convergence). The
// page tests pass over them only while their results.json is in the old format; once they are
// regenerated they are checked like every page, and their names can go.
inline const std::set<std::string> kPagesAwaitingRegeneration = {"convergence"};

// The paper's material and loading (docs/problem.md) on a small grid; override what a test needs.
nlohmann::json small_scene(int nx = 41, int ny = 16, const std::string& name = "small");
LoadedScene load(const nlohmann::json& scene, const Overrides& overrides = {});
// small_scene() with `set` must be refused: "KEY | message" of the InputError (a test failure if it
// loads, or if the message has more than one line).
std::string refusal(const Overrides& set);

// A fresh empty directory under the system temp dir, removed when the object dies.
class TempDir {
 public:
  TempDir();
  ~TempDir();
  const std::string& path() const { return path_; }
  std::string file(const std::string& name) const { return path_ + "/" + name; }

 private:
  std::string path_;
};

struct CommandResult {
  int status = 0;         // exit status
  std::string output;     // stdout and stderr together
};
// Runs COMMAND with a shell, as written (stderr into the output too).
CommandResult run_shell(const std::string& command);
// Runs `brittle ARGS` with a shell; ARGS is passed as written.
CommandResult run_brittle(const std::string& args);

std::string write_json(const TempDir& dir, const std::string& name, const nlohmann::json& value);

// DIR/scene.json: the small scene with a snapshot at 0.25 us, which the study-file tests run.
void write_study_scene(const TempDir& dir);
// The message of the InputError that loading the study file at `path` throws, or "" if it loads.
std::string study_error(const std::string& path);

// A `brittle` child process (arguments as separate strings, no shell), stdout/stderr to `log`.
int spawn_brittle(const std::vector<std::string>& args, const std::string& log);
// Waits for the child; returns its exit status, or 128 + signal if a signal ended it.
int wait_child(int pid);
// The whole file as bytes; throws std::runtime_error if it cannot be opened. The one way the
// tests read a file.
std::string read_file(const std::string& path);
nlohmann::json read_json(const std::string& path);

// The values a verdict's numbers cell shows (the page rule allows three): after each " = ", the
// comma-separated values up to ";" or "("; Markdown links (the CSV of every value) are left out.
int shown_values(const std::string& numbers);

// Files in a directory (recursively), names only, sorted.
std::vector<std::string> list_files(const std::string& dir);
// The same files with their bytes: equal before and after means nothing was created or changed.
std::map<std::string, std::string> directory_contents(const std::string& dir);

}  // namespace brittle::test
