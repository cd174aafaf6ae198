// SPDX-License-Identifier: BSD-3-Clause
// Quality of the placement methods against an exhaustive search over a grid of base poses:
// the best base found must reach as many tasks as the best grid base, with at least 95 % of its
// score. Planar 3R arms run always; UR5 (floating base) and the bundled mobile manipulator
// (vertical method) run when an IK solver for them is part of the build. Sizes scale with
// REULEAUX_TEST_SCALE (REULEAUX_TEST_SCALE=10 runs 20 real-robot task sets each).

#include "reuleaux/analysis/base_placement.hpp"
#include "reuleaux/core/error.hpp"
#include "reuleaux/io/urdf_loader.hpp"
#include "reuleaux/robot/ik_factory.hpp"

#include "analysis/placement_fixtures.hpp"
#include "support/planar.hpp"
#include "support/test_support.hpp"
#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <iostream>
#include <numbers>
#include <random>

namespace reuleaux {
namespace {

constexpr double kPi = std::numbers::pi;

struct Grid {
  Vector3 lower = Vector3::Zero();
  Vector3 upper = Vector3::Zero();
  double step_m = 0.05;
  std::size_t yaws = 24;
  bool floor = false;  // z fixed at lower.z()
};

// The best upright base on the grid, by the same ranking the methods use.
BaseEvaluation brute_force(const PlacementProblem& problem, const Grid& g,
                           const BaseEvaluationOptions& eval) {
  EvaluationWorkspace ws(problem);
  BaseEvaluation best;
  bool any = false;
  const auto n = [&](int a) {
    return g.floor && a == 2
               ? 1
               : static_cast<int>(std::floor((g.upper[a] - g.lower[a]) / g.step_m)) + 1;
  };
  for (int i = 0; i < n(0); ++i) {
    for (int j = 0; j < n(1); ++j) {
      for (int k = 0; k < n(2); ++k) {
        for (std::size_t y = 0; y < g.yaws; ++y) {
          const Pose T = upright_pose(
              g.lower.x() + i * g.step_m, g.lower.y() + j * g.step_m, g.lower.z() + k * g.step_m,
              -kPi + 2.0 * kPi * static_cast<double>(y) / static_cast<double>(g.yaws));
          BaseEvaluation e = evaluate_base(problem, T, eval, ws);
          if (!any || better_base(e, best, eval.kind)) {
            best = std::move(e);
            any = true;
          }
        }
      }
    }
  }
  return best;
}

struct Tally {
  std::size_t sets = 0;
  std::size_t reach_ok = 0;
  std::size_t equal_reach = 0;
  double min_ratio = 1e9;
  double sum_ratio = 0.0;

