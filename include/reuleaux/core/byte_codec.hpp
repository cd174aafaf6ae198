// SPDX-License-Identifier: BSD-3-Clause
#pragma once

/// @file
/// Plain values to bytes and back, for chunk results sent between processes (ChunkCodec): each
/// value copied on its own, so no struct padding travels. Both sides must be the same kind of
/// machine (byte order, type sizes): the processes of one job run one program.

#include "reuleaux/core/error.hpp"

#include <cstddef>
#include <cstdint>
#include <cstring>
#include <string>
#include <type_traits>
#include <utility>
#include <vector>

namespace reuleaux {

/// Appends values to a byte buffer.
class ByteWriter {
 public:
  /// Reserves `size` bytes (a hint; the buffer grows as needed).
  explicit ByteWriter(std::size_t size = 0) { bytes_.reserve(size); }
  template <typename T>
  void put(const T& value) {
    static_assert(std::is_trivially_copyable_v<T>);
    const std::size_t at = bytes_.size();
    bytes_.resize(at + sizeof(T));
    std::memcpy(bytes_.data() + at, &value, sizeof(T));
  }
  /// The values, without their count.
  template <typename T>
  void put_all(const std::vector<T>& values) {
    static_assert(std::is_trivially_copyable_v<T>);
    if (!values.empty()) {
      const std::size_t at = bytes_.size();
      bytes_.resize(at + values.size() * sizeof(T));
      std::memcpy(bytes_.data() + at, values.data(), values.size() * sizeof(T));
    }
  }
  [[nodiscard]] std::vector<unsigned char> take() noexcept { return std::move(bytes_); }

 private:
  std::vector<unsigned char> bytes_;
};

/// Reads values back in the order they were written. Throws reuleaux::Error, naming `what` (e.g.
/// "chunk 3's result from rank 1"), when the bytes run out.
class ByteReader {
 public:
  /// `bytes` and `what` must outlive the reader.
  ByteReader(const std::vector<unsigned char>& bytes, const std::string& what)
      : bytes_(bytes), what_(what) {}
  template <typename T>
  [[nodiscard]] T get() {
    static_assert(std::is_trivially_copyable_v<T>);
    need_items(1, sizeof(T));
    T value;
    std::memcpy(&value, bytes_.data() + at_, sizeof(T));
    at_ += sizeof(T);
    return value;
  }
  /// `count` values into `values` (resized).
  template <typename T>
  void get_all(std::vector<T>& values, std::uint64_t count) {
    static_assert(std::is_trivially_copyable_v<T>);
    need_items(count, sizeof(T));
    values.resize(static_cast<std::size_t>(count));
    if (count > 0) {
      std::memcpy(values.data(), bytes_.data() + at_, values.size() * sizeof(T));
      at_ += values.size() * sizeof(T);
    }
  }
  /// Throws unless `count` items of `item_bytes` each are left.
  void need_items(std::uint64_t count, std::size_t item_bytes) const {
    if (count > (bytes_.size() - at_) / item_bytes) {
      throw Error(what_ + " is truncated: " + std::to_string(bytes_.size()) + " bytes");
    }
  }
  /// Throws unless every byte has been read.
  void expect_end() const {
    if (at_ != bytes_.size()) {
      throw Error(what_ + " has " + std::to_string(bytes_.size()) +
                  " bytes, more than its counts say");
    }
  }

 private:
  const std::vector<unsigned char>& bytes_;
  const std::string& what_;
  std::size_t at_ = 0;
};

}  // namespace reuleaux
