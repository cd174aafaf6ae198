// SPDX-License-Identifier: BSD-3-Clause
// A map build shared by three "processes" (threads, each with its own build_reachability_map
// call and distributor, exchanging chunks and encoded results through memory as the ranks of an
// MPI job do through messages) against the same build in one call.

#include "reuleaux/core/error.hpp"
#include "reuleaux/io/map_file.hpp"
#include "reuleaux/pipeline/arm.hpp"
#include "reuleaux/pipeline/collision_analysis.hpp"
#include "reuleaux/pipeline/map_analysis.hpp"
#include "reuleaux/pipeline/map_build.hpp"
#include "reuleaux/pipeline/robot.hpp"
#include "reuleaux/pipeline/work_distributor.hpp"

#include "support/shared_work.hpp"
#include "support/test_support.hpp"
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <memory>
#include <sstream>
#include <string>

namespace reuleaux {
namespace {

using ::testing::HasSubstr;

std::string file_text(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

/// The bundled UR5-like arm with self-collision and its collision model (the body filter).
std::shared_ptr<const pipeline::Arm> ur5_like_arm() {
  pipeline::RobotRequest robot;
  robot.urdf = test::bundled("robots/ur5_like/ur5_like.urdf");
  robot.tip_link = "tool0";
  pipeline::ArmOptions options;
  options.collision_model = true;
  return pipeline::make_arm(robot, options);
}

pipeline::MapBuildRequest build_request() {
  pipeline::MapBuildRequest b;
  b.resolution_m = 0.2;
  b.radius_m = 0.8;
  b.sampling = "fibonacci:8";
  b.threads = 1;
  b.chunk_voxels = 8;
  return b;
}

/// Runs `root_request` on the root and `other_request` on the other processes of one build.
test::SharedRun<pipeline::MapBuildResult> run_shared(
    std::size_t processes, const pipeline::Arm& arm, const pipeline::MapBuildRequest& root_request,
    const pipeline::MapBuildRequest& other_request) {
  return test::run_shared(processes, [&](pipeline::WorkDistributor& distributor) {
    pipeline::MapBuildHooks hooks;
    hooks.distributor = &distributor;
    return pipeline::build_reachability_map(
        arm, distributor.is_root() ? root_request : other_request, hooks);
  });
}

TEST(PipelineWorkDistributor, SharedBuildWritesTheSingleProcessMap) {
  const auto arm = ur5_like_arm();
  const std::filesystem::path dir =
      std::filesystem::path(::testing::TempDir()) / "pipeline_work_distributor";
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  pipeline::MapBuildRequest single = build_request();
  single.output = dir / "single.h5";
  const pipeline::MapBuildResult reference = pipeline::build_reachability_map(*arm, single);
  ASSERT_TRUE(reference.map.has_value());
  EXPECT_EQ(reference.map->metadata.process_layout, "ranks: 1, threads: 1");

  pipeline::MapBuildRequest root = build_request();
  root.output = dir / "shared.h5";
  pipeline::MapBuildRequest other = build_request();
  other.output = dir / "ignored.h5";  // only the root writes
  const auto shared = run_shared(3, *arm, root, other);
  ASSERT_EQ(shared.results[0]->status, BuildStatus::Complete);
  ASSERT_TRUE(shared.results[0]->map.has_value());
  EXPECT_FALSE(shared.results[1]->map.has_value());
  EXPECT_FALSE(shared.results[2]->map.has_value());
  EXPECT_GT(shared.chunks_taken[1], 0U);
  EXPECT_GT(shared.chunks_taken[2], 0U);
  EXPECT_GT(shared.bytes_sent, 0U);
  EXPECT_FALSE(std::filesystem::exists(other.output));
  EXPECT_FALSE(std::filesystem::exists(pipeline::checkpoint_path(root.output)));

  const ReachabilityMap a = io::load_map(single.output);
  const ReachabilityMap b = io::load_map(root.output);
  EXPECT_EQ(b.metadata.process_layout, "ranks: 3, threads: 1");
  ASSERT_GT(a.poses.size(), 0U);
  test::expect_same_map_content(a, b);
}

TEST(PipelineWorkDistributor, ProcessesBuildingDifferentMapsAreRefused) {
  const auto arm = ur5_like_arm();
  pipeline::MapBuildRequest other = build_request();
  other.resolution_m = 0.25;
  EXPECT_THAT([&] { static_cast<void>(run_shared(2, *arm, build_request(), other)); },
              ::testing::ThrowsMessage<Error>(HasSubstr("process 1 was given another job")));
}

TEST(PipelineWorkDistributor, SharedCollisionAnalysisWritesTheOneProcessFileOnTheRootOnly) {
  pipeline::RobotRequest request;
  request.urdf = test::bundled("robots/ur5_like/ur5_like.urdf");
  const auto robot = pipeline::load_robot(request);
  const std::filesystem::path dir =
      std::filesystem::path(::testing::TempDir()) / "pipeline_work_distributor_acm";
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  CollisionAnalysisOptions options;
  options.samples = 400;
  options.always_samples = 100;
  options.threads = 1;
  const pipeline::CollisionAnalysisRun alone =
      pipeline::analyse_collisions(*robot, options, dir / "alone.yaml");
  EXPECT_EQ(pipeline::to_string(alone.processes), "ranks: 1, threads: 1");
  ASSERT_GT(alone.result.never, 0U);

  const auto shared = test::run_shared(2, [&](pipeline::WorkDistributor& distributor) {
    return pipeline::analyse_collisions(
        *robot, options, dir / (distributor.is_root() ? "shared.yaml" : "ignored.yaml"),
        &distributor);
  });
  EXPECT_EQ(pipeline::to_string(shared.results[0]->processes), "ranks: 2, threads: 1");
  EXPECT_GT(shared.chunks_taken[1], 0U);
  EXPECT_EQ(file_text(dir / "shared.yaml"), file_text(dir / "alone.yaml"));
  EXPECT_FALSE(std::filesystem::exists(dir / "ignored.yaml"));

  CollisionAnalysisOptions other = options;
  other.seed = 2;
  EXPECT_THAT(
      [&] {
        (void)test::run_shared(2, [&](pipeline::WorkDistributor& distributor) {
          return pipeline::analyse_collisions(*robot, distributor.is_root() ? options : other, {},
                                              &distributor);
        });
      },
      ::testing::ThrowsMessage<Error>(HasSubstr("process 1 was given another job")));
}

TEST(PipelineWorkDistributor, SharedEvaluationCountsAsOneProcessAndRefusesOtherOptions) {
  const auto arm = ur5_like_arm();
  pipeline::MapBuildRequest build = build_request();
  const pipeline::MapBuildResult built = pipeline::build_reachability_map(*arm, build);
  ASSERT_TRUE(built.map.has_value());
  MapEvaluationOptions options;
  options.samples = 600;
  options.fk_samples = 300;
  options.threads = 1;
  const EvaluationResult alone = pipeline::evaluate_accuracy(*arm, *built.map, options);
  const auto shared = test::run_shared(2, [&](pipeline::WorkDistributor& distributor) {
    return pipeline::evaluate_accuracy(*arm, *built.map, options, distributor);
  });
  EXPECT_EQ(shared.results[0]->result.uniform, alone.uniform);
  EXPECT_EQ(shared.results[0]->result.forward_kinematics, alone.forward_kinematics);
  EXPECT_GT(alone.forward_kinematics.true_positive, 0U);
  EXPECT_EQ(pipeline::to_string(shared.results[0]->processes), "ranks: 2, threads: 1");
  EXPECT_GT(shared.chunks_taken[1], 0U);

  MapEvaluationOptions other = options;
  other.samples = 700;
  EXPECT_THAT(
      [&] {
        (void)test::run_shared(2, [&](pipeline::WorkDistributor& distributor) {
          return pipeline::evaluate_accuracy(*arm, *built.map,
                                             distributor.is_root() ? options : other, distributor);
        });
      },
      ::testing::ThrowsMessage<Error>(HasSubstr("samples=700")));
}

}  // namespace
}  // namespace reuleaux
