#include "render/gnuplot.hpp"

#include "core/errors.hpp"
#include "io/atomic_file.hpp"

#include <sys/wait.h>
#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iterator>

namespace brittle {
namespace fs = std::filesystem;

bool gnuplot_available() {
  const char* path = std::getenv("PATH");
  if (!path) return false;
  const std::string dirs(path);
  size_t start = 0;
  while (start <= dirs.size()) {
    const size_t colon = dirs.find(':', start);
    const std::string dir = dirs.substr(start, colon == std::string::npos ? std::string::npos : colon - start);
    if (!dir.empty() && ::access((fs::path(dir) / "gnuplot").c_str(), X_OK) == 0) return true;
    if (colon == std::string::npos) break;
    start = colon + 1;
  }
  return false;
}

std::string gp_quote(const std::string& text) {
  std::string out = "'";
  for (char c : text) out += c == '\'' ? std::string("''") : std::string(1, c);
  return out + "'";
}

void run_gnuplot(const std::string& script, const std::string& directory, const std::string& output) {
  const fs::path dir(directory);
  const std::string name = fs::path(output).filename().string();
  const std::string stem = fs::path(output).stem().string();
  for (const auto& text : {dir.string(), name})
    if (text.find('\'') != std::string::npos) throw RunFailure("file names with quotes are not supported: " + text);
  const std::string partial = "." + name + ".partial-" + std::to_string(::getpid());
  const std::string log = "." + stem + ".log-" + std::to_string(::getpid());
  write_file_atomically((dir / (stem + ".gp")).string(),
                        "if (!exists('brittle_output')) brittle_output = " + gp_quote(name) + "\n" + script);
  const std::string command = "cd '" + dir.string() + "' && gnuplot -e \"brittle_output='" + partial + "'\" '" +
                              stem + ".gp' > '" + log + "' 2>&1";
  const int status = std::system(command.c_str());
  std::string messages;
  {
    std::ifstream in(dir / log);
    messages.assign(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
  }
  std::error_code ec;
  fs::remove(dir / log, ec);
  const bool ok = status != -1 && WIFEXITED(status) && WEXITSTATUS(status) == 0 && fs::exists(dir / partial);
  if (!ok) {
    fs::remove(dir / partial, ec);
    throw RunFailure("gnuplot failed drawing " + (dir / name).string() + " (script " + (dir / (stem + ".gp")).string() +
                     "):\n" + messages);
  }
  fs::rename(dir / partial, dir / name, ec);
  if (ec) throw RunFailure("cannot rename " + (dir / partial).string() + ": " + ec.message());
}

}  // namespace brittle
