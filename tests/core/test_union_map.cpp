// SPDX-License-Identifier: BSD-3-Clause
// The union map against a brute-force binning of every candidate.

#include "reuleaux/core/error.hpp"
#include "reuleaux/core/union_map.hpp"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <map>
#include <numbers>
#include <random>
#include <set>
#include <tuple>

namespace reuleaux {
namespace {

using ::testing::HasSubstr;
using ::testing::ThrowsMessage;

Pose random_pose(std::mt19937_64& rng, double extent) {
  std::uniform_real_distribution<double> u(-extent, extent);
  std::normal_distribution<double> n(0.0, 1.0);
  Pose T = Pose::Identity();
  T.linear() = Eigen::Quaterniond(n(rng), n(rng), n(rng), n(rng)).normalized().toRotationMatrix();
  T.translation() = Vector3(u(rng), u(rng), u(rng));
  return T;
}

ReachabilityMap random_irm(std::size_t poses, double res, std::uint64_t seed) {
  std::mt19937_64 rng(seed);
  ReachabilityMap m;
  m.kind = MapKind::InverseReachability;
  m.resolution_m = res;
  m.spheres.resize(1);
  for (std::size_t i = 0; i < poses; ++i) {
    const Pose T = random_pose(rng, 0.6);
    MapPose p;
    p.position = T.translation();
    p.orientation = Eigen::Quaterniond(T.linear());
    m.poses.push_back(p);
  }
  return m;
}

using Cell = std::tuple<long, long, long>;

struct Oracle {
  std::map<Cell, std::size_t> count;
  std::map<Cell, std::set<std::size_t>> tasks;
};

// Every candidate computed directly as T_world_task * T_tool_base, binned on the map's grid.
Oracle brute_force(const std::vector<Pose>& tasks, const ReachabilityMap& irm, const UnionMap& um) {
  Oracle o;
  for (std::size_t t = 0; t < tasks.size(); ++t) {
    for (const MapPose& p : irm.poses) {
      const Vector3 b = (tasks[t] * p.pose()).translation();
      const Vector3 f = (b - um.origin) / um.resolution_m;
      const Cell c{std::lround(std::floor(f.x())), std::lround(std::floor(f.y())),
                   std::lround(std::floor(f.z()))};
      ++o.count[c];
      o.tasks[c].insert(t);
    }
  }
  return o;
}

TEST(UnionMap, MatchesBruteForceBinningForTasksFarFromTheOrigin) {
  const ReachabilityMap irm = random_irm(3000, 0.1, 1);
  std::mt19937_64 rng(2);
  std::vector<Pose> tasks;
  for (int i = 0; i < 4; ++i) {
    Pose T = random_pose(rng, 0.3);
    T.translation() += Vector3(100.0, -50.0, 20.0);  // the original lost such tasks entirely
    tasks.push_back(T);
  }
  UnionMapOptions opt;
  opt.keep_voxels = 30;
  const UnionMap um = build_union_map(tasks, irm, opt);
  EXPECT_EQ(um.candidate_count, tasks.size() * irm.poses.size());
  const Oracle o = brute_force(tasks, irm, um);
  EXPECT_EQ(um.occupied_voxels, o.count.size());
  ASSERT_EQ(um.voxels.size(), 30U);

  // The kept voxels are the 30 best of the oracle by (tasks, count), with the same numbers.
  std::vector<std::pair<std::size_t, std::size_t>> ranked;
  for (const auto& [c, n] : o.count) {
    ranked.emplace_back(o.tasks.at(c).size(), n);
  }
  std::sort(ranked.rbegin(), ranked.rend());
  std::size_t lo = o.count.begin()->second;
  std::size_t hi = lo;
  for (const auto& [c, n] : o.count) {
    lo = std::min(lo, n);
    hi = std::max(hi, n);
  }
  for (std::size_t k = 0; k < um.voxels.size(); ++k) {
    const UnionVoxel& v = um.voxels[k];
    const Cell c{v.index.x(), v.index.y(), v.index.z()};
    ASSERT_TRUE(o.count.count(c));
    EXPECT_EQ(v.candidate_count, o.count.at(c));
    EXPECT_EQ(v.tasks.size(), o.tasks.at(c).size());
    EXPECT_EQ(v.candidates.size(), v.candidate_count);
    EXPECT_EQ(std::make_pair(v.tasks.size(), v.candidate_count), ranked[k]);
    EXPECT_NEAR(v.place_base_index,
                100.0 * static_cast<double>(v.candidate_count - lo) / static_cast<double>(hi - lo),
                1e-9);
    // Voxel centres sit among the tasks, and every candidate lies in its voxel.
    EXPECT_LT((v.centre - Vector3(100.0, -50.0, 20.0)).norm(),
              0.6 * std::sqrt(3.0) + 0.3 * std::sqrt(3.0) + 0.2);
    for (const UnionCandidate& cand : v.candidates) {
      EXPECT_LE((cand.position - v.centre).cwiseAbs().maxCoeff(), 0.5 * um.resolution_m + 1e-9);
      const Pose expected = tasks[cand.task] * irm.poses[cand.irm_pose].pose();
      EXPECT_TRUE(cand.pose().isApprox(expected, 1e-9));
    }
  }
  EXPECT_LT((um.origin - Vector3(100.0, -50.0, 20.0)).norm(), 3.0);

  // The list of every occupied voxel, from the same pass, is the oracle's.
  opt.list_cells = true;
  const UnionMap listed = build_union_map(tasks, irm, opt);
  ASSERT_EQ(listed.cells.size(), o.count.size());
  for (std::size_t k = 0; k < listed.cells.size(); ++k) {
    const UnionCell& cell = listed.cells[k];
    const Cell c{cell.index.x(), cell.index.y(), cell.index.z()};
    ASSERT_TRUE(o.count.count(c));
    EXPECT_EQ(cell.candidate_count, o.count.at(c));
    EXPECT_EQ(cell.task_count, o.tasks.at(c).size());
    EXPECT_TRUE(cell.centre.isApprox(listed.centre(cell.index), 1e-12));
    EXPECT_NEAR(
        cell.place_base_index,
        100.0 * static_cast<double>(cell.candidate_count - lo) / static_cast<double>(hi - lo),
        1e-9);
    if (k > 0) {  // ascending cells, x fastest
      const Eigen::Vector3i& a = listed.cells[k - 1].index;
      EXPECT_LT(std::make_tuple(a.z(), a.y(), a.x()),
                std::make_tuple(cell.index.z(), cell.index.y(), cell.index.x()));
    }
  }
  EXPECT_TRUE(um.cells.empty());  // only when asked for
}

TEST(UnionMap, PosesOfOneTaskCountAsThatTask) {
  // Nine poses standing for four tasks (a task with several allowed tool orientations): the
  // voxels count distinct tasks, not poses, and candidates name the task; with several threads
  // the poses of one task still count once.
  const ReachabilityMap irm = random_irm(2000, 0.1, 5);
  std::mt19937_64 rng(6);
  std::vector<Pose> poses;
  for (int i = 0; i < 9; ++i) {
    poses.push_back(random_pose(rng, 0.3));
  }
  const std::vector<std::uint32_t> task_of{0, 0, 0, 1, 2, 2, 2, 2, 3};
  const Oracle by_pose = brute_force(poses, irm, build_union_map(poses, irm, UnionMapOptions{}));
  for (const std::size_t threads : {std::size_t{1}, std::size_t{2}, std::size_t{3}}) {
    UnionMapOptions opt;
    opt.keep_voxels = 40;
    opt.threads = threads;
    opt.task_of = task_of;
    const UnionMap um = build_union_map(poses, irm, opt);
    EXPECT_EQ(um.task_count, 4U);
    ASSERT_EQ(um.voxels.size(), 40U);
    std::vector<std::pair<std::size_t, std::size_t>> ranked;
    for (const auto& [c, n] : by_pose.count) {
      std::set<std::size_t> tasks;
      for (const std::size_t t : by_pose.tasks.at(c)) {
        tasks.insert(task_of[t]);
      }
      ranked.emplace_back(tasks.size(), n);
    }
    std::sort(ranked.rbegin(), ranked.rend());
    for (std::size_t k = 0; k < um.voxels.size(); ++k) {
      const UnionVoxel& v = um.voxels[k];
      const Cell c{v.index.x(), v.index.y(), v.index.z()};
      std::set<std::uint32_t> expected;
      for (const std::size_t t : by_pose.tasks.at(c)) {
        expected.insert(task_of[t]);
      }
      EXPECT_EQ(std::set<std::uint32_t>(v.tasks.begin(), v.tasks.end()), expected);
      EXPECT_EQ(v.tasks.size(), expected.size());  // each once
      EXPECT_EQ(std::make_pair(v.tasks.size(), v.candidate_count), ranked[k]) << k;
      for (const UnionCandidate& cand : v.candidates) {
        EXPECT_LT(cand.task, 4U);
      }
    }
  }
  UnionMapOptions wrong;
  wrong.task_of = {0, 1};
  EXPECT_THROW((void)build_union_map(poses, irm, wrong), Error);
  wrong.task_of = {0, 0, 0, 1, 2, 2, 2, 2, 1};
  EXPECT_THROW((void)build_union_map(poses, irm, wrong), Error);
}

TEST(UnionMap, CandidatesPlaceTheMountedFrame) {
  const ReachabilityMap irm = random_irm(1500, 0.1, 7);
  std::mt19937_64 rng(8);
  std::vector<Pose> tasks{random_pose(rng, 0.5), random_pose(rng, 0.5), random_pose(rng, 0.5)};
  UnionMapOptions opt;
  opt.keep_voxels = std::numeric_limits<std::size_t>::max();
  opt.T_armbase_base = random_pose(rng, 0.3);
  const UnionMap um = build_union_map(tasks, irm, opt);
  std::size_t seen = 0;
  for (const UnionVoxel& v : um.voxels) {
    for (const UnionCandidate& cand : v.candidates) {
      const Pose expected = tasks[cand.task] * irm.poses[cand.irm_pose].pose() * opt.T_armbase_base;
      ASSERT_TRUE(cand.pose().isApprox(expected, 1e-9));
      ASSERT_NEAR(cand.orientation.norm(), 1.0, 1e-12);
      EXPECT_LE((cand.position - v.centre).cwiseAbs().maxCoeff(), 0.5 * um.resolution_m + 1e-9);
      ++seen;
    }
  }
  EXPECT_EQ(seen, um.candidate_count);  // every voxel kept: every candidate seen once
}

TEST(UnionMap, RefusesMoreCandidatesThanTheLimitBeforeAnyWork) {
  ReachabilityMap irm;
  irm.kind = MapKind::InverseReachability;
  irm.resolution_m = 0.1;
  irm.poses.resize(7);
  const std::vector<Pose> tasks(3, Pose::Identity());
  UnionMapOptions opt;
  opt.max_candidates = 20;  // 3 tasks x 7 poses = 21
  EXPECT_THAT([&] { (void)build_union_map(tasks, irm, opt); },
              ThrowsMessage<Error>(HasSubstr("3 tasks x 7 inverse-map poses give 21 candidate "
                                             "bases, more than the limit of 20")));
  opt.max_candidates = 21;
  EXPECT_EQ(build_union_map(tasks, irm, opt).candidate_count, 21U);
}

TEST(UnionMap, RanksVoxelsByContributingTasksBeforeCount) {
  // Task 0 puts 5 candidates in one voxel near (1, 0, 0) and one in the voxel at the origin;
  // task 1 puts one in the voxel at the origin too.
  ReachabilityMap irm;
  irm.kind = MapKind::InverseReachability;
  irm.resolution_m = 0.1;
  auto add = [&](const Vector3& p) {
    MapPose mp;
    mp.position = p;
    irm.poses.push_back(mp);
  };
  for (int i = 0; i < 5; ++i) {
    add(Vector3(1.02 + 0.01 * i, 0.03, 0.03));
  }
  add(Vector3(0.05, 0.05, 0.05));
  Pose second = Pose::Identity();
  second.translation() = Vector3(5.0, 0.0, 0.0);
  // Task 1 (at x = 5) reaches the voxel at the origin only through this last pose.
  const std::vector<Pose> tasks{Pose::Identity(), second};
  irm.poses.push_back(MapPose{});
  irm.poses.back().position = Vector3(-4.95, 0.05, 0.05);
  UnionMapOptions opt;
  const UnionMap um = build_union_map(tasks, irm, opt);
  ASSERT_GE(um.voxels.size(), 2U);
  EXPECT_EQ(um.voxels[0].tasks.size(), 2U);
  EXPECT_NEAR(um.voxels[0].centre.x(), 0.05, 1e-9);
  EXPECT_EQ(um.voxels[1].candidate_count, 5U);
  EXPECT_EQ(um.voxels[1].tasks.size(), 1U);
  EXPECT_DOUBLE_EQ(um.voxels[1].place_base_index, 100.0);
}

TEST(UnionMap, FloorSliceKeepsUprightCandidatesNearTheFloor) {
  ReachabilityMap irm;
  irm.kind = MapKind::InverseReachability;
  irm.resolution_m = 0.1;
  auto add = [&](const Vector3& p, const Eigen::Quaterniond& q) {
    MapPose mp;
    mp.position = p;
    mp.orientation = q;
    irm.poses.push_back(mp);
  };
  const Eigen::Quaterniond up = Eigen::Quaterniond::Identity();
  const Eigen::Quaterniond tilted(Eigen::AngleAxisd(0.5, Vector3::UnitX()));
  const Eigen::Quaterniond yawed(Eigen::AngleAxisd(2.0, Vector3::UnitZ()));
  add(Vector3(0.3, 0.0, -1.0), up);      // on the floor (task at z = 1)
  add(Vector3(0.6, 0.0, -0.97), yawed);  // on the floor, within tolerance, yaw 2 rad
  add(Vector3(0.0, 0.3, -1.0), tilted);  // tilted
  add(Vector3(0.0, -0.3, -0.5), up);     // above the floor
  Pose task = Pose::Identity();
  task.translation() = Vector3(2.0, 3.0, 1.0);
  UnionMapOptions opt;
  opt.floor.enabled = true;
  opt.floor.z_m = 0.0;
  opt.floor.tolerance_m = 0.05;
  const UnionMap um = build_union_map({task}, irm, opt);
  EXPECT_EQ(um.candidate_count, 2U);
  EXPECT_EQ(um.dims.z(), 1);
  for (const UnionVoxel& v : um.voxels) {
    EXPECT_NEAR(v.centre.z(), 0.0, 1e-12);
  }
  opt.region.yaw_min_rad = -0.5;
  opt.region.yaw_max_rad = 0.5;
  EXPECT_EQ(build_union_map({task}, irm, opt).candidate_count, 1U);
  opt.region.yaw_min_rad = 1.5;  // wrapping range [1.5, pi] u [-pi, -3]
  opt.region.yaw_max_rad = -3.0;
  EXPECT_EQ(build_union_map({task}, irm, opt).candidate_count, 1U);
  opt.region = {};
  opt.region.lower = Vector3(2.4, -10.0, -10.0);
  EXPECT_EQ(build_union_map({task}, irm, opt).candidate_count, 1U);
}

void expect_same_union_map(const UnionMap& a, const UnionMap& b) {
  EXPECT_EQ(a.candidate_count, b.candidate_count);
  EXPECT_EQ(a.occupied_voxels, b.occupied_voxels);
  ASSERT_EQ(a.voxels.size(), b.voxels.size());
  for (std::size_t k = 0; k < a.voxels.size(); ++k) {
    const UnionVoxel& x = a.voxels[k];
    const UnionVoxel& y = b.voxels[k];
    EXPECT_EQ(x.index, y.index);
    EXPECT_EQ(x.candidate_count, y.candidate_count);
    EXPECT_EQ(x.tasks, y.tasks);
    ASSERT_EQ(x.candidates.size(), y.candidates.size());
    for (std::size_t i = 0; i < x.candidates.size(); ++i) {
      EXPECT_EQ(x.candidates[i].task, y.candidates[i].task);
      EXPECT_EQ(x.candidates[i].irm_pose, y.candidates[i].irm_pose);
      EXPECT_EQ(x.candidates[i].position, y.candidates[i].position);
      EXPECT_EQ(x.candidates[i].orientation.coeffs(), y.candidates[i].orientation.coeffs());
    }
  }
}

// The map is computed in several ways: per thread count, with 16- or 32-bit keys (by the grid's
// size), with the keys kept between the passes or computed again, and on a fast path when no
// base region or yaw range is checked. Each must give the same map.
TEST(UnionMap, ThreadsKeysAndTheFastPathDoNotChangeTheResult) {
  const ReachabilityMap irm = random_irm(2000, 0.08, 3);
  std::mt19937_64 rng(4);
  std::vector<Pose> tasks;
  for (int i = 0; i < 9; ++i) {
    tasks.push_back(random_pose(rng, 1.0));
  }
  for (const bool fine : {false, true}) {  // 16-bit keys, then 32-bit (over 65,535 voxels)
    for (const bool floor : {false, true}) {
      const double res = !fine ? 0.2 : floor ? 0.01 : 0.025;
      SCOPED_TRACE(::testing::Message() << "resolution " << res << ", floor " << floor);
      UnionMapOptions opt;
      opt.resolution_m = res;
      opt.floor.enabled = floor;
      opt.floor.z_m = 0.1;
      opt.floor.tolerance_m = 0.2;
      opt.floor.tilt_tolerance_rad = 1.2;
      opt.threads = 1;
      const UnionMap a = build_union_map(tasks, irm, opt);
      ASSERT_GT(a.candidate_count, 100U);
      const std::size_t voxels = static_cast<std::size_t>(a.dims.prod());
      EXPECT_EQ(union_key_bytes(voxels), fine ? 4U : 2U) << voxels << " voxels";
      opt.threads = 2;
      expect_same_union_map(a, build_union_map(tasks, irm, opt));
      // A region that leaves nothing out takes the checked path, keys kept between the passes.
      opt.region.lower = Vector3::Constant(-1e3);
      opt.region.upper = Vector3::Constant(1e3);
      ASSERT_TRUE(opt.region.bounded());
      expect_same_union_map(a, build_union_map(tasks, irm, opt));
      opt.key_memory_bytes = 0;  // the second pass computes the keys again
      expect_same_union_map(a, build_union_map(tasks, irm, opt));
    }
  }
}

TEST(UnionMap, RejectsInvalidInput) {
  ReachabilityMap irm = random_irm(10, 0.1, 5);
  EXPECT_THAT([&] { (void)build_union_map({}, irm, {}); },
              ThrowsMessage<Error>(HasSubstr("no task poses")));
  irm.kind = MapKind::Reachability;
  EXPECT_THAT([&] { (void)build_union_map({Pose::Identity()}, irm, {}); },
              ThrowsMessage<Error>(HasSubstr("inverse reachability map is needed")));
  irm.kind = MapKind::InverseReachability;
  irm.resolution_m = 0.0;
  EXPECT_THAT([&] { (void)build_union_map({Pose::Identity()}, irm, {}); },
              ThrowsMessage<Error>(HasSubstr("resolution must be > 0")));
  irm.resolution_m = 0.1;
  Pose far = Pose::Identity();
  far.translation() = Vector3(1000.0, 1000.0, 1000.0);
  EXPECT_THAT(
      [&] {
        (void)build_union_map({Pose::Identity(), far}, irm, {});
      },
      ThrowsMessage<Error>(HasSubstr("voxels (limit")));
  irm.poses.clear();
  EXPECT_THAT([&] { (void)build_union_map({Pose::Identity()}, irm, {}); },
              ThrowsMessage<Error>(HasSubstr("no poses")));
}

}  // namespace
}  // namespace reuleaux
