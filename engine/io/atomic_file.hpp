#pragma once
// Outputs appear complete or not at all: each is written under a hidden temporary name in the
// same directory and renamed into place by commit(). Uncommitted files are removed.
#include <cstdint>
#include <string>

namespace brittle {

class PendingFile {
 public:
  explicit PendingFile(std::string final_path);
  ~PendingFile();
  PendingFile(const PendingFile&) = delete;
  PendingFile& operator=(const PendingFile&) = delete;

  const std::string& temp_path() const { return temp_; }
  const std::string& final_path() const { return final_; }
  void commit();  // rename(temp, final); throws on failure

 private:
  std::string final_;
  std::string temp_;
  bool committed_ = false;
};

// Removes hidden temporaries of outputs named NAME.* in `dir` left by a process that no longer
// runs (killed with SIGKILL, power loss); those of a live process are left alone.
void remove_stale_partials(const std::string& dir, const std::string& name);

// Writes `text` to `path` atomically.
void write_file_atomically(const std::string& path, const std::string& text);

// Creates `dir` (and parents) if needed and checks that files can be created in it;
// throws InputError naming `key` otherwise.
void ensure_writable_directory(const std::string& dir, const std::string& key);

// Throws InputError naming `key` if `dir`'s file system has less than `bytes` available
// (BRITTLE_TEST_FREE_BYTES, a test hook, stands in for the file system's answer).
void ensure_free_space(const std::string& dir, std::uint64_t bytes, const std::string& key);

}  // namespace brittle
