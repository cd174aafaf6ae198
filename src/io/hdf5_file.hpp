// SPDX-License-Identifier: BSD-3-Clause
#pragma once

// Private RAII wrappers around the HDF5 C API, used by the map and checkpoint file formats.
// Every failing HDF5 call becomes a reuleaux::Error naming the file and the object; HDF5's own
// error-stack printing is silenced while a File is open.

#include <hdf5.h>

#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

namespace reuleaux::io::detail {

/// An owned HDF5 identifier closed by the matching H5?close function.
class Handle {
 public:
  using Closer = herr_t (*)(hid_t);
  Handle() = default;
  Handle(hid_t id, Closer closer) noexcept : id_(id), closer_(closer) {}
  Handle(const Handle&) = delete;
  Handle& operator=(const Handle&) = delete;
  Handle(Handle&& other) noexcept : id_(other.id_), closer_(other.closer_) { other.id_ = -1; }
  Handle& operator=(Handle&& other) noexcept;
  ~Handle();
  [[nodiscard]] hid_t get() const noexcept { return id_; }
  [[nodiscard]] bool valid() const noexcept { return id_ >= 0; }
  /// Gives up ownership (the caller closes the identifier).
  [[nodiscard]] hid_t release() noexcept {
    const hid_t id = id_;
    id_ = -1;
    return id;
  }

 private:
  hid_t id_ = -1;
  Closer closer_ = nullptr;
};

/// Silences HDF5's automatic error printing for its lifetime, restoring the previous handler.
class ErrorSilencer {
 public:
  ErrorSilencer() noexcept;
  ErrorSilencer(const ErrorSilencer&) = delete;
  ErrorSilencer& operator=(const ErrorSilencer&) = delete;
  ErrorSilencer(ErrorSilencer&&) = delete;
  ErrorSilencer& operator=(ErrorSilencer&&) = delete;
  ~ErrorSilencer();

 private:
  H5E_auto2_t func_ = nullptr;
  void* data_ = nullptr;
};

/// The most a dataset's values may outnumber its stored bytes: above deflate's limit (about
/// 1032:1), so that any real file passes while a few bytes cannot declare millions of rows.
inline constexpr double kMaxCompressionRatio = 1100.0;

/// The deflate level of compressed datasets: fast, and nearly as small as higher levels on
/// the maps' shuffled numbers.
inline constexpr int kDeflateLevel = 1;

/// Element types of the datasets we read and write.
enum class Element { Float32, Float64, UInt16, UInt32, UInt64 };

/// Storage of a written dataset.
enum class Storage {
  Contiguous,   ///< as the original tool's sphere dataset
  ChunkedHalf,  ///< chunked (ceil(rows/2) rows), max rows unlimited: the original pose dataset
  /// Chunked, shuffle + deflate (level 1): our own data. The chunks are filtered by this
  /// project, on File::set_threads threads, and written as they are: the file holds what HDF5's
  /// own filters write, and any reader decodes it with them.
  Compressed,
};

enum class Mode { Create, Read };

/// An open HDF5 file: created (truncating) or opened read-only.
class File {
 public:
  /// Create: a new file, built in memory and written to `path` by close(), so that a full disk
  /// is met by this project's checked writes rather than inside HDF5 (which leaves a file it
  /// could not flush half-closed, and crashes at exit). Read: opens `path` read-only, throwing
  /// reuleaux::Error for a missing, non-HDF5, corrupt or truncated file. Errors name `shown`
  /// (the path users know).
  File(const std::filesystem::path& path, Mode mode, const std::string& shown);
  File(const File&) = delete;
  File& operator=(const File&) = delete;
  File(File&&) = delete;
  File& operator=(File&&) = delete;
  ~File() = default;

  [[nodiscard]] const std::string& name() const noexcept { return name_; }
  /// Threads that compress the chunks of Storage::Compressed datasets (0: all cores; 1 by
  /// default).
  void set_threads(std::size_t threads) noexcept { threads_ = threads; }
  [[nodiscard]] bool exists(const std::string& object) const;

  void create_group(const std::string& group);
  /// Writes a rows x cols dataset of `element`s from row-major `data` (rows * cols values).
  void write(const std::string& dataset, Element element, std::size_t rows, std::size_t cols,
             const void* data, Storage storage);
  /// Dimensions (rows, cols) of a 1- or 2-D dataset (cols = 1 for 1-D). Throws when the
  /// values declared outnumber the bytes stored by more than kMaxCompressionRatio.
  [[nodiscard]] std::pair<std::size_t, std::size_t> shape(const std::string& dataset) const;
  /// Reads a whole dataset converted to `element` into `out` (rows * cols values, resized).
  template <typename T>
  void read(const std::string& dataset, Element element, std::vector<T>& out) const {
    const auto [rows, cols] = shape(dataset);
    out.resize(rows * cols);
    read_raw(dataset, element, out.data(), rows * cols);
  }

  void write_attribute(const std::string& object, const std::string& name,
                       const std::string& value);
  void write_attribute(const std::string& object, const std::string& name, Element element,
                       const void* values, std::size_t count);
  [[nodiscard]] bool has_attribute(const std::string& object, const std::string& name) const;
  [[nodiscard]] std::string read_string_attribute(const std::string& object,
                                                  const std::string& name) const;
  /// Reads a numeric attribute of `count` values converted to `element`.
  void read_attribute(const std::string& object, const std::string& name, Element element,
                      void* values, std::size_t count) const;

  /// Closes the file; a created one is first written to its path (truncated, every byte
  /// checked, flushed to disk). Throws reuleaux::Error when that fails; the path may then hold
  /// a partial file (write it under a temporary name, see write_atomically).
  void close();

 private:
  void read_raw(const std::string& dataset, Element element, void* data, std::size_t count) const;
  [[noreturn]] void fail(const std::string& what) const;

  ErrorSilencer silencer_;  // first member: silences HDF5 until the file is closed
  Handle file_;
  std::string name_;
  std::filesystem::path created_;  // where close() writes a created file; empty when read
  std::size_t threads_ = 1;

  void write_filtered_chunks(hid_t ds, const std::string& dataset, Element element,
                             std::size_t rows, std::size_t cols, std::size_t chunk_rows,
                             const void* data) const;
};

}  // namespace reuleaux::io::detail
