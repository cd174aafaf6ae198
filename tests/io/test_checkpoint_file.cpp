// SPDX-License-Identifier: BSD-3-Clause
// Checkpoint files: a failed write keeps the previous checkpoint, and temporary files of a
// killed write do not outlive the next run.

#include "reuleaux/core/error.hpp"
#include "reuleaux/io/checkpoint_file.hpp"

#include "support/file_checks.hpp"
#include "support/positioner.hpp"
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <numeric>
#include <vector>

namespace reuleaux {
namespace {

namespace fs = std::filesystem;

/// A finished build of the closed-form positioner.
test::PositionerBuild positioner_build() {
  PlanOptions o;
  o.resolution_m = 0.2;
  o.radius_m = 0.9;
  o.chunk_voxels = 16;
  o.sampling = {SamplingScheme::Fibonacci, 12, 1};
  return test::build_positioner(o, false);
}

std::vector<std::size_t> all_chunks(const BuildPlan& plan) {
  std::vector<std::size_t> done(plan.chunk_count());
  std::iota(done.begin(), done.end(), std::size_t{0});
  return done;
}

fs::path fresh_folder(const std::string& name) {
  const fs::path dir = fs::path(::testing::TempDir()) / ("checkpoint_file_" + name);
  fs::remove_all(dir);
  fs::create_directories(dir);
  return dir;
}

TEST(CheckpointFile, FailedWriteKeepsThePreviousCheckpoint) {
  const test::PositionerBuild b = positioner_build();
  const std::vector<std::size_t> done = all_chunks(b.plan);
  ASSERT_GE(done.size(), 4U);
  const fs::path dir = fresh_folder("failed_write");
  const fs::path path = dir / "map.h5.checkpoint";
  const std::vector<std::size_t> first(done.begin(), done.begin() + 2);
  io::save_checkpoint(path, b.plan, b.state, first, "test", 3);
  const auto size = fs::file_size(path);
  // A full disk, in a child process (see run_in_child).
  const int outcome = test::run_in_child([&] {
    const test::FileSizeLimit limit(size / 2);
    try {
      io::save_checkpoint(path, b.plan, b.state, done, "test", 3);
    } catch (const Error& e) {
      return std::string(e.what()).find("map.h5.checkpoint: ") != std::string::npos ? 0 : 2;
    }
    return 1;  // no error
  });
  EXPECT_EQ(outcome, 0) << "1: saved without an error, 2: an error not naming the file";
  EXPECT_TRUE(test::temporaries_of(path).empty());
  BuildState resumed = make_build_state(b.plan);
  io::load_checkpoint(path, b.plan, resumed, "test", 3);
  EXPECT_EQ(resumed.done_count(), first.size());
}

TEST(CheckpointFile, TemporaryOfAKilledWriteIsRemovedOnResume) {
  const test::PositionerBuild b = positioner_build();
  const std::vector<std::size_t> done = all_chunks(b.plan);
  const fs::path dir = fresh_folder("killed_write");
  const fs::path path = dir / "map.h5.checkpoint";
  io::save_checkpoint(path, b.plan, b.state, done, "test", 3);
  EXPECT_TRUE(test::temporaries_of(path).empty());
  // What a writer killed midway leaves: its temporary file, named by its process id.
  const fs::path left = test::temporary_of(path, test::ended_process_id());
  std::ofstream(left, std::ios::binary) << "half a checkpoint";
  ASSERT_EQ(test::temporaries_of(path).size(), 1U);
  BuildState resumed = make_build_state(b.plan);
  io::load_checkpoint(path, b.plan, resumed, "test", 3);
  EXPECT_EQ(resumed.done_count(), done.size());
  EXPECT_TRUE(test::temporaries_of(path).empty());
  // The next checkpoint write removes it too.
  std::ofstream(left, std::ios::binary) << "half a checkpoint";
  io::save_checkpoint(path, b.plan, b.state, done, "test", 3);
  EXPECT_TRUE(test::temporaries_of(path).empty());
}

}  // namespace
}  // namespace reuleaux
