// SPDX-License-Identifier: BSD-3-Clause
#include "reuleaux/io/atomic_file.hpp"

#include "reuleaux/core/error.hpp"

#include "atomic_file_detail.hpp"
#include <fcntl.h>
#include <signal.h>
#include <sys/stat.h>
#include <unistd.h>

#include <array>
#include <cerrno>
#include <charconv>
#include <random>
#include <string>
#include <system_error>
#include <utility>

namespace reuleaux::io {
namespace detail {

std::string errno_reason(int error) {
  std::string reason = std::generic_category().message(error);
  if (error == ENOSPC || error == EDQUOT) {
    reason += " (disk full?)";
  } else if (error == EFBIG) {
    reason += " (disk full, or a file size limit?)";
  }
  return reason;
}

void write_all(int fd, std::string_view bytes, const std::filesystem::path& shown) {
  while (!bytes.empty()) {
    const ssize_t n = ::write(fd, bytes.data(), bytes.size());
    if (n < 0 && errno == EINTR) {
      continue;
    }
    if (n <= 0) {
      // A regular file accepts at least one byte unless something is wrong; 0 means no space.
      const int error = n < 0 ? errno : ENOSPC;
      throw Error(shown.string() + ": cannot write the file: " + errno_reason(error));
    }
    bytes.remove_prefix(static_cast<std::size_t>(n));
  }
}

void sync_and_close(int fd, const std::filesystem::path& shown) {
  // Data of a full disk or a failing network file system may only be refused here.
  const int synced = ::fsync(fd);
  const int sync_error = errno;
  // close() is not retried after EINTR on Linux: the descriptor is released either way.
  const int closed = ::close(fd);
  const int close_error = errno;
  if (synced != 0) {
    throw Error(shown.string() + ": cannot flush the file to disk: " + errno_reason(sync_error));
  }
  if (closed != 0) {
    throw Error(shown.string() + ": cannot close the file: " + errno_reason(close_error));
  }
}

}  // namespace detail

namespace {

constexpr std::string_view kMarker = ".partial-";

std::string host_name() {
  std::array<char, 256> name{};
  if (::gethostname(name.data(), name.size() - 1) != 0 || name[0] == '\0') {
    return "host";
  }
  std::string host(name.data());
  // Keep the name a plain file-name part.
  for (char& c : host) {
    if (c == '/' || c == '\\') {
      c = '_';
    }
  }
  return host;
}

/// "<target file name>.partial-<host>-": how every temporary of `path` on this host starts.
std::string temporary_prefix(const std::filesystem::path& path, const std::string& host) {
  return path.filename().string() + std::string(kMarker) + host + "-";
}

/// Creates a new temporary file for `path`; returns its descriptor and sets `tmp`.
int create_temporary(const std::filesystem::path& path, std::filesystem::path& tmp) {
  const std::string prefix = temporary_prefix(path, host_name()) + std::to_string(::getpid()) + "-";
  std::random_device random;
  int error = 0;
  for (int attempt = 0; attempt < 100; ++attempt) {
    const std::uint64_t tag = (std::uint64_t{random()} << 32U) ^ random();
    std::array<char, 17> hex{};
    const auto end = std::to_chars(hex.data(), hex.data() + 16, tag, 16).ptr;
    tmp = path;
    tmp.replace_filename(prefix + std::string(hex.data(), end));
    const int fd = ::open(tmp.c_str(), O_WRONLY | O_CREAT | O_EXCL | O_CLOEXEC, 0666);
    if (fd >= 0) {
      return fd;
    }
    error = errno;
    if (error != EEXIST && error != EINTR) {
      break;
    }
  }
  throw Error(path.string() + ": cannot create the file: " + detail::errno_reason(error) +
              " (does its folder exist and is it writable?)");
}

/// Renames `tmp` onto `path`, then syncs their folder so that the rename survives a crash.
void move_into_place(const std::filesystem::path& tmp, const std::filesystem::path& path) {
  if (::rename(tmp.c_str(), path.c_str()) != 0) {
    throw Error(path.string() +
                ": cannot move the finished file into place: " + detail::errno_reason(errno));
  }
  // Best effort: the complete file is in place; a folder that cannot be synced (some file
  // systems refuse) only loses the rename in a system crash, which leaves the old file.
  std::filesystem::path folder = path.parent_path();
  if (folder.empty()) {
    folder = ".";
  }
  const int dir = ::open(folder.c_str(), O_RDONLY | O_DIRECTORY | O_CLOEXEC);
  if (dir >= 0) {
    (void)::fsync(dir);
    (void)::close(dir);
  }
}

void refuse_folder(const std::filesystem::path& path) {
  std::error_code ec;
  if (std::filesystem::is_directory(path, ec)) {
    throw Error(path.string() + ": is a folder; give a file name");
  }
}

/// The size of the file `path` holds, or throws naming `shown`.
std::uint64_t file_size(const std::filesystem::path& path, const std::filesystem::path& shown) {
  struct stat st {};
  if (::stat(path.c_str(), &st) != 0) {
    throw Error(shown.string() + ": cannot check the written file: " + detail::errno_reason(errno));
  }
  return static_cast<std::uint64_t>(st.st_size);
}

}  // namespace

AtomicFile::AtomicFile(std::filesystem::path path) : path_(std::move(path)) {
  refuse_folder(path_);
  remove_stale_temporaries(path_);
  fd_ = create_temporary(path_, tmp_);
}

AtomicFile::~AtomicFile() { discard(); }

void AtomicFile::discard() noexcept {
  if (fd_ >= 0) {
    (void)::close(fd_);
    fd_ = -1;
  }
  if (!committed_ && !tmp_.empty()) {
    (void)::unlink(tmp_.c_str());
  }
}

void AtomicFile::write(std::string_view bytes) {
  if (fd_ < 0) {
    throw Error(path_.string() + ": written to after commit");
  }
  detail::write_all(fd_, bytes, path_);
  size_ += bytes.size();
}

void AtomicFile::commit() {
  if (fd_ < 0) {
    throw Error(path_.string() + ": committed twice");
  }
  try {
    const int fd = std::exchange(fd_, -1);
    detail::sync_and_close(fd, path_);
    const std::uint64_t on_disk = file_size(tmp_, path_);
    if (on_disk != size_) {
      throw Error(path_.string() + ": the written file holds " + std::to_string(on_disk) +
                  " bytes instead of " + std::to_string(size_) + " (disk full?)");
    }
    move_into_place(tmp_, path_);
    committed_ = true;
  } catch (...) {
    discard();
    throw;
  }
}

void write_atomically(const std::filesystem::path& path,
                      const std::function<void(const std::filesystem::path& temporary)>& write) {
  refuse_folder(path);
  remove_stale_temporaries(path);
  std::filesystem::path tmp;
  // The temporary name is reserved by creating the file; `write` then reopens it by name.
  (void)::close(create_temporary(path, tmp));
  try {
    write(tmp);
    const int fd = ::open(tmp.c_str(), O_RDONLY | O_CLOEXEC);
    if (fd < 0) {
      throw Error(path.string() +
                  ": cannot reopen the written file: " + detail::errno_reason(errno));
    }
    detail::sync_and_close(fd, path);
    if (file_size(tmp, path) == 0) {
      throw Error(path.string() + ": the written file is empty (disk full?)");
    }
    move_into_place(tmp, path);
  } catch (...) {
    (void)::unlink(tmp.c_str());
    throw;
  }
}

void write_text_file_atomically(const std::filesystem::path& path, std::string_view text) {
  AtomicFile file(path);
  file.write(text);
  file.commit();
}

void check_writable(const std::filesystem::path& path) { const AtomicFile probe(path); }

void check_output_is_not_input(const std::filesystem::path& output,
                               const std::vector<std::filesystem::path>& inputs) {
  const auto same_file = [&](const std::filesystem::path& input) {
    std::error_code ec;
    if (std::filesystem::exists(output, ec) && std::filesystem::exists(input, ec)) {
      const bool same = std::filesystem::equivalent(output, input, ec);
      return same && !ec;
    }
    std::error_code ec_output;
    std::error_code ec_input;
    const std::filesystem::path a = std::filesystem::weakly_canonical(output, ec_output);
    const std::filesystem::path b = std::filesystem::weakly_canonical(input, ec_input);
    return !ec_output && !ec_input && a == b;
  };
  for (const std::filesystem::path& input : inputs) {
    if (!input.empty() && same_file(input)) {
      throw Error(output.string() + ": the output would replace the input file " + input.string() +
                  "; choose another output name");
    }
  }
}

void remove_stale_temporaries(const std::filesystem::path& path) {
  const std::string prefix = temporary_prefix(path, host_name());
  std::filesystem::path folder = path.parent_path();
  if (folder.empty()) {
    folder = ".";
  }
  std::error_code ec;
  for (std::filesystem::directory_iterator it(folder, ec), end; !ec && it != end;
       it.increment(ec)) {
    const std::string name = it->path().filename().string();
    if (name.size() <= prefix.size() || name.compare(0, prefix.size(), prefix) != 0) {
      continue;
    }
    // "<pid>-<random>" follows the prefix.
    const std::string_view rest = std::string_view(name).substr(prefix.size());
    long pid = 0;
    const auto [stop, parsed] = std::from_chars(rest.data(), rest.data() + rest.size(), pid);
    if (parsed != std::errc() || stop == rest.data() + rest.size() || *stop != '-' || pid <= 0 ||
        pid == ::getpid()) {
      continue;
    }
    // Only a process that no longer exists is known to have given its file up.
    if (::kill(static_cast<pid_t>(pid), 0) != 0 && errno == ESRCH) {
      std::error_code ignored;
      std::filesystem::remove(it->path(), ignored);
    }
  }
}

}  // namespace reuleaux::io
