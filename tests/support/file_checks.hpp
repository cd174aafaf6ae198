// SPDX-License-Identifier: BSD-3-Clause
#pragma once

// Helpers for tests of output files: a file size limit standing in for a full disk, a process id
// no longer in use, and the temporary files an atomic write leaves (or should not leave).

#include <gtest/gtest.h>
#include <signal.h>
#include <sys/resource.h>
#include <sys/types.h>
#include <sys/wait.h>
#include <unistd.h>

#include <array>
#include <filesystem>
#include <string>
#include <vector>

namespace reuleaux::test {

/// Limits the size of files this process writes (RLIMIT_FSIZE), as a full disk does: writes
/// beyond it fail with EFBIG. Restores the limit and the SIGXFSZ handler when destroyed.
class FileSizeLimit {
 public:
  explicit FileSizeLimit(rlim_t bytes) {
    EXPECT_EQ(::getrlimit(RLIMIT_FSIZE, &saved_), 0);
    old_handler_ = ::signal(SIGXFSZ, SIG_IGN);  // otherwise the process is killed
    rlimit limit = saved_;
    limit.rlim_cur = bytes;
    EXPECT_EQ(::setrlimit(RLIMIT_FSIZE, &limit), 0);
  }
  FileSizeLimit(const FileSizeLimit&) = delete;
  FileSizeLimit& operator=(const FileSizeLimit&) = delete;
  ~FileSizeLimit() {
    ::setrlimit(RLIMIT_FSIZE, &saved_);
    ::signal(SIGXFSZ, old_handler_);
  }

 private:
  rlimit saved_{};
  sighandler_t old_handler_ = SIG_DFL;
};

/// A process id that is no longer in use: a child that has exited and been reaped.
inline pid_t ended_process_id() {
  const pid_t child = ::fork();
  if (child == 0) {
    ::_exit(0);
  }
  int status = 0;
  EXPECT_GT(child, 0);
  EXPECT_EQ(::waitpid(child, &status, 0), child);
  return child;
}

/// Runs `body` in a child process and returns its result (0..255), or 256 + the signal that
/// ended the child. The child leaves with _exit(), skipping exit handlers: HDF5 1.10's handler
/// crashes on a file whose close failed (as after a full disk), which is what the callers test.
template <typename Body>
int run_in_child(const Body& body) {
  const pid_t child = ::fork();
  if (child == 0) {
    int result = 255;
    try {
      result = body();
    } catch (...) {
      result = 254;
    }
    ::_exit(result);
  }
  int status = 0;
  EXPECT_GT(child, 0);
  EXPECT_EQ(::waitpid(child, &status, 0), child);
  return WIFEXITED(status) ? WEXITSTATUS(status) : 256 + WTERMSIG(status);
}

/// This machine's host name.
inline std::string host_name() {
  std::array<char, 256> name{};
  EXPECT_EQ(::gethostname(name.data(), name.size() - 1), 0);
  return name.data();
}

/// The name a temporary file of `target` written by process `pid` on this host would have.
inline std::filesystem::path temporary_of(const std::filesystem::path& target, pid_t pid) {
  std::filesystem::path p = target;
  p += ".partial-" + host_name() + "-" + std::to_string(pid) + "-0123abcd";
  return p;
}

/// Files beside `target` whose names start with its name and ".partial" (temporary files).
inline std::vector<std::string> temporaries_of(const std::filesystem::path& target) {
  std::vector<std::string> found;
  const std::string prefix = target.filename().string() + ".partial";
  for (const auto& e : std::filesystem::directory_iterator(target.parent_path())) {
    const std::string name = e.path().filename().string();
    if (name.rfind(prefix, 0) == 0) {
      found.push_back(name);
    }
  }
  return found;
}

}  // namespace reuleaux::test
