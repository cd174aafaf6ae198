// SPDX-License-Identifier: BSD-3-Clause
// The 4-D map end to end: the symmetry found in real robot descriptions, builds that do not
// depend on threads, answers compared with exact IK (the closed-form solvers, all solutions,
// limits and self-collision), the first joint's limits, and the file.

#include "reuleaux/core/error.hpp"
#include "reuleaux/core/map4d.hpp"
#include "reuleaux/io/map_file.hpp"
#include "reuleaux/pipeline/arm.hpp"
#include "reuleaux/pipeline/map4d.hpp"
#include "reuleaux/pipeline/map_query.hpp"
#include "reuleaux/pipeline/placement.hpp"
#include "reuleaux/pipeline/robot.hpp"
#include "reuleaux/robot/kinematics.hpp"
#include "reuleaux/robot/map4d_symmetry.hpp"

#include "support/test_support.hpp"
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <filesystem>
#include <numbers>
#include <random>
#include <string>
#include <variant>

namespace reuleaux {
namespace {

using ::testing::HasSubstr;

constexpr double kPi = std::numbers::pi;

std::shared_ptr<const pipeline::Arm> make(const std::filesystem::path& urdf,
                                          const std::string& base, const std::string& tip,
                                          bool self_collision,
                                          const std::filesystem::path& srdf = {}) {
  pipeline::RobotRequest r;
  r.urdf = urdf;
  r.srdf = srdf;
  r.base_link = base;
  r.tip_link = tip;
  pipeline::ArmOptions o;
  o.self_collision = self_collision;
  return pipeline::make_arm(r, o);
}

std::shared_ptr<const pipeline::Arm> ur5_like(bool self_collision) {
  return make(test::bundled("robots/ur5_like/ur5_like.urdf"), "base_link", "tool0", self_collision,
              test::bundled("robots/ur5_like/ur5_like.srdf"));
}

// `set` with the sub-cells that differ from one in it along one axis (of `count` sub-cells).
std::uint32_t with_neighbours_of(std::uint32_t set, std::uint32_t count) {
  std::uint32_t out = set;
  for (std::uint32_t s = 0; s < count; ++s) {
    if (((set >> s) & 1U) != 0) {
      for (std::uint32_t axis = 1; axis < count; axis <<= 1U) {
        out |= std::uint32_t{1} << (s ^ axis);
      }
    }
  }
  return out;
}

// Coarse cells, coarser still in the light (sanitizer) runs.
Map4dBuildOptions coarse() {
  Map4dBuildOptions o;
  const bool light = test::test_scale() < 1.0;
  o.position_step_m = light ? 0.14 : 0.1;
  o.tilt_step_rad = (light ? 15.0 : 10.0) * kPi / 180.0;
  o.configurations_per_cell = 6.0;
  o.threads = 2;
  return o;
}

TEST(Map4dSymmetry, FoundInRealRobotDescriptions) {
  REULEAUX_REQUIRE_SHARED_ROBOTS();
  const auto ur5 = make(test::shared_robot("ur5/ur5.urdf"), "base_link", "tool0", false);
  const Map4dSymmetry u = pipeline::arm_map4d_symmetry(*ur5);
  EXPECT_TRUE(u.free_roll);  // wrist_3 turns +-2 pi about the flange's z axis
  EXPECT_TRUE(u.joint1_full_turn());
  EXPECT_TRUE(u.tool_axis.isApprox(Vector3::UnitZ(), 1e-9)) << u.tool_axis.transpose();
  EXPECT_NEAR(u.axis_point.head<2>().norm(), 0.0, 1e-12);
  EXPECT_NEAR(u.axis_point.z(), 0.089159, 1e-9);

  const auto mh5 =
      make(test::shared_robot("motoman_mh5/motoman_mh5.urdf"), "base_link", "link_t", false);
  const Map4dSymmetry m = pipeline::arm_map4d_symmetry(*mh5);
  EXPECT_FALSE(m.joint1_full_turn());
  EXPECT_NEAR(m.joint1_upper, 170.0 * kPi / 180.0, 1e-3);

  const auto panda =
      make(test::shared_robot("panda/panda.urdf"), "panda_link0", "panda_link8", false);
  const Map4dSymmetry p = pipeline::arm_map4d_symmetry(*panda);
  EXPECT_FALSE(p.free_roll);  // panda_joint7 stops short of a full turn
  EXPECT_FALSE(p.joint1_full_turn());
  EXPECT_NEAR(p.roll_reference.dot(p.tool_axis), 0.0, 1e-12);

  // The chain from the shoulder starts with the shoulder lift, about y: no 4-D map.
  const auto shoulder = make(test::shared_robot("ur5/ur5.urdf"), "shoulder_link", "tool0", false);
  EXPECT_THAT([&] { (void)pipeline::arm_map4d_symmetry(*shoulder); },
              ::testing::ThrowsMessage<Error>(
                  AllOf(HasSubstr("shoulder_link -> tool0"), HasSubstr("shoulder_lift_joint"),
                        HasSubstr("not about its z axis"), HasSubstr("--type 6d"))));
}

// The turn the symmetry stands for, checked on the chain itself: turning the first joint turns
// the tool about the axis, so the canonical coordinates do not change.
TEST(Map4dSymmetry, FirstJointTurnsTheToolAboutTheAxis) {
  const auto arm = ur5_like(false);
  const Map4dSymmetry s = pipeline::arm_map4d_symmetry(*arm);
  std::mt19937_64 rng(3);
  KinematicsWorkspace fk(arm->chain());
  for (int i = 0; i < 200; ++i) {
    JointVector q = test::random_configuration(arm->chain(), rng);
    const Map4dCoordinates a = map4d_coordinates(s, forward_kinematics(arm->chain(), q, fk));
    q[0] += 0.7;
    const Map4dCoordinates b = map4d_coordinates(s, forward_kinematics(arm->chain(), q, fk));
    EXPECT_NEAR(a.x, b.x, 1e-9);
    EXPECT_NEAR(a.y, b.y, 1e-9);
    EXPECT_NEAR(a.z, b.z, 1e-9);
    EXPECT_NEAR(a.tilt, b.tilt, 1e-9);
    EXPECT_NEAR(std::remainder(b.azimuth - a.azimuth - s.axis_sign * 0.7, 2.0 * kPi), 0.0, 1e-9);
  }
}

TEST(Map4dBuild, SameCellsForAnyThreadCount) {
  const auto arm = ur5_like(true);
  Map4dBuildOptions o = coarse();
  o.configurations_per_cell = 2.0;
  o.threads = 1;
  const Map4dBuildResult one = pipeline::build_map4d(*arm, o);
  o.threads = 3;
  const Map4dBuildResult three = pipeline::build_map4d(*arm, o);
  ASSERT_TRUE(one.complete);
  ASSERT_TRUE(three.complete);
  EXPECT_EQ(one.map.grid, three.map.grid);
  EXPECT_EQ(one.map.cells, three.map.cells);
  EXPECT_EQ(one.map.split_cells, three.map.split_cells);
  EXPECT_EQ(one.map.split_bits, three.map.split_bits);
  EXPECT_EQ(one.map.fine_subcells, three.map.fine_subcells);
  EXPECT_EQ(one.map.fine_bits, three.map.fine_bits);
  EXPECT_GT(one.split, 0U);
  EXPECT_GT(one.fine, 0U);
  EXPECT_GT(reachable_cells(one.map), 0U);
  EXPECT_EQ(one.outside, 0U);
  // Another seed draws other configurations.
  o.seed = 2;
  EXPECT_NE(pipeline::build_map4d(*arm, o).map.cells, one.map.cells);
}

// Exact IK with self-collision decides; a coarse map must still agree on most poses of both
// sets, and recall almost every pose a random configuration reaches. Deciding the edge cells by
// IK (the default with a closed-form solver) must make the answers better, not worse.
TEST(Map4dBuild, AnswersAgreeWithExactIk) {
  const auto arm = ur5_like(true);
  MapEvaluationOptions e;
  e.samples = 4000;  // cheap next to the builds; fewer would blur the comparison
  e.fk_samples = e.samples;
  e.threads = 2;
  const Map4dBuildResult plain = pipeline::build_map4d(*arm, coarse(), {}, 0);
  Map4dBuildOptions unsplit = coarse();
  unsplit.split_edges = false;
  const Map4dBuildResult refined = pipeline::build_map4d(*arm, unsplit);
  Map4dBuildOptions once = coarse();
  once.split_contested = false;
  const Map4dBuildResult split = pipeline::build_map4d(*arm, once);
  const Map4dBuildResult fine = pipeline::build_map4d(*arm, coarse());
  ASSERT_TRUE(plain.complete);
  ASSERT_TRUE(refined.complete);
  ASSERT_TRUE(split.complete);
  ASSERT_TRUE(fine.complete);
  EXPECT_EQ(plain.refined, 0U);
  EXPECT_EQ(plain.split, 0U);
  EXPECT_GT(refined.refined, 0U);
  EXPECT_GT(refined.added, 0U);
  EXPECT_GT(refined.removed, 0U);
  EXPECT_EQ(refined.split, 0U);
  EXPECT_TRUE(refined.map.split_cells.empty());
  EXPECT_GT(split.split, 0U);
  EXPECT_EQ(split.fine, 0U);
  EXPECT_TRUE(split.map.fine_subcells.empty());
  EXPECT_GT(fine.fine, 0U);
  const EvaluationResult a = pipeline::evaluate_accuracy(*arm, plain.map, e);
  const EvaluationResult r = pipeline::evaluate_accuracy(*arm, refined.map, e);
  const EvaluationResult f = pipeline::evaluate_accuracy(*arm, split.map, e);
  // Splitting the edge cells answers the uniform set better again, and keeps the fk recall.
  EXPECT_GT(f.uniform.accuracy(), r.uniform.accuracy())
      << "FP " << f.uniform.false_positive << " FN " << f.uniform.false_negative << " against "
      << r.uniform.false_positive << " and " << r.uniform.false_negative;
  EXPECT_GE(f.forward_kinematics.recall(), r.forward_kinematics.recall() - 0.01);
  // Splitting the sub-cells the edge passes through once more: better again on the uniform set,
  // with the fk recall kept.
  const EvaluationResult g = pipeline::evaluate_accuracy(*arm, fine.map, e);
  EXPECT_GT(g.uniform.accuracy(), f.uniform.accuracy())
      << "FP " << g.uniform.false_positive << " FN " << g.uniform.false_negative << " against "
      << f.uniform.false_positive << " and " << f.uniform.false_negative;
  EXPECT_GE(g.forward_kinematics.recall(), f.forward_kinematics.recall() - 0.005);
  EXPECT_GT(r.uniform.true_positive, 0U);
  EXPECT_GT(r.uniform.true_negative, 0U);
  EXPECT_GE(r.uniform.accuracy(), 0.93)
      << "FP " << r.uniform.false_positive << " FN " << r.uniform.false_negative;
  EXPECT_GE(r.uniform.recall(), 0.93);
  EXPECT_GE(r.forward_kinematics.recall(), 0.95);
  EXPECT_GE(r.forward_kinematics.precision(), 0.90);
  EXPECT_GT(r.uniform.accuracy(), a.uniform.accuracy());
  EXPECT_GT(r.uniform.precision(), a.uniform.precision());
}

// A split cell's sub-cells, and the finer sub-cells of those split once more, are decided at
// their centres: where exact IK (limits, self-collision) reaches the centre, the map must say
// reachable there; where IK finds configurations that all collide, it must say unreachable.
TEST(Map4dBuild, SplitCellsFollowExactIkAtTheirSubCellCentres) {
  const auto arm = ur5_like(true);
  const Map4dBuildResult built = pipeline::build_map4d(*arm, coarse());
  ASSERT_TRUE(built.complete);
  const ReachabilityMap4d& map = built.map;
  ASSERT_GT(map.split_cells.size(), 50U);
  ASSERT_GT(map.fine_subcells.size(), 50U);
  const auto solver = arm->solver().make_workspace();
  IkResult all;
  all.expand_equivalents = false;
  std::size_t reached = 0;
  std::size_t colliding = 0;
  std::size_t fine_reached = 0;
  const auto check = [&](const Pose& T, const Map4dAnswer& answer, const std::string& where,
                         std::size_t& count) {
    const bool exact = pipeline::solve_exact(*arm, T).solutions > 0;
    arm->solver().solve(T, *solver, all);
    if (exact) {
      ++count;
      EXPECT_TRUE(answer.reachable) << where;
    } else if (all.count > 0) {
      ++colliding;
      EXPECT_FALSE(answer.reachable) << where;
    }
  };
  const std::uint32_t subcells = map4d_subcells_per_cell(map.grid);
  const std::size_t stride = std::max<std::size_t>(map.split_cells.size() / 300, 1);
  for (std::size_t i = 0; i < map.split_cells.size(); i += stride) {
    const std::uint64_t cell = map.split_cells[i];
    EXPECT_NE(map.cells[cell], 0U);
    for (std::uint32_t sub = 0; sub < subcells; ++sub) {
      const auto fine =
          std::find(map.fine_subcells.begin(), map.fine_subcells.end(), map4d_fine_key(cell, sub));
      const std::string where = "cell " + std::to_string(cell) + " sub-cell " + std::to_string(sub);
      if (fine == map.fine_subcells.end()) {
        const Pose T = map4d_subcell_pose(map.grid, map.symmetry, cell, sub);
        const Map4dAnswer answer = query_map4d(map, T);
        ASSERT_TRUE(answer.split);
        ASSERT_EQ(answer.subcell, sub);
        EXPECT_FALSE(answer.fine);
        EXPECT_EQ(answer.reachable, ((map.split_bits[i] >> sub) & 1U) != 0);
        check(T, answer, where, reached);
        continue;
      }
      const std::uint32_t bits =
          map.fine_bits[static_cast<std::size_t>(fine - map.fine_subcells.begin())];
      for (std::uint32_t f = 0; f < subcells; ++f) {
        const Pose T = map4d_fine_subcell_pose(map.grid, map.symmetry, cell, sub, f);
        const Map4dAnswer answer = query_map4d(map, T);
        ASSERT_TRUE(answer.fine) << where;
        ASSERT_EQ(answer.subcell, sub);
        ASSERT_EQ(answer.fine_subcell, f);
        EXPECT_EQ(answer.reachable, ((bits >> f) & 1U) != 0);
        check(T, answer, where + " finer sub-cell " + std::to_string(f), fine_reached);
      }
    }
  }
  EXPECT_GT(reached, 100U);
  EXPECT_GT(fine_reached, 20U);
  EXPECT_GT(colliding, 0U);
}

// With probes, a finer sub-cell whose centre IK cannot reach is reachable exactly when IK
// reaches one of its 16 probe points (the centres of its halves) with a valid configuration,
// for those next to a reachable finer sub-cell; such a sub-cell far from every reachable and
// entered one stays unreachable. The probed map answers the fk set at least as well.
TEST(Map4dBuild, ProbedFinerSubCellsFollowExactIkAtTheirProbePoints) {
  const auto arm = ur5_like(true);
  Map4dBuildOptions o = coarse();
  o.probe_contested = true;
  const Map4dBuildResult built = pipeline::build_map4d(*arm, o);
  ASSERT_TRUE(built.complete);
  EXPECT_GT(built.probed, 0U);
  const ReachabilityMap4d& map = built.map;
  ASSERT_GT(map.fine_subcells.size(), 50U);
  const auto solver = arm->solver().make_workspace();
  IkResult all;
  all.expand_equivalents = false;
  const auto unsolved = [&](const Pose& T) {
    arm->solver().solve(T, *solver, all);
    return all.count == 0;
  };
  const std::uint32_t subcells = map4d_subcells_per_cell(map.grid);
  std::size_t kept = 0;
  std::size_t dropped = 0;
  const std::size_t stride = std::max<std::size_t>(map.fine_subcells.size() / 200, 1);
  for (std::size_t i = 0; i < map.fine_subcells.size(); i += stride) {
    const std::uint64_t cell = map.fine_subcells[i] / 32U;
    const auto sub = static_cast<std::uint32_t>(map.fine_subcells[i] % 32U);
    const std::uint32_t bits = map.fine_bits[i];
    std::uint32_t valid = 0;
    std::uint32_t open = 0;
    for (std::uint32_t f = 0; f < subcells; ++f) {
      const Pose T = map4d_fine_subcell_pose(map.grid, map.symmetry, cell, sub, f);
      if (pipeline::solve_exact(*arm, T).solutions > 0) {
        valid |= std::uint32_t{1} << f;
      } else if (unsolved(T)) {
        open |= std::uint32_t{1} << f;
      }
    }
    EXPECT_EQ(bits & valid, valid) << "cell " << cell << " sub-cell " << sub;
    for (std::uint32_t f = 0; f < subcells; ++f) {
      if (((open >> f) & 1U) == 0) {
        continue;
      }
      bool reached = false;
      for (std::uint32_t p = 0; p < subcells && !reached; ++p) {
        std::array<double, 5> at{};
        for (std::size_t axis = 0; axis < 4; ++axis) {
          // The probe's place in the cell: its sub-cell's half, its finer sub-cell's quarter,
          // and its own eighth.
          at[axis] =
              (4.0 * ((sub >> axis) & 1U) + 2.0 * ((f >> axis) & 1U) + ((p >> axis) & 1U) + 0.5) /
              8.0;
        }
        reached =
            pipeline::solve_exact(*arm, map4d_cell_point_pose(map.grid, map.symmetry, cell, at))
                .solutions > 0;
      }
      const bool bit = ((bits >> f) & 1U) != 0;
      const std::string where = "cell " + std::to_string(cell) + " sub-cell " +
                                std::to_string(sub) + " finer sub-cell " + std::to_string(f);
      if (bit) {
        ++kept;
        EXPECT_TRUE(reached) << where;
      } else {
        ++dropped;
        // Not reached at any probe, or no reachable finer sub-cell next to it.
        const bool beside_valid = ((with_neighbours_of(valid, subcells) >> f) & 1U) != 0;
        EXPECT_TRUE(!reached || !beside_valid) << where;
      }
    }
  }
  EXPECT_GT(kept, 10U);
  EXPECT_GT(dropped, 10U);
  MapEvaluationOptions e;
  e.samples = 4000;
  e.fk_samples = e.samples;
  e.threads = 2;
  const Map4dBuildResult plain = pipeline::build_map4d(*arm, coarse());
  ASSERT_TRUE(plain.complete);
  const EvaluationResult p = pipeline::evaluate_accuracy(*arm, built.map, e);
  const EvaluationResult d = pipeline::evaluate_accuracy(*arm, plain.map, e);
  EXPECT_GE(p.forward_kinematics.accuracy(), d.forward_kinematics.accuracy() - 0.002)
      << "FP " << p.forward_kinematics.false_positive << " FN "
      << p.forward_kinematics.false_negative << " against " << d.forward_kinematics.false_positive
      << " and " << d.forward_kinematics.false_negative;
  EXPECT_GE(p.uniform.accuracy(), d.uniform.accuracy() - 0.005);
}

// The MH5's first joint stops at +-170 deg. Poses of in-limit configurations turned about the
// axis until that configuration's first joint would lie beyond the limit may or may not be
// reachable with another solution: exact IK decides, and the map's masks must follow it.
TEST(Map4dBuild, LimitedFirstJointFollowsExactIk) {
  REULEAUX_REQUIRE_SHARED_ROBOTS();
  const auto arm =
      make(test::shared_robot("motoman_mh5/motoman_mh5.urdf"), "base_link", "link_t", false);
  Map4dBuildOptions o = coarse();
  o.position_step_m = 0.08;
  const Map4dBuildResult built = pipeline::build_map4d(*arm, o);
  ASSERT_TRUE(built.complete);
  ASSERT_GT(built.map.grid.joint1_bins, 1U);
  const Map4dSymmetry& s = built.map.symmetry;
  std::mt19937_64 rng(11);
  // Within the 20 deg the joint cannot reach, 5 deg from its ends.
  std::uniform_real_distribution<double> beyond(175.0 * kPi / 180.0, 185.0 * kPi / 180.0);
  KinematicsWorkspace fk(arm->chain());
  int agree = 0;
  int exact_unreachable = 0;
  int map_unreachable = 0;
  const int n = 1000;
  for (int i = 0; i < n; ++i) {
    const JointVector q = test::random_configuration(arm->chain(), rng);
    const double turn = beyond(rng) - q[0];  // q[0] + turn is beyond +170 deg (and -170 deg)
    const Pose T = Eigen::Translation3d(s.axis_point) *
                   Eigen::AngleAxisd(s.axis_sign * turn, Vector3::UnitZ()) *
                   Eigen::Translation3d(-s.axis_point) * forward_kinematics(arm->chain(), q, fk);
    const bool exact = pipeline::solve_exact(*arm, T).solutions > 0;
    const bool map = query_map4d(built.map, T).reachable;
    agree += exact == map ? 1 : 0;
    exact_unreachable += exact ? 0 : 1;
    map_unreachable += map ? 0 : 1;
  }
  // Both answers occur (the set tests the masks, not a map that says yes to everything) ...
  EXPECT_GT(exact_unreachable, n / 5);
  EXPECT_GT(map_unreachable, n / 5);
  // ... and the map agrees with exact IK far more often than a map that ignored the limits (it
  // would agree on the reachable poses only). The cells are coarse here: a cell's configurations
  // spread over several degrees of the first joint, which blurs the answers near the limits.
  EXPECT_GE(agree, n * 60 / 100) << agree << " of " << n;
  EXPECT_GE(agree, (n - exact_unreachable) + n / 5)
      << agree << " of " << n << "; exact IK: " << exact_unreachable
      << " unreachable, the map: " << map_unreachable;
}

// A 7-DOF arm's edge, decided by the shoulder solver (joint 7 swept, a closed form for the other
// six) at the cell centres, answers the uniform set better than its draws alone, measured
// against the numeric search (an independent exact answer).
TEST(Map4dBuild, SweptClosedFormDecidesTheEdgeOfA7DofArm) {
  pipeline::RobotRequest r;
  r.urdf = test::bundled("robots/arm7/arm7.urdf");
  r.srdf = test::bundled("robots/arm7/arm7.srdf");
  r.base_link = "arm7_link_0";
  r.tip_link = "arm7_link_ee";
  const auto robot = pipeline::load_robot(r);
  const auto arm_with = [&robot](const char* ik) {
    pipeline::ArmOptions options;
    options.ik = ik;
    return pipeline::Arm(robot, options);
  };
  const pipeline::Arm by_sweep = arm_with("shoulder:12");
  const pipeline::Arm by_search = arm_with("numeric");
  ASSERT_TRUE(by_sweep.solver().closed_form());
  ASSERT_FALSE(by_search.solver().closed_form());
  Map4dBuildOptions o;
  const bool light = test::test_scale() < 1.0;
  o.position_step_m = light ? 0.2 : 0.15;
  o.tilt_step_rad = (light ? 20.0 : 15.0) * kPi / 180.0;
  o.roll_step_rad = 45.0 * kPi / 180.0;
  o.configurations_per_cell = 4.0;
  o.split_edges = false;
  o.threads = 2;
  const Map4dBuildResult plain = pipeline::build_map4d(by_sweep, o, {}, 0);
  const Map4dBuildResult refined = pipeline::build_map4d(by_sweep, o);  // refine auto
  const Map4dBuildResult not_refined = pipeline::build_map4d(by_search, o);
  ASSERT_TRUE(plain.complete && refined.complete && not_refined.complete);
  EXPECT_EQ(plain.refined, 0U);
  EXPECT_EQ(not_refined.refined, 0U);  // a numeric search is not used by --refine auto
  EXPECT_GT(refined.refined, 0U);
  EXPECT_GT(refined.removed, 0U);
  EXPECT_EQ(not_refined.map.cells, plain.map.cells);
  MapEvaluationOptions e;
  e.samples = light ? 1000 : 3000;
  e.fk_samples = e.samples;
  e.threads = 2;
  const EvaluationResult a = pipeline::evaluate_accuracy(by_search, plain.map, e);
  const EvaluationResult b = pipeline::evaluate_accuracy(by_search, refined.map, e);
  EXPECT_GT(b.uniform.accuracy(), a.uniform.accuracy() + 0.005)
      << "FP " << b.uniform.false_positive << " FN " << b.uniform.false_negative << " against "
      << a.uniform.false_positive << " and " << a.uniform.false_negative;
  EXPECT_GT(b.uniform.precision(), a.uniform.precision());
  // The price: the edge cells it removes (unreachable at their centre) still hold poses of real
  // configurations. At these coarse cells the fk recall falls from 0.993 to 0.954 (measured;
  // 0.991 to 0.934 at the reduced scale's 0.2 m); finer cells shrink the loss (the Panda at
  // 0.06 m: 0.989 to 0.980, BENCHMARKS.md).
  EXPECT_GE(b.forward_kinematics.recall(), a.forward_kinematics.recall() - (light ? 0.08 : 0.06));
  EXPECT_GE(b.forward_kinematics.precision(), a.forward_kinematics.precision() - 0.01);
}

// Vertical placement from the 4-D map alone (no inverse map): the bases it returns are
// evaluated exactly (IK, limits, self-collision), so reaching every task is the exact answer.
TEST(Map4dPlacement, VerticalBasesFromThe4dMapReachEveryTask) {
  const auto arm = ur5_like(true);
  const Map4dBuildResult built = pipeline::build_map4d(*arm, coarse());
  ASSERT_TRUE(built.complete);
  std::vector<Pose> tasks;
  for (const Vector3& p :
       {Vector3(1.0, 0.2, 0.3), Vector3(1.2, -0.1, 0.25), Vector3(0.9, 0.0, 0.4)}) {
    Pose T = Pose::Identity();
    T.translation() = p;
    T.linear() = Eigen::Matrix3d(Eigen::AngleAxisd(kPi, Vector3::UnitX()));  // pointing down
    tasks.push_back(T);
  }
  PlacementOptions options;
  options.method = PlacementMethod::Vertical;
  options.map4d = &built.map;
  options.n_bases = 3;
  options.threads = 2;
  pipeline::PlacementRequest request;
  request.placed = pipeline::PlacedFrame::ArmBase;
  const pipeline::PlacementSetup setup(arm, tasks, request, options.method);
  const PlacementResult result = setup.place(ReachabilityMap{}, options);
  ASSERT_FALSE(result.bases.empty());
  EXPECT_GT(result.union_map.candidates, 0U);
  for (const BaseEvaluation& b : result.bases) {
    EXPECT_EQ(b.reached, tasks.size());
    EXPECT_NEAR(b.T_world_base.translation().z(), 0.0, 1e-9);  // on the floor
    EXPECT_NEAR(b.T_world_base.linear()(2, 2), 1.0, 1e-9);     // upright
  }
  // The estimate bounds the work before it starts.
  const PlacementEstimate e = setup.estimate(ReachabilityMap{}, options);
  EXPECT_GE(e.candidates, static_cast<double>(result.union_map.candidates));
  EXPECT_GE(e.evaluations + e.widened, result.bases_evaluated);
  // Other methods need orientations the 4-D map does not give as bases.
  options.method = PlacementMethod::Pca;
  EXPECT_THROW((void)setup.place(ReachabilityMap{}, options), Error);
}

TEST(Map4dFile, RoundTripAndChecks) {
  const auto arm = ur5_like(false);
  Map4dBuildOptions o = coarse();
  o.configurations_per_cell = 1.0;
  const std::filesystem::path dir = std::filesystem::temp_directory_path() / "reuleaux_map4d";
  std::filesystem::create_directories(dir);
  const std::filesystem::path file = dir / "map4d.h5";
  const Map4dBuildResult built = pipeline::build_map4d(*arm, o, file);
  ASSERT_TRUE(built.complete);
  EXPECT_TRUE(io::is_map4d_file(file));
  const ReachabilityMap4d read = io::load_map4d(file);
  EXPECT_EQ(read.grid, built.map.grid);
  EXPECT_EQ(read.symmetry, built.map.symmetry);
  EXPECT_EQ(read.cells, built.map.cells);
  ASSERT_FALSE(built.map.split_cells.empty());
  EXPECT_EQ(read.split_cells, built.map.split_cells);
  EXPECT_EQ(read.split_bits, built.map.split_bits);
  ASSERT_FALSE(built.map.fine_subcells.empty());
  EXPECT_EQ(read.fine_subcells, built.map.fine_subcells);
  EXPECT_EQ(read.fine_bits, built.map.fine_bits);
  EXPECT_EQ(read.configurations_sampled, built.map.configurations_sampled);
  EXPECT_EQ(read.metadata.sampling, built.map.metadata.sampling);
  EXPECT_THAT(read.metadata.solver, HasSubstr("forward kinematics"));
  // The 6-D reader names what the file is.
  EXPECT_THAT([&] { (void)io::load_map(file); },
              ::testing::ThrowsMessage<Error>(HasSubstr("is a 4-D map")));
  // A mask with bits beyond the map's joint-1 bins is refused on saving (and so on reading).
  ReachabilityMap4d bad = built.map;
  bad.cells[0] = 2U;  // a full-turn first joint has one bin
  EXPECT_THAT([&] { io::save_map4d(bad, dir / "bad.h5"); },
              ::testing::ThrowsMessage<Error>(HasSubstr("beyond its 1 joint-1 bins")));
  // Split cells out of order, with no sub-cell reachable, or without a sub-cell mask.
  bad = built.map;
  std::swap(bad.split_cells.front(), bad.split_cells.back());
  EXPECT_THAT([&] { io::save_map4d(bad, dir / "bad.h5"); },
              ::testing::ThrowsMessage<Error>(HasSubstr("not ascending")));
  bad = built.map;
  bad.split_bits.front() = 0U;
  EXPECT_THAT([&] { io::save_map4d(bad, dir / "bad.h5"); },
              ::testing::ThrowsMessage<Error>(HasSubstr("has sub-cell mask 0")));
  bad = built.map;
  bad.split_bits.front() = 1U << 16U;  // 16 sub-cells with a free roll
  EXPECT_THAT([&] { io::save_map4d(bad, dir / "bad.h5"); },
              ::testing::ThrowsMessage<Error>(HasSubstr("within 16")));
  bad = built.map;
  bad.split_bits.pop_back();
  EXPECT_THAT([&] { io::save_map4d(bad, dir / "bad.h5"); },
              ::testing::ThrowsMessage<Error>(HasSubstr("sub-cell masks")));
  // Finer sub-cells out of order, of a sub-cell that is not split or not reachable, with no
  // finer sub-cell reachable or bits beyond 16, or without their masks.
  bad = built.map;
  std::swap(bad.fine_subcells.front(), bad.fine_subcells.back());
  EXPECT_THAT([&] { io::save_map4d(bad, dir / "bad.h5"); },
              ::testing::ThrowsMessage<Error>(HasSubstr("not a reachable sub-cell of a split")));
  for (std::uint64_t c = 0; c < bad.cells.size(); ++c) {
    if (!std::binary_search(bad.split_cells.begin(), bad.split_cells.end(), c)) {
      bad = built.map;
      bad.fine_subcells.insert(std::lower_bound(bad.fine_subcells.begin(), bad.fine_subcells.end(),
                                                map4d_fine_key(c, 0)),
                               map4d_fine_key(c, 0));
      bad.fine_bits.push_back(1U);
      EXPECT_THAT(
          [&] { io::save_map4d(bad, dir / "bad.h5"); },
          ::testing::ThrowsMessage<Error>(HasSubstr("sub-cell 0 of cell " + std::to_string(c))));
      break;
    }
  }
  bad = built.map;
  bad.fine_bits.front() = 0U;
  EXPECT_THAT([&] { io::save_map4d(bad, dir / "bad.h5"); },
              ::testing::ThrowsMessage<Error>(HasSubstr("finer sub-cell mask 0")));
  bad = built.map;
  bad.fine_bits.front() = 1U << 16U;
  EXPECT_THAT([&] { io::save_map4d(bad, dir / "bad.h5"); },
              ::testing::ThrowsMessage<Error>(HasSubstr("finer sub-cells within 16")));
  bad = built.map;
  bad.fine_bits.pop_back();
  EXPECT_THAT([&] { io::save_map4d(bad, dir / "bad.h5"); },
              ::testing::ThrowsMessage<Error>(HasSubstr("finer sub-cell masks")));
  bad = built.map;
  bad.cells.pop_back();
  EXPECT_THAT([&] { io::save_map4d(bad, dir / "bad.h5"); },
              ::testing::ThrowsMessage<Error>(HasSubstr("cells, its grid")));
  EXPECT_FALSE(std::filesystem::exists(dir / "bad.h5"));
  std::filesystem::remove_all(dir);
}

}  // namespace
}  // namespace reuleaux
