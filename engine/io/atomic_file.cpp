#include "io/atomic_file.hpp"

#include "core/errors.hpp"

#include <signal.h>
#include <sys/statvfs.h>
#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <optional>

namespace brittle {
namespace fs = std::filesystem;

PendingFile::PendingFile(std::string final_path) : final_(std::move(final_path)) {
  const fs::path p(final_);
  temp_ = (p.parent_path() / ("." + p.filename().string() + ".partial-" + std::to_string(::getpid()))).string();
}

PendingFile::~PendingFile() {
  if (!committed_) std::remove(temp_.c_str());
}

void PendingFile::commit() {
  if (std::rename(temp_.c_str(), final_.c_str()) != 0)
    throw RunFailure("cannot rename " + temp_ + " to " + final_ + ": " + std::strerror(errno));
  committed_ = true;
}

void remove_stale_partials(const std::string& dir, const std::string& name) {
  std::error_code ec;
  const std::string prefix = "." + name + ".", marker = ".partial-";
  for (const auto& entry : fs::directory_iterator(dir, ec)) {
    const std::string file = entry.path().filename().string();
    const auto at = file.rfind(marker);
    if (file.rfind(prefix, 0) != 0 || at == std::string::npos) continue;
    const std::string digits = file.substr(at + marker.size());
    if (digits.empty() || digits.find_first_not_of("0123456789") != std::string::npos) continue;
    const long pid = std::stol(digits);
    if (::kill(pid_t(pid), 0) != 0 && errno == ESRCH) fs::remove(entry.path(), ec);
  }
}

void write_file_atomically(const std::string& path, const std::string& text) {
  PendingFile file(path);
  {
    std::ofstream out(file.temp_path(), std::ios::binary | std::ios::trunc);
    out << text;
    out.flush();
    if (!out) throw RunFailure("cannot write " + file.temp_path() + " (disk full?)");
  }
  file.commit();
}

void ensure_writable_directory(const std::string& dir, const std::string& key) {
  std::error_code ec;
  fs::create_directories(dir, ec);
  if (ec && !fs::is_directory(dir))
    throw InputError(key, "cannot create output directory '" + dir + "': " + ec.message());
  if (!fs::is_directory(dir)) throw InputError(key, "'" + dir + "' is not a directory");
  if (::access(dir.c_str(), W_OK | X_OK) != 0)
    throw InputError(key, "output directory '" + dir + "' is not writable: " + std::strerror(errno));
}

namespace {
// The bytes available to an unprivileged writer in `dir`'s file system, or nothing if unknown.
// Test hook: BRITTLE_TEST_FREE_BYTES, when set, is taken as that number instead of asking the
// file system, so that the "too little free space" error is tested on any machine.
std::optional<std::uint64_t> available_bytes(const std::string& dir) {
  if (const char* pretend = std::getenv("BRITTLE_TEST_FREE_BYTES")) return std::strtoull(pretend, nullptr, 10);
  struct statvfs fs_info {};
  if (::statvfs(dir.c_str(), &fs_info) != 0) return std::nullopt;
  return std::uint64_t(fs_info.f_bavail) * fs_info.f_frsize;
}
}  // namespace

void ensure_free_space(const std::string& dir, std::uint64_t bytes, const std::string& key) {
  const std::optional<std::uint64_t> available = available_bytes(dir);
  if (!available) return;  // cannot tell: the writes will report it
  if (*available < bytes)
    throw InputError(key, "output directory '" + dir + "' has " + std::to_string(*available / 1024) +
                              " KiB free; this run's outputs need about " + std::to_string(bytes / 1024) + " KiB");
}

}  // namespace brittle
