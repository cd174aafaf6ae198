// SPDX-License-Identifier: BSD-3-Clause
// Chunk results as bytes: a header of five counts, then the values, each field copied on its own
// (no struct padding travels).
#include "reuleaux/core/error.hpp"
#include "reuleaux/mpi/mpi_distributor.hpp"

#include <array>
#include <cstring>

namespace reuleaux::mpi {
namespace {

constexpr std::size_t kPoseBytes =
    sizeof(std::uint32_t) + sizeof(std::uint32_t) + sizeof(std::uint16_t) + sizeof(float);

class Writer {
 public:
  explicit Writer(std::size_t size) : bytes_(size) {}
  template <typename T>
  void put(const T& value) noexcept {
    std::memcpy(bytes_.data() + at_, &value, sizeof(T));
    at_ += sizeof(T);
  }
  template <typename T>
  void put_all(const std::vector<T>& values) noexcept {
    if (!values.empty()) {
      std::memcpy(bytes_.data() + at_, values.data(), values.size() * sizeof(T));
      at_ += values.size() * sizeof(T);
    }
  }
  [[nodiscard]] std::vector<unsigned char> take() noexcept { return std::move(bytes_); }

 private:
  std::vector<unsigned char> bytes_;
  std::size_t at_ = 0;
};

class Reader {
 public:
  Reader(const std::vector<unsigned char>& bytes, const std::string& from)
      : bytes_(bytes), from_(from) {}
  template <typename T>
  [[nodiscard]] T get() {
    need(sizeof(T));
    T value;
    std::memcpy(&value, bytes_.data() + at_, sizeof(T));
    at_ += sizeof(T);
    return value;
  }
  template <typename T>
  void get_all(std::vector<T>& values, std::uint64_t count) {
    need_items(count, sizeof(T));
    values.resize(count);
    if (count > 0) {
      std::memcpy(values.data(), bytes_.data() + at_, count * sizeof(T));
      at_ += count * sizeof(T);
    }
  }
  void need(std::uint64_t n) const { need_items(n, 1); }
  void need_items(std::uint64_t count, std::size_t item_bytes) const {
    if (count > (bytes_.size() - at_) / item_bytes) {
      throw Error("chunk result from " + from_ + " is truncated: " + std::to_string(bytes_.size()) +
                  " bytes");
    }
  }
  [[nodiscard]] bool at_end() const noexcept { return at_ == bytes_.size(); }

 private:
  const std::vector<unsigned char>& bytes_;
  const std::string& from_;
  std::size_t at_ = 0;
};

}  // namespace

std::vector<unsigned char> encode_chunk(std::size_t chunk, const ChunkResult& result) {
  const std::array<std::uint64_t, 5> header{chunk, result.reachable.size(), result.poses.size(),
                                            result.joints.size(), result.all_joints.size()};
  Writer w(sizeof(header) + result.reachable.size() * sizeof(std::uint32_t) +
           result.poses.size() * kPoseBytes +
           (result.joints.size() + result.all_joints.size()) * sizeof(double));
  for (const std::uint64_t h : header) {
    w.put(h);
  }
  w.put_all(result.reachable);
  for (const ReachablePose& p : result.poses) {
    w.put(p.voxel);
    w.put(p.sample);
    w.put(p.solutions);
    w.put(p.manipulability);
  }
  w.put_all(result.joints);
  w.put_all(result.all_joints);
  return w.take();
}

std::pair<std::size_t, ChunkResult> decode_chunk(const std::vector<unsigned char>& bytes,
                                                 const std::string& from) {
  Reader r(bytes, from);
  const auto chunk = r.get<std::uint64_t>();
  const auto reachable = r.get<std::uint64_t>();
  const auto poses = r.get<std::uint64_t>();
  const auto joints = r.get<std::uint64_t>();
  const auto all_joints = r.get<std::uint64_t>();
  ChunkResult result;
  r.get_all(result.reachable, reachable);
  r.need_items(poses, kPoseBytes);
  result.poses.resize(poses);
  for (ReachablePose& p : result.poses) {
    p.voxel = r.get<std::uint32_t>();
    p.sample = r.get<std::uint32_t>();
    p.solutions = r.get<std::uint16_t>();
    p.manipulability = r.get<float>();
  }
  r.get_all(result.joints, joints);
  r.get_all(result.all_joints, all_joints);
  if (!r.at_end()) {
    throw Error("chunk result from " + from + " has " + std::to_string(bytes.size()) +
                " bytes, more than its counts say");
  }
  return {static_cast<std::size_t>(chunk), std::move(result)};
}

}  // namespace reuleaux::mpi
