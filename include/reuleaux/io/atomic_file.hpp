// SPDX-License-Identifier: BSD-3-Clause
#pragma once

/// @file
/// Writing output files atomically: the data go to a temporary file in the target's folder,
/// which is flushed to disk, closed and checked before it is renamed onto the target. The
/// target name therefore holds either its old content or the complete new file, never a partial
/// one, and a failed write leaves the old content in place and no temporary file behind.
///
/// Temporary files are named `<target>.partial-<host>-<pid>-<random>`: unique, so that two
/// programs writing the same target do not clash (the last rename wins). One left behind by a
/// killed program is removed by the next AtomicFile for the same target on the same host, once
/// its process is gone (remove_stale_temporaries).
///
/// Renaming replaces the target's directory entry: when the target is a symbolic link, the link
/// is replaced by the new file and what it pointed to is left unchanged.

#include <cstdint>
#include <filesystem>
#include <functional>
#include <string_view>
#include <vector>

namespace reuleaux::io {

/// An output file being written under a temporary name; commit() puts it in place. Destroyed
/// without commit() (an error, an exception), it removes its temporary file and leaves the
/// target as it was. Not copyable; one thread at a time.
class AtomicFile {
 public:
  /// Creates a new temporary file beside `path` (first removing stale ones of the same target).
  /// Throws reuleaux::Error naming `path` and the reason when `path` is a folder or the file
  /// cannot be created (missing folder, no permission).
  explicit AtomicFile(std::filesystem::path path);
  AtomicFile(const AtomicFile&) = delete;
  AtomicFile& operator=(const AtomicFile&) = delete;
  AtomicFile(AtomicFile&&) = delete;
  AtomicFile& operator=(AtomicFile&&) = delete;
  ~AtomicFile();

  /// Appends `bytes` to the temporary file. Throws reuleaux::Error naming the target and the
  /// reason (e.g. "No space left on device (disk full?)").
  void write(std::string_view bytes);

  /// Flushes the data to disk (fsync), closes the file, checks that it holds every byte written
  /// and renames it onto the target; then syncs the folder (best effort). Throws
  /// reuleaux::Error naming the target and the reason when any step fails; the temporary file
  /// is then removed and the target left as it was. Call once.
  void commit();

  /// The target.
  [[nodiscard]] const std::filesystem::path& path() const noexcept { return path_; }
  /// Where the data go until commit().
  [[nodiscard]] const std::filesystem::path& temporary_path() const noexcept { return tmp_; }
  /// Bytes written so far.
  [[nodiscard]] std::uint64_t size() const noexcept { return size_; }

 private:
  void discard() noexcept;

  std::filesystem::path path_;
  std::filesystem::path tmp_;
  int fd_ = -1;
  std::uint64_t size_ = 0;
  bool committed_ = false;
};

/// For writers that open a file by name (HDF5): calls `write(temporary)` with the path of a new,
/// empty temporary file beside `path`, which it may truncate and rewrite; then flushes that file
/// to disk, checks that it is not empty and renames it onto `path`, as AtomicFile::commit().
/// When `write` throws or a step fails, the temporary file is removed, `path` is left as it was
/// and the exception (or a reuleaux::Error naming `path` and the reason) propagates.
void write_atomically(const std::filesystem::path& path,
                      const std::function<void(const std::filesystem::path& temporary)>& write);

/// Writes `text` to `path` atomically (AtomicFile). Throws reuleaux::Error as AtomicFile does.
void write_text_file_atomically(const std::filesystem::path& path, std::string_view text);

/// Throws reuleaux::Error naming `path` when a file cannot be created there (checked by creating
/// and removing a temporary file beside it) or when `path` is a folder, so long computations
/// fail before they start.
void check_writable(const std::filesystem::path& path);

/// Throws reuleaux::Error naming both files when `output` is one of `inputs`: the same file
/// through another spelling, a relative path, a symbolic link or a hard link. Inputs that do
/// not exist are compared by their normalised absolute paths.
void check_output_is_not_input(const std::filesystem::path& output,
                               const std::vector<std::filesystem::path>& inputs);

/// Removes temporary files of `path` (see the file overview) left by programs on this host that
/// are no longer running. Reports no errors: files it cannot list or remove are left.
void remove_stale_temporaries(const std::filesystem::path& path);

}  // namespace reuleaux::io
