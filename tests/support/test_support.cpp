#include "support/test_support.hpp"

#include "core/errors.hpp"
#include "study/study_file.hpp"

#include <gtest/gtest.h>

#include <fcntl.h>
#include <spawn.h>
#include <sys/wait.h>

#include <sstream>

#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <random>
#include <regex>
#include <stdexcept>

namespace brittle::test {
namespace fs = std::filesystem;

nlohmann::json small_scene(int nx, int ny, const std::string& name) {
  return {{"name", name},
          {"grid", {{"nx", nx}, {"ny", ny}}},
          {"loading", {{"traction", 12e6}}},
          {"fracture", {{"model", "constant"}}},
          {"time", {{"end", 2.5e-7}}},
          {"outputs", {{"mirror_pair", {{"a", {0.0, 0.001}}, {"b", {0.0, -0.001}}}}}}};
}

LoadedScene load(const nlohmann::json& scene, const Overrides& overrides) { return load_scene_json(scene, overrides); }

std::string refusal(const Overrides& set) {
  try {
    load(small_scene(), set);
  } catch (const InputError& e) {
    EXPECT_EQ(std::string(e.what()).find('\n'), std::string::npos) << "one line";
    return e.key() + " | " + e.what();
  }
  ADD_FAILURE() << "loaded but should have been refused";
  return "";
}

TempDir::TempDir() {
  std::random_device rd;
  path_ = (fs::temp_directory_path() / ("brittle-test-" + std::to_string(rd()) + std::to_string(rd()))).string();
  fs::create_directories(path_);
}

TempDir::~TempDir() {
  std::error_code ec;
  fs::remove_all(path_, ec);
}

CommandResult run_shell(const std::string& command) {
  CommandResult r;
  FILE* pipe = popen((command + " 2>&1").c_str(), "r");
  if (!pipe) return {-1, "popen failed"};
  char buffer[4096];
  size_t n;
  while ((n = fread(buffer, 1, sizeof buffer, pipe)) > 0) r.output.append(buffer, n);
  const int status = pclose(pipe);
  r.status = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  return r;
}

CommandResult run_brittle(const std::string& args) { return run_shell(std::string(BRITTLE_BIN) + " " + args); }

std::string write_json(const TempDir& dir, const std::string& name, const nlohmann::json& value) {
  const std::string path = dir.file(name);
  std::ofstream(path) << value.dump(2);
  return path;
}

void write_study_scene(const TempDir& dir) {
  nlohmann::json scene = small_scene();
  scene["outputs"]["snapshots"] = {2.5e-7};
  write_json(dir, "scene.json", scene);
}

std::string study_error(const std::string& path) {
  try {
    load_study(path, {});
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

int spawn_brittle(const std::vector<std::string>& args, const std::string& log) {
  std::vector<std::string> all{BRITTLE_BIN};
  all.insert(all.end(), args.begin(), args.end());
  std::vector<char*> argv;
  for (auto& a : all) argv.push_back(a.data());
  argv.push_back(nullptr);
  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  posix_spawn_file_actions_addopen(&actions, 1, log.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
  posix_spawn_file_actions_adddup2(&actions, 1, 2);
  pid_t pid = -1;
  const int rc = posix_spawn(&pid, BRITTLE_BIN, &actions, nullptr, argv.data(), environ);
  posix_spawn_file_actions_destroy(&actions);
  return rc == 0 ? int(pid) : -1;
}

int wait_child(int pid) {
  int status = 0;
  if (waitpid(pid, &status, 0) < 0) return -1;
  if (WIFEXITED(status)) return WEXITSTATUS(status);
  if (WIFSIGNALED(status)) return 128 + WTERMSIG(status);
  return -1;
}

std::string read_file(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw std::runtime_error("cannot read '" + path + "'");
  std::stringstream text;
  text << in.rdbuf();
  return text.str();
}

nlohmann::json read_json(const std::string& path) { return nlohmann::json::parse(read_file(path)); }

std::vector<std::string> list_files(const std::string& dir) {
  std::vector<std::string> out;
  if (!fs::exists(dir)) return out;
  for (const auto& e : fs::recursive_directory_iterator(dir))
    if (e.is_regular_file()) out.push_back(fs::relative(e.path(), dir).string());
  std::sort(out.begin(), out.end());
  return out;
}

std::map<std::string, std::string> directory_contents(const std::string& dir) {
  std::map<std::string, std::string> out;
  for (const auto& name : list_files(dir)) out[name] = read_file(dir + "/" + name);
  return out;
}

int shown_values(const std::string& numbers) {
  const std::string cell = std::regex_replace(numbers, std::regex(R"(\[[^\]]*\]\([^)]*\))"), "");
  int count = 0;
  for (size_t at = cell.find(" = "); at != std::string::npos; at = cell.find(" = ", at + 3)) {
    const size_t end = cell.find_first_of(";(", at + 3);
    const std::string values = cell.substr(at + 3, end == std::string::npos ? std::string::npos : end - at - 3);
    count += 1 + int(std::count(values.begin(), values.end(), ','));
  }
  return count;
}

}  // namespace brittle::test
