// SPDX-License-Identifier: BSD-3-Clause
#include "reuleaux/robot/collision_analysis.hpp"
#include "reuleaux/robot/self_collision.hpp"

#include "support/collision_support.hpp"
#include "support/shared_work.hpp"
#include "support/test_support.hpp"
#include <gtest/gtest.h>

#include <random>

namespace reuleaux {
namespace {

TEST(CollisionAnalysis, Ur5DisablesAdjacentAndNeverCollidingPairs) {
  REULEAUX_REQUIRE_SHARED_ROBOTS();
  const auto r = test::load_collision_robot("ur5", "base_link", "tool0");
  const std::size_t n = r->model.links().size();
  CollisionAnalysisOptions options;
  options.samples = static_cast<std::size_t>(test::scaled(2000));
  options.always_samples = options.samples / 2;
  options.seed = 11;
  options.threads = 2;
  const CollisionAnalysisResult result =
      analyse_self_collisions(r->model, r->collision, {n, {}}, options);

  // Agrees with the SRDF on every pair it calls adjacent.
  for (const LinkPair& p : r->srdf.disabled_collisions) {
    if (p.reason == "Adjacent") {
      const AcmEntry* e =
          find_entry(result.acm, r->model.link_index(p.link1), r->model.link_index(p.link2));
      ASSERT_NE(e, nullptr) << p.link1 << " / " << p.link2;
      EXPECT_EQ(e->reason, "Adjacent");
    }
  }
  EXPECT_EQ(result.adjacent, 6U);
  EXPECT_GT(result.never, 0U);
  EXPECT_GT(result.checked, 0U);

  // "Never" pairs do not collide in fresh random configurations either (independent seed,
  // every non-adjacent pair tested on the exact meshes).
  const SelfCollisionChecker all(r->collision, r->chain, adjacent_links_matrix(r->model));
  const auto ws = all.make_workspace();
  std::mt19937_64 rng(99);
  int colliding = 0;
  for (int k = 0; k < test::scaled(500); ++k) {
    const JointVector q = test::random_configuration(r->chain, rng);
    const auto pairs = all.colliding_pairs(q, *ws);
    colliding += pairs.empty() ? 0 : 1;
    for (const auto& [a, b] : pairs) {
      const AcmEntry* e = find_entry(result.acm, a, b);
      EXPECT_TRUE(e == nullptr || e->reason != "Never")
          << r->model.links()[a].name << " / " << r->model.links()[b].name;
    }
  }
  EXPECT_GT(colliding, 0);
}

TEST(CollisionAnalysis, ResultDoesNotDependOnThreadsAndKeepsTheStartMatrix) {
  REULEAUX_REQUIRE_SHARED_ROBOTS();
  const auto r = test::load_collision_robot("ur5", "base_link", "tool0");
  CollisionAnalysisOptions options;
  options.samples = static_cast<std::size_t>(test::scaled(400));
  options.always_samples = options.samples;
  options.mesh_test = MeshTest::ConvexPieces;
  options.threads = 1;
  const auto one = analyse_self_collisions(r->model, r->collision, r->acm, options);
  options.threads = 3;
  const auto three = analyse_self_collisions(r->model, r->collision, r->acm, options);
  ASSERT_EQ(one.acm.disabled.size(), three.acm.disabled.size());
  for (std::size_t i = 0; i < one.acm.disabled.size(); ++i) {
    EXPECT_EQ(one.acm.disabled[i].link1, three.acm.disabled[i].link1);
    EXPECT_EQ(one.acm.disabled[i].link2, three.acm.disabled[i].link2);
    EXPECT_EQ(one.acm.disabled[i].reason, three.acm.disabled[i].reason);
  }
  for (const AcmEntry& e : r->acm.disabled) {
    const AcmEntry* kept = find_entry(one.acm, e.link1, e.link2);
    ASSERT_NE(kept, nullptr);
    EXPECT_EQ(kept->reason, e.reason);
  }
  EXPECT_EQ(one.adjacent, 0U);  // the SRDF already disabled them
}

TEST(CollisionAnalysis, SharedByThreeProcessesGivesTheOneProcessMatrix) {
  REULEAUX_REQUIRE_SHARED_ROBOTS();
  const auto r = test::load_collision_robot("ur5", "base_link", "tool0");
  CollisionAnalysisOptions options;
  options.samples = static_cast<std::size_t>(test::scaled(600));
  options.always_samples = options.samples / 3;
  // Low enough that some pairs count as always colliding, so both kinds of chunk results travel.
  options.always_fraction = 0.02;
  options.mesh_test = MeshTest::ConvexPieces;
  options.threads = 1;
  const AllowedCollisionMatrix start{r->model.links().size(), {}};
  const auto alone = analyse_self_collisions(r->model, r->collision, start, options);
  ASSERT_GT(alone.always, 0U);
  ASSERT_GT(alone.never, 0U);
  ASSERT_GT(alone.checked, 0U);
  options.threads = 2;
  const auto shared = test::run_shared(3, [&](pipeline::WorkDistributor& distributor) {
    CollisionAnalysisOptions mine = options;
    mine.distributor = &distributor;
    return analyse_self_collisions(r->model, r->collision, start, mine);
  });
  const CollisionAnalysisResult& root = *shared.results[0];
  ASSERT_EQ(root.acm.disabled.size(), alone.acm.disabled.size());
  for (std::size_t i = 0; i < alone.acm.disabled.size(); ++i) {
    EXPECT_EQ(root.acm.disabled[i].link1, alone.acm.disabled[i].link1);
    EXPECT_EQ(root.acm.disabled[i].link2, alone.acm.disabled[i].link2);
    EXPECT_EQ(root.acm.disabled[i].reason, alone.acm.disabled[i].reason);
  }
  EXPECT_EQ(root.always, alone.always);
  EXPECT_EQ(root.never, alone.never);
  EXPECT_EQ(root.checked, alone.checked);
  EXPECT_GT(shared.chunks_taken[1], 0U);
  EXPECT_GT(shared.chunks_taken[2], 0U);
}

}  // namespace
}  // namespace reuleaux
