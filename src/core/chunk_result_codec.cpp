// SPDX-License-Identifier: BSD-3-Clause
#include "reuleaux/core/chunk_result_codec.hpp"

#include "reuleaux/core/byte_codec.hpp"

#include <array>

namespace reuleaux {
namespace {

ChunkBytes encode(const ChunkResult& result) {
  const std::array<std::uint64_t, 4> header{result.reachable.size(), result.poses.size(),
                                            result.joints.size(), result.all_joints.size()};
  constexpr std::size_t kPoseBytes =
      sizeof(std::uint32_t) + sizeof(std::uint32_t) + sizeof(std::uint16_t) + sizeof(float);
  ByteWriter w(sizeof(header) + result.reachable.size() * sizeof(std::uint32_t) +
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

ChunkResult decode(std::size_t chunk, const ChunkBytes& bytes, const std::string& from) {
  const std::string what = "chunk " + std::to_string(chunk) + "'s result from " + from;
  ByteReader r(bytes, what);
  const auto reachable = r.get<std::uint64_t>();
  const auto poses = r.get<std::uint64_t>();
  const auto joints = r.get<std::uint64_t>();
  const auto all_joints = r.get<std::uint64_t>();
  ChunkResult result;
  r.get_all(result.reachable, reachable);
  r.need_items(
      poses, sizeof(std::uint32_t) + sizeof(std::uint32_t) + sizeof(std::uint16_t) + sizeof(float));
  result.poses.resize(static_cast<std::size_t>(poses));
  for (ReachablePose& p : result.poses) {
    p.voxel = r.get<std::uint32_t>();
    p.sample = r.get<std::uint32_t>();
    p.solutions = r.get<std::uint16_t>();
    p.manipulability = r.get<float>();
  }
  r.get_all(result.joints, joints);
  r.get_all(result.all_joints, all_joints);
  r.expect_end();
  return result;
}

}  // namespace

ChunkCodec<ChunkResult> chunk_result_codec() {
  return {[](std::size_t, const ChunkResult& result) { return encode(result); }, decode};
}

}  // namespace reuleaux
