// SPDX-License-Identifier: BSD-3-Clause
#include "reuleaux/io/checkpoint_file.hpp"

#include "reuleaux/core/error.hpp"
#include "reuleaux/io/atomic_file.hpp"

#include "hdf5_file.hpp"

#include <cstdint>
#include <vector>

namespace reuleaux::io {
namespace {

using detail::Element;
using detail::File;
using detail::Storage;

constexpr const char* kGroup = "/Checkpoint";

}  // namespace

void save_checkpoint(const std::filesystem::path& path, const BuildPlan& plan,
                     const BuildState& state, std::span<const std::size_t> done,
                     const std::string& fingerprint, std::size_t dof) {
  std::vector<std::uint32_t> chunks;
  std::vector<std::uint32_t> reachable;
  std::vector<std::uint32_t> pose_voxel;
  std::vector<std::uint32_t> pose_sample;
  std::vector<std::uint16_t> pose_solutions;
  std::vector<float> pose_manipulability;
  std::vector<double> joints;
  std::vector<double> all_joints;
  for (const std::size_t c : done) {
    const ChunkResult& r = state.chunks.at(c);
    chunks.push_back(static_cast<std::uint32_t>(c));
    reachable.insert(reachable.end(), r.reachable.begin(), r.reachable.end());
    for (const ReachablePose& p : r.poses) {
      pose_voxel.push_back(p.voxel);
      pose_sample.push_back(p.sample);
      pose_solutions.push_back(p.solutions);
      pose_manipulability.push_back(p.manipulability);
    }
    joints.insert(joints.end(), r.joints.begin(), r.joints.end());
    all_joints.insert(all_joints.end(), r.all_joints.begin(), r.all_joints.end());
  }
  write_atomically(path, [&](const std::filesystem::path& tmp) {
    File f(tmp, detail::Mode::Create, path.string());
    f.create_group(kGroup);
    f.write_attribute(kGroup, "fingerprint", fingerprint);
    const std::uint64_t total = plan.chunk_count();
    f.write_attribute(kGroup, "chunk_count", Element::UInt64, &total, 1);
    const std::uint64_t n_dof = dof;
    f.write_attribute(kGroup, "dof", Element::UInt64, &n_dof, 1);
    const std::size_t n = pose_voxel.size();
    f.write("/Checkpoint/chunks", Element::UInt32, chunks.size(), 1, chunks.data(),
            Storage::Compressed);
    f.write("/Checkpoint/voxel_reachable", Element::UInt32, reachable.size(), 1, reachable.data(),
            Storage::Compressed);
    f.write("/Checkpoint/pose_voxel", Element::UInt32, n, 1, pose_voxel.data(),
            Storage::Compressed);
    f.write("/Checkpoint/pose_sample", Element::UInt32, n, 1, pose_sample.data(),
            Storage::Compressed);
    f.write("/Checkpoint/pose_solution_count", Element::UInt16, n, 1, pose_solutions.data(),
            Storage::Compressed);
    f.write("/Checkpoint/pose_manipulability", Element::Float32, n, 1, pose_manipulability.data(),
            Storage::Compressed);
    f.write("/Checkpoint/joints", Element::Float64, joints.size(), 1, joints.data(),
            Storage::Compressed);
    f.write("/Checkpoint/all_joints", Element::Float64, all_joints.size(), 1, all_joints.data(),
            Storage::Compressed);
    f.close();
  });
}

void load_checkpoint(const std::filesystem::path& path, const BuildPlan& plan, BuildState& state,
                     const std::string& fingerprint, std::size_t dof) {
  // A checkpoint write killed midway left a temporary file; the checkpoint itself is whole.
  remove_stale_temporaries(path);
  const File f(path, detail::Mode::Read, path.string());
  if (!f.exists(kGroup)) {
    throw Error(path.string() + ": not a Reuleaux checkpoint (no /Checkpoint group)");
  }
  const std::string stored = f.read_string_attribute(kGroup, "fingerprint");
  if (stored != fingerprint) {
    throw Error(path.string() + ": checkpoint was made with other settings; remove it or use the " +
                "same ones.\n  checkpoint: " + stored + "\n  this run:   " + fingerprint);
  }
  std::uint64_t total = 0;
  std::uint64_t stored_dof = 0;
  f.read_attribute(kGroup, "chunk_count", Element::UInt64, &total, 1);
  f.read_attribute(kGroup, "dof", Element::UInt64, &stored_dof, 1);
  if (total != plan.chunk_count() || stored_dof != dof ||
      state.chunks.size() != plan.chunk_count()) {
    throw Error(path.string() + ": checkpoint has " + std::to_string(total) +
                " chunks, the build " + std::to_string(plan.chunk_count()));
  }
  std::vector<std::uint32_t> chunks;
  std::vector<std::uint32_t> reachable;
  std::vector<std::uint32_t> pose_voxel;
  std::vector<std::uint32_t> pose_sample;
  std::vector<std::uint16_t> pose_solutions;
  std::vector<float> pose_manipulability;
  std::vector<double> joints;
  std::vector<double> all_joints;
  f.read("/Checkpoint/chunks", Element::UInt32, chunks);
  f.read("/Checkpoint/voxel_reachable", Element::UInt32, reachable);
  f.read("/Checkpoint/pose_voxel", Element::UInt32, pose_voxel);
  f.read("/Checkpoint/pose_sample", Element::UInt32, pose_sample);
  f.read("/Checkpoint/pose_solution_count", Element::UInt16, pose_solutions);
  f.read("/Checkpoint/pose_manipulability", Element::Float32, pose_manipulability);
  f.read("/Checkpoint/joints", Element::Float64, joints);
  f.read("/Checkpoint/all_joints", Element::Float64, all_joints);
  const std::size_t n = pose_voxel.size();
  const auto broken = [&](const std::string& what) {
    return Error(path.string() + ": checkpoint is inconsistent: " + what);
  };
  if (pose_sample.size() != n || pose_solutions.size() != n || pose_manipulability.size() != n ||
      joints.size() != n * dof) {
    throw broken("pose tables differ in length");
  }
  std::size_t v_at = 0;
  std::size_t p_at = 0;
  std::size_t a_at = 0;
  for (const std::uint32_t c : chunks) {
    if (c >= plan.chunk_count() || state.done[c] != 0) {
      throw broken("chunk " + std::to_string(c) + " is out of range or repeated");
    }
    ChunkResult& r = state.chunks[c];
    r.clear();
    const std::size_t begin = plan.chunk_begin(c);
    const std::size_t end = plan.chunk_end(c);
    if (v_at + (end - begin) > reachable.size()) {
      throw broken("voxel table too short");
    }
    std::size_t poses = 0;
    for (std::size_t v = begin; v < end; ++v) {
      r.reachable.push_back(reachable[v_at++]);
      poses += r.reachable.back();
    }
    if (p_at + poses > n) {
      throw broken("pose table too short");
    }
    for (std::size_t k = 0; k < poses; ++k, ++p_at) {
      if (pose_voxel[p_at] < begin || pose_voxel[p_at] >= end ||
          pose_sample[p_at] >= plan.offsets.rotation.size()) {
        throw broken("pose " + std::to_string(p_at) + " lies outside its chunk");
      }
      r.poses.push_back(
          {pose_voxel[p_at], pose_sample[p_at], pose_solutions[p_at], pose_manipulability[p_at]});
      r.joints.insert(r.joints.end(), joints.begin() + static_cast<std::ptrdiff_t>(p_at * dof),
                      joints.begin() + static_cast<std::ptrdiff_t>((p_at + 1) * dof));
      if (!all_joints.empty()) {
        const std::size_t count = pose_solutions[p_at] * dof;
        if (a_at + count > all_joints.size()) {
          throw broken("solution table too short");
        }
        r.all_joints.insert(r.all_joints.end(),
                            all_joints.begin() + static_cast<std::ptrdiff_t>(a_at),
                            all_joints.begin() + static_cast<std::ptrdiff_t>(a_at + count));
        a_at += count;
      }
    }
    state.done[c] = 1;
  }
  if (v_at != reachable.size() || p_at != n || a_at != all_joints.size()) {
    throw broken("tables longer than their chunks");
  }
}

}  // namespace reuleaux::io
