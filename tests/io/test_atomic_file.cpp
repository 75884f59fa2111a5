// Outputs that appear complete or not at all (io/atomic_file.hpp): the hidden temporary, the
// rename into place, the clean-up on failure and on an exception, the stale temporaries of dead
// processes, and the checks made before a run (a writable directory, enough free space).
//
// The free-space guard asks statvfs(3) for the bytes an unprivileged writer has (f_bavail x
// f_frsize); its decision is tested with given numbers through the hook it documents,
// BRITTLE_TEST_FREE_BYTES, and against the real file system only where the answer cannot depend
// on the machine (nothing needed, more bytes than any file system has).
#include "io/atomic_file.hpp"

#include "core/errors.hpp"
#include "io/io_support.hpp"
#include "support/test_support.hpp"

#include <gtest/gtest.h>

#include <signal.h>
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <csignal>
#include <cstdint>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <limits>
#include <map>
#include <stdexcept>
#include <string>
#include <system_error>
#include <vector>

namespace {

using namespace brittle;
namespace fs = std::filesystem;

void write_text(const std::string& path, const std::string& text) {
  std::ofstream(path, std::ios::binary) << text;
}

TEST(AtomicFile, TheFileAppearsOnlyWhenCommitted) {
  test::TempDir dir;
  const std::string path = dir.file("out.json");
  {
    PendingFile file(path);
    // Hidden, in the same directory (a rename within one file system), named after its process.
    EXPECT_EQ(file.temp_path(), dir.file(".out.json.partial-" + std::to_string(::getpid())));
    EXPECT_EQ(file.final_path(), path);
    write_text(file.temp_path(), "complete");
    EXPECT_FALSE(fs::exists(path));
    file.commit();
    EXPECT_EQ(test::read_file(path), "complete");
    EXPECT_FALSE(fs::exists(file.temp_path()));
  }
  // Destroying a committed file leaves the output alone.
  EXPECT_EQ(test::list_files(dir.path()), std::vector<std::string>{"out.json"});
}

TEST(AtomicFile, AnExceptionBeforeCommitLeavesNothing) {
  test::TempDir dir;
  write_text(dir.file("out.json"), "the previous run's");
  try {
    PendingFile file(dir.file("out.json"));
    write_text(file.temp_path(), "half of it");
    ASSERT_TRUE(fs::exists(file.temp_path()));
    throw std::runtime_error("the writer failed");
  } catch (const std::runtime_error&) {
  }
  // The temporary is gone and the old output is untouched.
  EXPECT_EQ(test::directory_contents(dir.path()), (std::map<std::string, std::string>{{"out.json", "the previous run's"}}));
}

TEST(AtomicFile, AFailedRenameThrowsAndLeavesNothing) {
  // rename(2) cannot put a file in place of a directory that holds something (EISDIR).
  test::TempDir dir;
  fs::create_directories(dir.file("taken/inside"));
  {
    PendingFile file(dir.file("taken"));
    write_text(file.temp_path(), "complete");
    EXPECT_EQ(test::message_of<RunFailure>([&] { file.commit(); }),
              "cannot rename " + file.temp_path() + " to " + dir.file("taken") + ": " + std::strerror(EISDIR));
  }
  EXPECT_EQ(test::list_files(dir.path()), std::vector<std::string>{});  // regular files only: no temporary
  EXPECT_TRUE(fs::is_directory(dir.file("taken/inside")));
}

TEST(AtomicFile, WriteFileAtomicallyReplacesTheWholeFile) {
  test::TempDir dir;
  const std::string path = dir.file("notes.txt");
  write_text(path, "a longer text than the one that replaces it");
  write_file_atomically(path, "short");
  EXPECT_EQ(test::directory_contents(dir.path()), (std::map<std::string, std::string>{{"notes.txt", "short"}}));
}

TEST(AtomicFile, AWriteThatFailsKeepsTheOldFileAndLeavesNoTemporary) {
  // A file-size limit makes writes past it fail with EFBIG, as a full disk fails with ENOSPC (the
  // way tests/cli/test_cli.cpp fills a disk). SIGXFSZ is ignored, as brittle's main ignores it.
  test::TempDir dir;
  const std::string path = dir.file("notes.txt");
  write_text(path, "old");
  rlimit saved{};
  ASSERT_EQ(::getrlimit(RLIMIT_FSIZE, &saved), 0);
  const auto old_handler = std::signal(SIGXFSZ, SIG_IGN);
  rlimit small = saved;
  small.rlim_cur = 4096;
  ASSERT_EQ(::setrlimit(RLIMIT_FSIZE, &small), 0);
  std::string message;
  try {
    write_file_atomically(path, std::string(1 << 20, 'x'));  // 1 MiB, past the 4 KiB limit
  } catch (const RunFailure& e) {
    message = e.what();
  }
  ::setrlimit(RLIMIT_FSIZE, &saved);
  std::signal(SIGXFSZ, old_handler);
  EXPECT_EQ(message, "cannot write " + dir.file(".notes.txt.partial-" + std::to_string(::getpid())) + " (disk full?)");
  EXPECT_EQ(test::directory_contents(dir.path()), (std::map<std::string, std::string>{{"notes.txt", "old"}}));
}

TEST(AtomicFile, AWriteIntoAMissingDirectoryFails) {
  test::TempDir dir;
  const std::string path = dir.file("absent/notes.txt");
  EXPECT_EQ(test::message_of<RunFailure>([&] { write_file_atomically(path, "x"); }),
            "cannot write " + dir.file("absent/.notes.txt.partial-" + std::to_string(::getpid())) + " (disk full?)");
  EXPECT_FALSE(fs::exists(dir.file("absent")));
}

// The pid of a process that has ended (a child, reaped).
pid_t ended_process() {
  const pid_t child = ::fork();
  if (child == 0) ::_exit(0);
  ::waitpid(child, nullptr, 0);
  return child;
}

TEST(AtomicFile, StalePartialsOfEndedProcessesAreRemovedOthersKept) {
  test::TempDir dir;
  const std::string dead = std::to_string(ended_process()), alive = std::to_string(::getpid());
  const std::vector<std::string> removed = {".run.h5.partial-" + dead, ".run.checkpoint.h5.partial-" + dead};
  const std::vector<std::string> kept = {
      ".run.h5.partial-" + alive,      // a live process's (this one's)
      ".other.h5.partial-" + dead,     // another output's
      ".runner.h5.partial-" + dead,    // a name that only starts with NAME
      ".run.h5.partial-12ab",          // not a pid
      ".run.h5.partial-",              // no pid
      "run.h5",                        // an output
  };
  for (const auto& name : removed) write_text(dir.file(name), "x");
  for (const auto& name : kept) write_text(dir.file(name), "x");
  remove_stale_partials(dir.path(), "run");
  std::vector<std::string> expected = kept;
  std::sort(expected.begin(), expected.end());
  EXPECT_EQ(test::list_files(dir.path()), expected);
}

TEST(AtomicFile, WritableDirectoriesAreCreatedAndOthersRefusedNamingTheKey) {
  test::TempDir dir;
  const std::string nested = dir.file("a/b/c");
  ensure_writable_directory(nested, "--out");
  EXPECT_TRUE(fs::is_directory(nested));
  ensure_writable_directory(nested, "--out");  // already there: fine
  // A file where the directory should be, or above it: mkdir fails with ENOTDIR.
  write_text(dir.file("plain"), "x");
  const std::string not_a_directory = std::error_code(ENOTDIR, std::generic_category()).message();
  for (const std::string& path : {dir.file("plain"), dir.file("plain/below")})
    EXPECT_EQ(test::message_of<InputError>([&] { ensure_writable_directory(path, "--out"); }),
              "--out: cannot create output directory '" + path + "': " + not_a_directory);
  // (A directory without write permission is refused too, but not for root, whom access(2)
  // lets write anywhere: the machines these tests run on may run them as root.)
}

// Sets BRITTLE_TEST_FREE_BYTES for the life of the object.
class PretendFreeBytes {
 public:
  explicit PretendFreeBytes(const std::string& bytes) { ::setenv("BRITTLE_TEST_FREE_BYTES", bytes.c_str(), 1); }
  ~PretendFreeBytes() { ::unsetenv("BRITTLE_TEST_FREE_BYTES"); }
};

TEST(AtomicFile, TooLittleFreeSpaceIsRefusedWithTheNumbers) {
  test::TempDir dir;
  // 64 KiB free, 1 MiB needed: both in whole KiB (bytes / 1024, rounded down).
  {
    PretendFreeBytes free("65536");
    EXPECT_EQ(test::message_of<InputError>([&] { ensure_free_space(dir.path(), 1 << 20, "--out"); }),
              "--out: output directory '" + dir.path() + "' has 64 KiB free; this run's outputs need about 1024 KiB");
    ensure_free_space(dir.path(), 65536, "--out");  // exactly enough
    // One byte more than there is: refused, though both round down to 64 KiB (65537 / 1024 = 64).
    EXPECT_EQ(test::message_of<InputError>([&] { ensure_free_space(dir.path(), 65537, "--out"); }),
              "--out: output directory '" + dir.path() + "' has 64 KiB free; this run's outputs need about 64 KiB");
  }
  {
    PretendFreeBytes free("65535");
    EXPECT_EQ(test::message_of<InputError>([&] { ensure_free_space(dir.path(), 65536, "--out"); }),
              "--out: output directory '" + dir.path() + "' has 63 KiB free; this run's outputs need about 64 KiB");
  }
  {
    PretendFreeBytes free("0");  // a full disk
    ensure_free_space(dir.path(), 0, "--out");
    EXPECT_EQ(test::message_of<InputError>([&] { ensure_free_space(dir.path(), 1, "--out"); }),
              "--out: output directory '" + dir.path() + "' has 0 KiB free; this run's outputs need about 0 KiB");
  }
}

TEST(AtomicFile, TheFreeSpaceGuardAsksTheFileSystem) {
  ASSERT_EQ(std::getenv("BRITTLE_TEST_FREE_BYTES"), nullptr) << "the hook must not be set outside these tests";
  test::TempDir dir;
  ensure_free_space(dir.path(), 0, "--out");  // nothing needed: always enough
  // 2^64 - 1 bytes (16 EiB) is more than any file system holds, so the real answer refuses it.
  const std::string message =
      test::message_of<InputError>([&] { ensure_free_space(dir.path(), std::numeric_limits<std::uint64_t>::max(), "--out"); });
  EXPECT_EQ(message.rfind("--out: output directory '" + dir.path() + "' has ", 0), 0u) << message;
  EXPECT_NE(message.find(" KiB free; this run's outputs need about 18014398509481983 KiB"), std::string::npos) << message;
  // A directory statvfs cannot see: the guard cannot tell and leaves it to the writes to report.
  ensure_free_space(dir.file("absent"), std::numeric_limits<std::uint64_t>::max(), "--out");
}

}  // namespace
