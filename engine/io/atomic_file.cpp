#include "io/atomic_file.hpp"

#include "core/errors.hpp"

#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>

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

}  // namespace brittle
