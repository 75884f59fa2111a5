#include "support/test_support.hpp"

#include <sys/wait.h>

#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <random>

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

TempDir::TempDir() {
  std::random_device rd;
  path_ = (fs::temp_directory_path() / ("brittle-test-" + std::to_string(rd()) + std::to_string(rd()))).string();
  fs::create_directories(path_);
}

TempDir::~TempDir() {
  std::error_code ec;
  fs::remove_all(path_, ec);
}

CommandResult run_brittle(const std::string& args) {
  CommandResult r;
  const std::string cmd = std::string(BRITTLE_BIN) + " " + args + " 2>&1";
  FILE* pipe = popen(cmd.c_str(), "r");
  if (!pipe) return {-1, "popen failed"};
  char buffer[4096];
  size_t n;
  while ((n = fread(buffer, 1, sizeof buffer, pipe)) > 0) r.output.append(buffer, n);
  const int status = pclose(pipe);
  r.status = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  return r;
}

std::string write_json(const TempDir& dir, const std::string& name, const nlohmann::json& value) {
  const std::string path = dir.file(name);
  std::ofstream(path) << value.dump(2);
  return path;
}

std::vector<std::string> list_files(const std::string& dir) {
  std::vector<std::string> out;
  if (!fs::exists(dir)) return out;
  for (const auto& e : fs::recursive_directory_iterator(dir))
    if (e.is_regular_file()) out.push_back(fs::relative(e.path(), dir).string());
  std::sort(out.begin(), out.end());
  return out;
}

}  // namespace brittle::test
