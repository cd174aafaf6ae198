// SPDX-License-Identifier: BSD-3-Clause
#include "reuleaux/core/error.hpp"
#include "reuleaux/robot/self_collision.hpp"

#include "support/collision_support.hpp"
#include "support/test_support.hpp"
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <numbers>
#include <random>
#include <thread>

namespace reuleaux {
namespace {

using test::joints;

bool has_pair(const std::vector<LinkIndexPair>& pairs, const RobotModel& model,
              const std::string& a, const std::string& b) {
  const std::size_t ia = model.link_index(a);
  const std::size_t ib = model.link_index(b);
  const LinkIndexPair p{std::min(ia, ib), std::max(ia, ib)};
  return std::find(pairs.begin(), pairs.end(), p) != pairs.end();
}

TEST(SelfCollision, Ur5HomeAndUpAreFreeFoldedElbowCollides) {
  REULEAUX_REQUIRE_SHARED_ROBOTS();
  const auto r = test::load_collision_robot("ur5", "base_link", "tool0");
  const SelfCollisionChecker checker(r->collision, r->chain, r->acm);
  const auto ws = checker.make_workspace();
  EXPECT_TRUE(checker.is_valid(joints({0, 0, 0, 0, 0, 0}), *ws));              // SRDF "home"
  EXPECT_TRUE(checker.is_valid(joints({0, -1.5707, 0, -1.5707, 0, 0}), *ws));  // SRDF "up"
  // Elbow folded by 3 rad: the forearm swings back through the shoulder and the base.
  const JointVector folded = joints({0, 0, 3.0, 0, 0, 0});
  EXPECT_FALSE(checker.is_valid(folded, *ws));
  const auto pairs = checker.colliding_pairs(folded, *ws);
  EXPECT_TRUE(has_pair(pairs, r->model, "base_link_inertia", "forearm_link"));
  EXPECT_TRUE(has_pair(pairs, r->model, "shoulder_link", "forearm_link"));
  // The folded pose stays in collision under small perturbations (not a grazing contact).
  std::mt19937_64 rng(3);
  std::uniform_real_distribution<double> jitter(-0.02, 0.02);
  for (int k = 0; k < 20; ++k) {
    JointVector q = folded;
    for (Eigen::Index i = 0; i < q.size(); ++i) {
      q[i] += jitter(rng);
    }
    EXPECT_FALSE(checker.is_valid(q, *ws)) << q.transpose();
  }
}

TEST(SelfCollision, PandaLink7FoldedIntoBaseCollidesReadyIsFree) {
  REULEAUX_REQUIRE_SHARED_ROBOTS();
  const auto r = test::load_collision_robot("panda", "panda_link0", "panda_link8");
  const SelfCollisionChecker checker(r->collision, r->chain, r->acm);
  const auto ws = checker.make_workspace();
  EXPECT_TRUE(checker.is_valid(joints({0, -0.785398, 0, -2.356194, 0, 1.570796, 0.785398}), *ws));
  EXPECT_TRUE(checker.is_valid(joints({0, 0, 0, -0.1, 0, 3.141593, 0.785398}), *ws));
  // Shoulder forward, elbow fully bent, wrist folded: the wrist comes down onto the base.
  const JointVector folded = joints({0, 1.7, 0, -3.0, 0, 3.7, 0});
  EXPECT_FALSE(checker.is_valid(folded, *ws));
  const auto pairs = checker.colliding_pairs(folded, *ws);
  EXPECT_TRUE(has_pair(pairs, r->model, "panda_link0_sc", "panda_link7_sc"));
  // The SRDF checks only the capsule (_sc) links against each other.
  for (const auto& [a, b] : checker.tested_pairs()) {
    EXPECT_TRUE(r->model.links()[a].name.ends_with("_sc")) << r->model.links()[a].name;
    EXPECT_TRUE(r->model.links()[b].name.ends_with("_sc")) << r->model.links()[b].name;
  }
}

TEST(SelfCollision, SrdfDisabledPairIsNotReported) {
  REULEAUX_REQUIRE_SHARED_ROBOTS();
  const auto r = test::load_collision_robot("ur5", "base_link", "tool0");
  // Only the SRDF, no adjacency: upper arm and forearm are disabled by the SRDF alone.
  AllowedCollisionMatrix srdf_only{r->model.links().size(), {}};
  apply_srdf(srdf_only, r->srdf, r->model);
  const AllowedCollisionMatrix nothing{r->model.links().size(), {}};
  const SelfCollisionOptions exact{};
  const SelfCollisionChecker all_pairs(r->collision, r->chain, nothing, exact);
  const SelfCollisionChecker with_srdf(r->collision, r->chain, srdf_only, exact);
  const auto ws_all = all_pairs.make_workspace();
  const auto ws_srdf = with_srdf.make_workspace();
  const JointVector folded = joints({0, 0, 3.0, 0, 0, 0});
  // Without a matrix the folded forearm lies on the upper arm; with the SRDF that pair is off.
  EXPECT_TRUE(has_pair(all_pairs.colliding_pairs(folded, *ws_all), r->model, "upper_arm_link",
                       "forearm_link"));
  EXPECT_FALSE(has_pair(with_srdf.colliding_pairs(folded, *ws_srdf), r->model, "upper_arm_link",
                        "forearm_link"));
  for (const LinkPair& p : r->srdf.disabled_collisions) {
    EXPECT_FALSE(has_pair(with_srdf.tested_pairs(), r->model, p.link1, p.link2))
        << p.link1 << " / " << p.link2;
  }
  // Adjacent links that touch at the home pose do not make it invalid with the SRDF.
  EXPECT_TRUE(with_srdf.is_valid(joints({0, 0, 0, 0, 0, 0}), *ws_srdf));
}

TEST(SelfCollision, FastPathAgreesWithPlainCheckAndPiecesAreConservative) {
  REULEAUX_REQUIRE_SHARED_ROBOTS();
  for (const auto& [folder, base, tip] : {std::tuple{"ur5", "base_link", "tool0"},
                                          std::tuple{"fetch", "torso_lift_link", "gripper_link"}}) {
    const auto r = test::load_collision_robot(folder, base, tip);
    const SelfCollisionChecker fast(r->collision, r->chain, r->acm);
    const SelfCollisionChecker plain(r->collision, r->chain, r->acm,
                                     {.use_bounding_volumes = false, .skip_rigid_pairs = false});
    const SelfCollisionChecker pieces(r->collision, r->chain, r->acm,
                                      {.mesh_test = MeshTest::ConvexPieces});
    const auto ws_fast = fast.make_workspace();
    const auto ws_plain = plain.make_workspace();
    const auto ws_pieces = pieces.make_workspace();
    std::mt19937_64 rng(17);
    int colliding = 0;
    const int n = test::scaled(300);
    for (int k = 0; k < n; ++k) {
      const JointVector q = test::random_configuration(r->chain, rng);
      const bool c = fast.in_collision(q, *ws_fast);
      colliding += c ? 1 : 0;
      EXPECT_EQ(c, plain.in_collision(q, *ws_plain)) << folder << " q = " << q.transpose();
      if (c) {
        EXPECT_TRUE(pieces.in_collision(q, *ws_pieces)) << folder << " q = " << q.transpose();
      }
    }
    // Random configurations of these arms collide often enough for the comparison to bite.
    EXPECT_GT(colliding, n / 20) << folder;
  }
}

TEST(SelfCollision, RigidPairsOfAMobileBaseAreSkipped) {
  REULEAUX_REQUIRE_SHARED_ROBOTS();
  const auto r = test::load_collision_robot("fetch", "torso_lift_link", "gripper_link");
  // Adjacent links only: the SRDF disables the rigid pairs already.
  const AllowedCollisionMatrix adjacent = adjacent_links_matrix(r->model);
  const SelfCollisionChecker checker(r->collision, r->chain, adjacent);
  const SelfCollisionChecker every(r->collision, r->chain, adjacent, {.skip_rigid_pairs = false});
  const auto& anchors = r->chain.link_anchors();
  for (const auto& [a, b] : checker.tested_pairs()) {
    EXPECT_NE(anchors[a].anchor, anchors[b].anchor)
        << r->model.links()[a].name << " / " << r->model.links()[b].name;
  }
  EXPECT_GT(every.tested_pairs().size(), checker.tested_pairs().size());
  // The base and the head do not move with the arm: never tested against each other.
  EXPECT_FALSE(has_pair(checker.tested_pairs(), r->model, "base_link", "head_pan_link"));
  EXPECT_TRUE(has_pair(checker.tested_pairs(), r->model, "base_link", "gripper_link"));
}

TEST(SelfCollision, WorkspacesMakeItThreadSafe) {
  REULEAUX_REQUIRE_SHARED_ROBOTS();
  const auto r = test::load_collision_robot("ur5", "base_link", "tool0");
  const SelfCollisionChecker checker(r->collision, r->chain, r->acm);
  std::mt19937_64 rng(5);
  std::vector<JointVector> qs;
  for (int k = 0; k < test::scaled(400); ++k) {
    qs.push_back(test::random_configuration(r->chain, rng));
  }
  std::vector<char> serial(qs.size());
  {
    const auto ws = checker.make_workspace();
    for (std::size_t k = 0; k < qs.size(); ++k) {
      serial[k] = checker.is_valid(qs[k], *ws) ? 1 : 0;
    }
  }
  std::vector<char> parallel(qs.size());
  std::vector<std::thread> threads;
  for (std::size_t t = 0; t < 2; ++t) {
    threads.emplace_back([&, t] {
      const auto ws = checker.make_workspace();
      for (std::size_t k = t; k < qs.size(); k += 2) {
        parallel[k] = checker.is_valid(qs[k], *ws) ? 1 : 0;
      }
    });
  }
  for (auto& th : threads) {
    th.join();
  }
  EXPECT_EQ(serial, parallel);
}

TEST(SelfCollision, MatrixOfAnotherRobotIsRejected) {
  REULEAUX_REQUIRE_SHARED_ROBOTS();
  const auto r = test::load_collision_robot("ur5", "base_link", "tool0");
  const AllowedCollisionMatrix wrong{3, {}};
  EXPECT_THAT([&] { SelfCollisionChecker c(r->collision, r->chain, wrong); },
              ::testing::ThrowsMessage<Error>(::testing::HasSubstr("3 links, this one has 11")));
}

TEST(SelfCollision, ExactCheckFindsAPartBuriedInsideAnother) {
  // A 5 cm box on a slide through a 30 cm box: at the centre their surfaces do not meet, so a
  // triangle test alone calls it free; the solids overlap, and the exact check reports it.
  const RobotModel model = io::load_urdf(test::test_data("nested_boxes.urdf")).model;
  const KinematicChain chain(model, {"base_link", "inner", Pose::Identity(), {}});
  const CollisionModel collision(model, io::load_collision_meshes(model));
  AllowedCollisionMatrix acm;
  acm.link_count = model.links().size();
  const SelfCollisionChecker exact(collision, chain, acm);
  const SelfCollisionChecker triangles(collision, chain, acm,
                                       {.use_bounding_volumes = false, .skip_rigid_pairs = false});
  const auto ws_exact = exact.make_workspace();
  const auto ws_triangles = triangles.make_workspace();
  for (const double turn : {0.0, std::numbers::pi / 2, -std::numbers::pi / 2}) {
    const JointVector buried = joints({turn, 0.05});
    EXPECT_TRUE(exact.in_collision(buried, *ws_exact));
    EXPECT_FALSE(triangles.in_collision(buried, *ws_triangles));
    const JointVector across = joints({turn, 0.15});  // straddles the large box's face
    EXPECT_TRUE(exact.in_collision(across, *ws_exact));
    EXPECT_TRUE(triangles.in_collision(across, *ws_triangles));
    const JointVector apart = joints({turn, 0.2});  // 2.5 cm clear of it
    EXPECT_FALSE(exact.in_collision(apart, *ws_exact));
    EXPECT_FALSE(triangles.in_collision(apart, *ws_triangles));
  }
}

}  // namespace
}  // namespace reuleaux