  void add(const BaseEvaluation& ours, const BaseEvaluation& grid) {
    ++sets;
    EXPECT_GE(ours.reached, grid.reached);
    reach_ok += ours.reached >= grid.reached ? 1U : 0U;
    if (ours.reached == grid.reached) {
      ++equal_reach;
      const double ratio = grid.score > 0.0 ? ours.score / grid.score : 1.0;
      EXPECT_GE(ratio, 0.95) << "ours " << ours.score << " vs grid " << grid.score;
      min_ratio = std::min(min_ratio, ratio);
      sum_ratio += ratio;
    }
  }
  void print(const std::string& what) const {
    std::cout << "[quality] " << what << ": " << sets << " task sets, ours reaches as many tasks "
              << "as the grid's best in " << reach_ok
              << ", score ratio ours/grid (equal reach) min " << min_ratio << ", mean "
              << (equal_reach > 0 ? sum_ratio / static_cast<double>(equal_reach) : 0.0) << '\n';
  }
};

Grid around(const std::vector<Pose>& tasks, double margin, double step, std::size_t yaws) {
  Grid g;
  g.lower = tasks.front().translation();
  g.upper = g.lower;
  for (const Pose& t : tasks) {
    g.lower = g.lower.cwiseMin(t.translation());
    g.upper = g.upper.cwiseMax(t.translation());
  }
  g.lower.array() -= margin;
  g.upper.array() += margin;
  g.step_m = step;
  g.yaws = yaws;
  return g;
}

TEST(BasePlacementQuality, PlanarArmMatchesAnExhaustiveGridSearch) {
  const std::array<double, 3> l{0.5, 0.4, 0.1};
  const RobotModel model =
      test::planar_arm_limited({l[0], l[1], l[2]}, {-kPi / 2, -2.5, -2.0}, {kPi / 2, 2.5, 2.0});
  const KinematicChain chain(model, ChainOptions{"base_link", "tip", Pose::Identity(), {}});
  const test::Planar3RIk ik(chain, l);
  const ReachabilityMap irm = test::fk_sampled_irm(
      chain, static_cast<std::size_t>(std::max(5000, test::scaled(20000))), 0.05, 99);
  BaseEvaluationOptions eval;
  eval.quality.terms = {{SolutionMetric::JointLimitDistance, 1.0}};
  Tally pca;
  Tally grasp;
  const int sets = test::scaled(20);
  for (int s = 0; s < sets; ++s) {
    std::mt19937_64 rng(static_cast<std::uint64_t>(1000 + s));
    std::uniform_real_distribution<double> pos(0.0, 0.8);
    std::uniform_real_distribution<double> yaw(-kPi, kPi);
    PlacementProblem problem;
    problem.chain = &chain;
    problem.ik = &ik;
    for (int t = 0; t < 3; ++t) {
      problem.T_world_tasks.push_back(upright_pose(pos(rng), pos(rng), 0.0, yaw(rng)));
    }
    Grid g = around(problem.T_world_tasks, 0.95, 0.05, 24);
    g.floor = true;
    g.lower.z() = 0.0;
    const BaseEvaluation grid = brute_force(problem, g, eval);
    PlacementOptions opt;
    opt.evaluation = eval;
    opt.n_bases = 3;
    opt.method = PlacementMethod::Pca;
    pca.add(place_base(problem, irm, opt).bases.front(), grid);
    opt.method = PlacementMethod::GraspReachability;
    grasp.add(place_base(problem, irm, opt).bases.front(), grid);
  }
  pca.print("planar 3R, pca");
  grasp.print("planar 3R, grasp-reachability");
}

// The real solver for a chain, or nullptr when this build has none for it.
std::unique_ptr<IkSolver> solver_or_null(const KinematicChain& chain) {
  try {
    return make_ik_solver(chain, "auto");
  } catch (const Error& e) {
    if (std::string(e.what()).find("not part of this build") != std::string::npos) {
      return nullptr;
    }
    throw;
  }
}

Pose random_task(std::mt19937_64& rng, const Vector3& centre, double half) {
  std::uniform_real_distribution<double> u(-half, half);
  std::normal_distribution<double> n(0.0, 1.0);
  Pose T = Pose::Identity();
  T.translation() = centre + Vector3(u(rng), u(rng), u(rng));
  T.linear() = Eigen::Quaterniond(n(rng), n(rng), n(rng), n(rng)).normalized().toRotationMatrix();
  return T;
}

/// Task sets for the real-robot comparisons: they take about a minute per set, so they run only
/// when REULEAUX_PLACEMENT_QUALITY gives the number of sets (20 for the figures in BENCHMARKS.md).
int quality_sets() {
  const char* env = std::getenv("REULEAUX_PLACEMENT_QUALITY");
  return env ? std::atoi(env) : 0;
}

/// The real-robot comparisons score each reached task by the manipulability of its best
/// solution, so that the score ratio measures more than the reach count.
BaseEvaluationOptions manipulability() {
  BaseEvaluationOptions eval;
  eval.quality.terms = {{SolutionMetric::Manipulability, 1.0}};
  return eval;
}

#define REULEAUX_REQUIRE_QUALITY_RUN()                                                      \
  do {                                                                                      \
    if (quality_sets() <= 0) {                                                              \
      GTEST_SKIP() << "exhaustive grid comparison takes minutes per task set: run it with " \
                      "REULEAUX_PLACEMENT_QUALITY=20 (see BENCHMARKS.md)";                  \
    }                                                                                       \
  } while (false)

TEST(BasePlacementQuality, Ur5FloatingBaseMatchesAnExhaustiveGridSearch) {
  REULEAUX_REQUIRE_QUALITY_RUN();
  REULEAUX_REQUIRE_SHARED_ROBOTS();
  const auto loaded = io::load_urdf(test::shared_robot("ur5/ur5.urdf"));
  const KinematicChain chain(loaded.model,
                             ChainOptions{"base_link", "tool0", Pose::Identity(), {}});
  const std::unique_ptr<IkSolver> ik = solver_or_null(chain);
  if (!ik) {
    GTEST_SKIP() << "no IK solver for the UR5 in this build";
  }
  const ReachabilityMap irm = test::fk_sampled_irm(chain, 100000, 0.08, 5);
  Tally tally;
  for (int s = 0; s < quality_sets(); ++s) {
    SCOPED_TRACE("task set " + std::to_string(s));
    std::mt19937_64 rng(static_cast<std::uint64_t>(2000 + s));
    PlacementProblem problem;
    problem.chain = &chain;
    problem.ik = ik.get();
    for (int t = 0; t < 4; ++t) {
      problem.T_world_tasks.push_back(random_task(rng, Vector3(0.0, 0.0, 0.5), 0.3));
    }
    const BaseEvaluation grid =
        brute_force(problem, around(problem.T_world_tasks, 0.9, 0.05, 24), manipulability());
    PlacementOptions opt;
    opt.evaluation = manipulability();
    opt.method = PlacementMethod::GraspReachability;
    tally.add(place_base(problem, irm, opt).bases.front(), grid);
  }
  tally.print("UR5, grasp-reachability");
}

// The vertical method on a ground robot against every floor pose of a 5 cm x 10 degree grid
// around the tasks. `chain` is the arm; T_base_chainbase places its base on the robot's floor
// frame (eq. 5).
void compare_on_the_floor(const KinematicChain& chain, const Pose& T_base_chainbase,
                          const Vector3& task_centre, std::uint64_t seed,
                          const std::string& label) {
  const std::unique_ptr<IkSolver> ik = solver_or_null(chain);
  if (!ik) {
    GTEST_SKIP() << "no IK solver for " << label << " in this build";
  }
  const ReachabilityMap irm = test::fk_sampled_irm(chain, 100000, 0.08, 6);
  Tally tally;
  for (int s = 0; s < quality_sets(); ++s) {
    SCOPED_TRACE("task set " + std::to_string(s));
    std::mt19937_64 rng(seed + static_cast<std::uint64_t>(s));
    PlacementProblem problem;
    problem.chain = &chain;
    problem.ik = ik.get();
    problem.T_base_chainbase = T_base_chainbase;
    for (int t = 0; t < 4; ++t) {
      problem.T_world_tasks.push_back(random_task(rng, task_centre, 0.3));
    }
    Grid g = around(problem.T_world_tasks, 1.3, 0.05, 36);
    g.floor = true;
    g.lower.z() = 0.0;
    const BaseEvaluation grid = brute_force(problem, g, manipulability());
    PlacementOptions opt;
    opt.evaluation = manipulability();
    opt.method = PlacementMethod::Vertical;
    tally.add(place_base(problem, irm, opt).bases.front(), grid);
  }
  tally.print(label + ", vertical");
}

TEST(BasePlacementQuality, MobileManipulatorOnTheFloorMatchesAnExhaustiveGridSearch) {
  REULEAUX_REQUIRE_QUALITY_RUN();
  // The bundled robot's root link is its floor frame; the arm chain starts at the arm's base.
  const auto loaded =
      io::load_urdf(test::bundled("robots/mobile_manipulator/mobile_manipulator.urdf"));
  const KinematicChain chain(loaded.model,
                             ChainOptions{"arm_base_link", "arm_tool0", Pose::Identity(), {}});
  compare_on_the_floor(chain, chain.T_root_base(), Vector3(2.0, 1.0, 0.9), 3000,
                       "mobile manipulator");
}

TEST(BasePlacementQuality, HuskyUr5OnTheFloorMatchesAnExhaustiveGridSearch) {
  REULEAUX_REQUIRE_QUALITY_RUN();
  REULEAUX_REQUIRE_SHARED_ROBOTS();
  // A chain from the Husky's floor frame (base_footprint, 0.13 m below its root base_link) up
  // through the mount to the UR5's tool: the floor frame is the chain's own base.
  const auto loaded = io::load_urdf(test::shared_robot("husky_ur5/husky_ur5.urdf"));
  const KinematicChain chain(loaded.model,
                             ChainOptions{"base_footprint", "ur5_arm_tool0", Pose::Identity(), {}});
  compare_on_the_floor(chain, Pose::Identity(), Vector3(2.0, 1.0, 0.8), 4000, "Husky + UR5");
}

}  // namespace
}  // namespace reuleaux
