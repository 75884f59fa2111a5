// The status line (io/progress.hpp): drawn on a terminal only, with the step, the simulated time,
// the broken bonds and the tip; silent when stderr is a pipe or a file. The terminal is a
// pseudo-terminal that stands in for stderr while a test draws.
#include "io/progress.hpp"

#include <gtest/gtest.h>

#include <fcntl.h>
#include <poll.h>
#include <termios.h>
#include <unistd.h>

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <regex>
#include <string>

namespace {

using namespace brittle;

// stderr redirected to `fd` for the life of the object; what was written is read back from `read_fd`.
class Stderr {
 public:
  Stderr(int fd, int read_fd) : saved_(::dup(STDERR_FILENO)), read_fd_(read_fd) {
    std::fflush(stderr);
    ::dup2(fd, STDERR_FILENO);
  }
  ~Stderr() { restore(); }
  // Everything written so far (stderr is restored first, so gtest's own output is not read).
  std::string written() {
    restore();
    // A pseudo-terminal passes the bytes on a moment after the write: read until 0.2 s pass without any.
    std::string out;
    char buffer[4096];
    pollfd ready{read_fd_, POLLIN, 0};
    while (::poll(&ready, 1, 200) > 0) {
      const ssize_t n = ::read(read_fd_, buffer, sizeof buffer);
      if (n <= 0) break;
      out.append(buffer, size_t(n));
    }
    return out;
  }

 private:
  void restore() {
    if (saved_ < 0) return;
    std::fflush(stderr);
    ::dup2(saved_, STDERR_FILENO);
    ::close(saved_);
    saved_ = -1;
  }
  int saved_, read_fd_;
};

// A pseudo-terminal in raw mode (no "\n" -> "\r\n"), both ends.
struct Terminal {
  Terminal() {
    master = ::posix_openpt(O_RDWR | O_NOCTTY);
    if (master < 0 || ::grantpt(master) != 0 || ::unlockpt(master) != 0) return;
    slave = ::open(::ptsname(master), O_RDWR | O_NOCTTY);
    termios raw{};
    if (slave >= 0 && ::tcgetattr(slave, &raw) == 0) {
      ::cfmakeraw(&raw);
      ::tcsetattr(slave, TCSANOW, &raw);
    }
  }
  ~Terminal() {
    if (slave >= 0) ::close(slave);
    if (master >= 0) ::close(master);
  }
  int master = -1, slave = -1;
};

TEST(Progress, DrawsOneLineOnATerminal) {
  Terminal tty;
  if (tty.slave < 0) GTEST_SKIP() << "no pseudo-terminal on this machine";
  std::string line;
  {
    Stderr redirect(tty.slave, tty.master);
    Progress progress("fig4a", 100, 1e-7, true);
    EXPECT_TRUE(progress.due(100));  // the last step is always drawn
    progress.show(50, 123, 0.0125);
    progress.show(60, 124, std::nan(""));  // no tip yet
    progress.finish();
    line = redirect.written();
  }
  // Step 50 of 100 at dt = 0.1 us: t = 50 x 0.1 us = 5.00 us; the tip at 0.0125 m = 12.5 mm. The
  // ETA is the elapsed time scaled by the steps left, whole seconds (0 on a fast machine).
  const std::regex expected(
      "\rfig4a: step 50/100  t = 5\\.00 us  broken bonds 123  tip x 12\\.5 mm  ETA [0-9]+ s   "
      "\rfig4a: step 60/100  t = 6\\.00 us  broken bonds 124  tip x -  ETA [0-9]+ s   \n");
  EXPECT_TRUE(std::regex_match(line, expected)) << line;
}

TEST(Progress, SilentWhenStderrIsNotATerminal) {
  int pipe_ends[2];
  ASSERT_EQ(::pipe(pipe_ends), 0);
  std::string written;
  {
    Stderr redirect(pipe_ends[1], pipe_ends[0]);
    Progress progress("fig4a", 100, 1e-7, true);  // asked for, but stderr is a pipe
    EXPECT_FALSE(progress.due(100));
    progress.show(50, 123, 0.0125);
    progress.finish();
    written = redirect.written();
  }
  ::close(pipe_ends[0]);
  ::close(pipe_ends[1]);
  EXPECT_EQ(written, "");
}

TEST(Progress, SilentWhenNotAsked) {
  Terminal tty;
  if (tty.slave < 0) GTEST_SKIP() << "no pseudo-terminal on this machine";
  std::string written;
  {
    Stderr redirect(tty.slave, tty.master);
    Progress progress("fig4a", 100, 1e-7, false);  // --quiet, on a terminal
    EXPECT_FALSE(progress.due(100));
    progress.show(50, 123, 0.0125);
    progress.finish();
    written = redirect.written();
  }
  EXPECT_EQ(written, "");
}

}  // namespace
