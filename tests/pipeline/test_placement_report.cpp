// SPDX-License-Identifier: BSD-3-Clause
// The placement report: JSON read back with an independent parser, and the terminal table.

#include "reuleaux/pipeline/placement_report.hpp"

#include "analysis/placement_fixtures.hpp"
#include "support/planar.hpp"
#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <yaml-cpp/yaml.h>

#include <sstream>

namespace reuleaux {
namespace {

using ::testing::HasSubstr;

TEST(PlacementReport, JsonHoldsBasesReachAndSolutions) {
  const RobotModel model = test::planar_arm({0.5, 0.4, 0.1});
  const KinematicChain chain(model, ChainOptions{"base_link", "tip", Pose::Identity(), {}});
  const test::Planar3RIk ik(chain, {0.5, 0.4, 0.1});
  PlacementProblem problem;
  problem.chain = &chain;
  problem.ik = &ik;
  problem.T_world_tasks = {upright_pose(0.0, 0.0, 0.0, 0.0), upright_pose(5.0, 0.0, 0.0, 0.0)};
  PlacementOptions opt;
  opt.method = PlacementMethod::User;
  opt.user_bases = {upright_pose(-0.7, 0.0, 0.0, 0.2)};
  const PlacementResult r = place_base(problem, ReachabilityMap{}, opt);
  const pipeline::PlacementReport report{
      &r, problem.T_world_tasks, {"near", "far \"x\""}, chain.joint_names()};
  std::ostringstream out;
  pipeline::write_placement_json(out, report);

  const YAML::Node j = YAML::Load(out.str());
  EXPECT_EQ(j["method"].as<std::string>(), "user");
  ASSERT_EQ(j["bases"].size(), 1U);
  const YAML::Node b = j["bases"][0];
  EXPECT_EQ(b["reached"].as<int>(), 1);
  EXPECT_NEAR(b["position"][0].as<double>(), -0.7, 1e-9);
  EXPECT_NEAR(b["yaw_rad"].as<double>(), 0.2, 1e-9);
  EXPECT_TRUE(b["place_base_index"].IsNull());
  EXPECT_EQ(b["tasks"][1]["name"].as<std::string>(), "far \"x\"");
  EXPECT_FALSE(b["tasks"][1]["reached"].as<bool>());
  const YAML::Node sols = b["tasks"][0]["solutions"];
  ASSERT_EQ(sols.size(), r.bases[0].tasks[0].solution_count);
  for (std::size_t k = 0; k < sols.size(); ++k) {
    for (std::size_t i = 0; i < 3; ++i) {
      EXPECT_NEAR(
          sols[k][i].as<double>(),
          r.bases[0].tasks[0].solutions(static_cast<Eigen::Index>(i), static_cast<Eigen::Index>(k)),
          1e-9);
    }
  }
  EXPECT_EQ(j["joint_names"].size(), 3U);
  EXPECT_EQ(j["tasks"].size(), 2U);

  const std::string table = pipeline::placement_table(report);
  EXPECT_THAT(table, HasSubstr("[x] near"));
  EXPECT_THAT(table, HasSubstr("[ ] far"));
  EXPECT_THAT(table, HasSubstr("1/2"));
}

}  // namespace
}  // namespace reuleaux
