// SPDX-License-Identifier: BSD-3-Clause
// The ranking-only evaluation a placement search uses (BaseEvaluationOptions::count_solutions
// off) against the full evaluation: on bases where self-collision rejects solutions it must
// give the same reached tasks, task qualities and score, and so the same ranking.

#include "reuleaux/analysis/base_evaluation.hpp"
#include "reuleaux/analysis/base_placement.hpp"
#include "reuleaux/pipeline/arm.hpp"
#include "reuleaux/pipeline/placement.hpp"

#include "support/test_support.hpp"
#include <gtest/gtest.h>

#include <numbers>
#include <random>

namespace reuleaux {
namespace {

Pose random_base(std::mt19937_64& rng) {
  std::uniform_real_distribution<double> u(-0.6, 0.6);
  std::normal_distribution<double> n(0.0, 1.0);
  Pose T = Pose::Identity();
  T.linear() = Eigen::Quaterniond(n(rng), n(rng), n(rng), n(rng)).normalized().toRotationMatrix();
  T.translation() = Vector3(u(rng), u(rng), 0.3 + u(rng));
  return T;
}

TEST(BaseRanking, RankingOnlyEvaluationGivesTheFullEvaluationsReachAndScore) {
  if (test::test_scale() < 1.0) {
    GTEST_SKIP() << "needs a few hundred random bases to meet tasks whose best solution "
                    "collides: runs when REULEAUX_TEST_SCALE >= 1 (the Release suite)";
  }
  pipeline::RobotRequest r;
  r.urdf = test::bundled("robots/ur5_like/ur5_like.urdf");
  r.tip_link = "tool0";
  const auto arm = pipeline::make_arm(r, pipeline::ArmOptions{});
  ASSERT_NE(arm->self_collision(), nullptr);
  std::vector<Pose> tasks;
  for (const Vector3& p : {Vector3(0.3, 0.1, 0.4), Vector3(0.2, -0.3, 0.2), Vector3(0.0, 0.4, 0.6),
                           Vector3(-0.3, 0.0, 0.1)}) {
    Pose T = Pose::Identity();
    T.linear() = Eigen::AngleAxisd(std::numbers::pi, Vector3::UnitX()).toRotationMatrix();
    T.translation() = p;
    tasks.push_back(T);
  }
  const pipeline::PlacementSetup setup(arm, tasks, {}, PlacementMethod::Pca);
  const PlacementProblem& problem = setup.problem();
  PlacementProblem unchecked = problem;  // the same without the self-collision check
  unchecked.validators.clear();
  EvaluationWorkspace ws(problem);
  EvaluationWorkspace ws_unchecked(unchecked);

  std::mt19937_64 rng(11);
  std::size_t reached = 0;
  std::size_t collisions_changed_best = 0;  // tasks whose best unchecked solution collides
  for (const std::vector<ScoreTerm>& terms :
       {std::vector<ScoreTerm>{}, std::vector<ScoreTerm>{{SolutionMetric::Manipulability, 1.0}},
        std::vector<ScoreTerm>{{SolutionMetric::JointLimitDistance, 1.0},
                               {SolutionMetric::Manipulability, 0.5}}}) {
    BaseEvaluationOptions full;
    full.quality.terms = terms;
    BaseEvaluationOptions ranking = full;
    ranking.count_solutions = false;
    for (int i = 0; i < 120; ++i) {
      const Pose T = random_base(rng);
      const BaseEvaluation a = evaluate_base(problem, T, full, ws);
      const BaseEvaluation b = evaluate_base(problem, T, ranking, ws);
      const BaseEvaluation free = evaluate_base(unchecked, T, full, ws_unchecked);
      ASSERT_EQ(a.reached, b.reached) << "base " << i;
      ASSERT_EQ(a.score, b.score) << "base " << i;
      for (std::size_t t = 0; t < tasks.size(); ++t) {
        ASSERT_EQ(a.tasks[t].reached, b.tasks[t].reached) << "base " << i << " task " << t;
        ASSERT_EQ(a.tasks[t].quality, b.tasks[t].quality) << "base " << i << " task " << t;
        EXPECT_LE(b.tasks[t].solution_count, a.tasks[t].solution_count);
        EXPECT_EQ(b.tasks[t].branch_count, b.tasks[t].reached ? 1U : 0U);
        collisions_changed_best +=
            a.tasks[t].reached && free.tasks[t].quality > a.tasks[t].quality ? 1U : 0U;
      }
      reached += a.reached;
      // The search's ranking is the full one's.
      const BaseEvaluation c = evaluate_base(problem, random_base(rng), full, ws);
      const BaseEvaluation d = evaluate_base(problem, c.T_world_base, ranking, ws);
      EXPECT_EQ(better_base(a, c, full.kind), better_base(b, d, full.kind));
      EXPECT_EQ(better_base(c, a, full.kind), better_base(d, b, full.kind));
    }
  }
  // The sample exercises both paths: reachable tasks, and tasks whose best solution collides.
  EXPECT_GT(reached, 50U);
  EXPECT_GT(collisions_changed_best, 5U);
}

TEST(BaseRanking, IkSolutionScoresStillCountEveryBranch) {
  pipeline::RobotRequest r;
  r.urdf = test::bundled("robots/ur5_like/ur5_like.urdf");
  r.tip_link = "tool0";
  const auto arm = pipeline::make_arm(r, pipeline::ArmOptions{});
  Pose task = Pose::Identity();
  task.linear() = Eigen::AngleAxisd(std::numbers::pi, Vector3::UnitX()).toRotationMatrix();
  task.translation() = Vector3(0.4, 0.1, 0.3);
  const pipeline::PlacementSetup setup(arm, {task}, {}, PlacementMethod::IkSolution);
  EvaluationWorkspace ws(setup.problem());
  BaseEvaluationOptions full;
  full.kind = TaskScoreKind::IkSolutions;
  BaseEvaluationOptions ranking = full;
  ranking.count_solutions = false;
  const BaseEvaluation a = evaluate_base(setup.problem(), Pose::Identity(), full, ws);
  const BaseEvaluation b = evaluate_base(setup.problem(), Pose::Identity(), ranking, ws);
  ASSERT_TRUE(a.tasks[0].reached);
  EXPECT_GT(a.tasks[0].branch_count, 1U);
  EXPECT_EQ(b.tasks[0].branch_count, a.tasks[0].branch_count);
  EXPECT_EQ(b.score, a.score);
}

}  // namespace
}  // namespace reuleaux
