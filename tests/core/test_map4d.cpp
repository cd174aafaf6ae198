// SPDX-License-Identifier: BSD-3-Clause
// The 4-D map's coordinates against the symmetries they stand for, its cells and its first-joint
// masks against hand-computed cases.

#include "reuleaux/core/error.hpp"
#include "reuleaux/core/map4d.hpp"
#include "reuleaux/core/map4d_union.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <random>

namespace reuleaux {
namespace {

constexpr double kPi = std::numbers::pi;

Pose random_pose(std::mt19937_64& rng) {
  std::normal_distribution<double> gauss;
  std::uniform_real_distribution<double> position(-1.0, 1.0);
  Eigen::Quaterniond q(gauss(rng), gauss(rng), gauss(rng), gauss(rng));
  q.normalize();
  Pose T = Pose::Identity();
  T.linear() = q.toRotationMatrix();
  T.translation() = Vector3(position(rng), position(rng), position(rng));
  return T;
}

/// A grid of cells: step (m), z from z_min (m) over z_cells, x* and y* over [-radius, radius].
Map4dGrid make_grid(double step, double z_min, std::uint32_t z_cells, double radius,
                    std::uint32_t planar, std::uint32_t tilt, std::uint32_t roll) {
  Map4dGrid g;
  g.position_step_m = step;
  g.z_min_m = z_min;
  g.z_cells = z_cells;
  g.planar_radius_m = radius;
  g.planar_cells = planar;
  g.tilt_cells = tilt;
  g.roll_cells = roll;
  return g;
}

double angle_difference(double a, double b) { return std::remainder(a - b, 2.0 * kPi); }

Map4dSymmetry tilted_symmetry(bool free_roll) {
  Map4dSymmetry s;
  s.axis_point = Vector3(0.1, -0.2, 0.3);
  s.tool_axis = Vector3(1.0, 2.0, 2.0) / 3.0;
  s.roll_reference = Vector3(2.0, -2.0, 1.0) / 3.0;  // perpendicular to the tool axis
  s.free_roll = free_roll;
  s.joint1_lower = -kPi;
  s.joint1_upper = kPi;
  return s;
}

// Turning a pose about the first joint's axis changes its azimuth by the turn and nothing else.
TEST(Map4d, CoordinatesAreInvariantUnderTurnsAboutTheFirstAxis) {
  const Map4dSymmetry s = tilted_symmetry(false);
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> turn(-kPi, kPi);
  for (int i = 0; i < 1000; ++i) {
    const Pose T = random_pose(rng);
    const double alpha = turn(rng);
    const Pose turned = Eigen::Translation3d(s.axis_point) *
                        Eigen::AngleAxisd(alpha, Vector3::UnitZ()) *
                        Eigen::Translation3d(-s.axis_point) * T;
    const Map4dCoordinates a = map4d_coordinates(s, T);
    const Map4dCoordinates b = map4d_coordinates(s, turned);
    EXPECT_NEAR(a.z, b.z, 1e-12);
    EXPECT_NEAR(a.tilt, b.tilt, 1e-12);
    EXPECT_NEAR(a.x, b.x, 1e-12);
    EXPECT_NEAR(a.y, b.y, 1e-12);
    EXPECT_NEAR(angle_difference(a.roll, b.roll), 0.0, 1e-9);
    EXPECT_NEAR(angle_difference(b.azimuth, a.azimuth + alpha), 0.0, 1e-9);
  }
}

// Spinning the tool about its own axis moves only the roll, by the spin.
TEST(Map4d, SpinAboutTheToolAxisMovesOnlyTheRoll) {
  const Map4dSymmetry s = tilted_symmetry(false);
  std::mt19937_64 rng(8);
  std::uniform_real_distribution<double> spin(-kPi, kPi);
  for (int i = 0; i < 1000; ++i) {
    const Pose T = random_pose(rng);
    const double beta = spin(rng);
    const Pose spun = T * Eigen::AngleAxisd(beta, s.tool_axis);
    const Map4dCoordinates a = map4d_coordinates(s, T);
    const Map4dCoordinates b = map4d_coordinates(s, spun);
    EXPECT_NEAR(a.x, b.x, 1e-12);
    EXPECT_NEAR(a.y, b.y, 1e-12);
    EXPECT_NEAR(a.tilt, b.tilt, 1e-12);
    EXPECT_NEAR(angle_difference(b.roll, a.roll + beta), 0.0, 1e-9);
  }
}

// The coordinates of a pose with the tool axis at a known tilt and azimuth, worked by hand.
TEST(Map4d, CoordinatesOfAHandWorkedPose) {
  Map4dSymmetry s;
  s.axis_point = Vector3(0.5, 0.0, 0.2);
  s.free_roll = true;
  // Tool z axis tilted 60 deg from +z, towards +y (azimuth 90 deg), at (0.5, 0.4, 0.7).
  Pose T = Pose::Identity();
  T.linear() = (Eigen::AngleAxisd(kPi / 2.0, Vector3::UnitZ()) *
                Eigen::AngleAxisd(kPi / 3.0, Vector3::UnitY()))
                   .toRotationMatrix();
  T.translation() = Vector3(0.5, 0.4, 0.7);
  const Map4dCoordinates c = map4d_coordinates(s, T);
  EXPECT_NEAR(c.azimuth, kPi / 2.0, 1e-12);
  EXPECT_NEAR(c.tilt, kPi / 3.0, 1e-12);
  EXPECT_NEAR(c.z, 0.7, 1e-12);
  // (0, 0.4) relative to the axis, turned by -90 deg: (0.4, 0).
  EXPECT_NEAR(c.x, 0.4, 1e-12);
  EXPECT_NEAR(c.y, 0.0, 1e-12);
}

TEST(Map4d, CellsCoverTheGridAndNothingElse) {
  const Map4dGrid g = make_grid(0.1, -0.5, 10, 0.5, 10, 6, 4);
  EXPECT_EQ(g.cell_count(), 10U * 10U * 10U * 6U * 4U);
  Map4dCoordinates c;
  c.z = -0.45;
  c.x = -0.45;
  c.y = -0.45;
  c.tilt = 0.0;
  c.roll = -kPi;
  EXPECT_EQ(map4d_cell(g, c), 0U);
  c.z = 0.45;
  c.x = 0.45;
  c.y = 0.45;
  c.tilt = kPi;  // the closed end of [0, pi] is the last cell
  c.roll = kPi - 1e-9;
  EXPECT_EQ(map4d_cell(g, c), g.cell_count() - 1);
  c.z = 0.55;
  EXPECT_FALSE(map4d_cell(g, c).has_value());
  c.z = 0.0;
  c.x = -0.51;
  EXPECT_FALSE(map4d_cell(g, c).has_value());
  c.x = 0.0;
  c.y = std::nan("");
  EXPECT_FALSE(map4d_cell(g, c).has_value());
}

// The pose at a cell's centre lies in that cell, with its tool axis at the cell's tilt and
// azimuth 0, for free and sampled rolls.
TEST(Map4d, CellCentrePosesLieInTheirCells) {
  for (const bool free_roll : {true, false}) {
    const Map4dSymmetry s = tilted_symmetry(free_roll);
    const Map4dGrid g = make_grid(0.07, -0.6, 17, 0.63, 18, 9, free_roll ? 1 : 6);
    std::mt19937_64 rng(5);
    std::uniform_int_distribution<std::uint64_t> pick(0, g.cell_count() - 1);
    for (int i = 0; i < 2000; ++i) {
      const std::uint64_t cell = pick(rng);
      const Pose T = map4d_cell_pose(g, s, cell);
      const Map4dCoordinates c = map4d_coordinates(s, T);
      EXPECT_EQ(map4d_cell(g, c), cell);
      EXPECT_NEAR(std::remainder(c.azimuth, 2.0 * kPi), 0.0, 1e-9);
      EXPECT_EQ(map4d_index(g, map4d_place(g, cell)), cell);
    }
  }
}

// The pose at a sub-cell's centre lies in that cell and that sub-cell; each sub-cell is one
// half of its cell along every axis (the roll too when it is sampled).
TEST(Map4d, SubCellCentrePosesLieInTheirSubCells) {
  for (const bool free_roll : {true, false}) {
    const Map4dSymmetry s = tilted_symmetry(free_roll);
    const Map4dGrid g = make_grid(0.07, -0.6, 17, 0.63, 18, 9, free_roll ? 1 : 6);
    EXPECT_EQ(map4d_subcells_per_cell(g), free_roll ? 16U : 32U);
    std::mt19937_64 rng(6);
    std::uniform_int_distribution<std::uint64_t> pick(0, g.cell_count() - 1);
    for (int i = 0; i < 500; ++i) {
      const std::uint64_t cell = pick(rng);
      const Map4dCoordinates centre = map4d_coordinates(s, map4d_cell_pose(g, s, cell));
      for (std::uint32_t sub = 0; sub < map4d_subcells_per_cell(g); ++sub) {
        const Map4dCoordinates c = map4d_coordinates(s, map4d_subcell_pose(g, s, cell, sub));
        EXPECT_EQ(map4d_cell(g, c), cell);
        EXPECT_EQ(map4d_subcell(g, c), sub);
        // A quarter of a cell from the centre along each axis, up for set bits.
        const double q = 0.25 * g.position_step_m;
        EXPECT_NEAR(c.z - centre.z, (sub & 1U) != 0 ? q : -q, 1e-9);
        EXPECT_NEAR(c.tilt - centre.tilt, ((sub & 2U) != 0 ? 0.25 : -0.25) * kPi / g.tilt_cells,
                    1e-9);
        EXPECT_NEAR(c.x - centre.x, (sub & 4U) != 0 ? q : -q, 1e-9);
        EXPECT_NEAR(c.y - centre.y, (sub & 8U) != 0 ? q : -q, 1e-9);
        if (!free_roll) {
          EXPECT_NEAR(angle_difference(c.roll, centre.roll),
                      ((sub & 16U) != 0 ? 0.25 : -0.25) * 2.0 * kPi / g.roll_cells, 1e-9);
        }
        // Its finer sub-cells: an eighth of a cell from the sub-cell's centre along each axis.
        if (i % 50 != 0) {
          continue;
        }
        for (std::uint32_t f = 0; f < map4d_subcells_per_cell(g); ++f) {
          const Map4dCoordinates d =
              map4d_coordinates(s, map4d_fine_subcell_pose(g, s, cell, sub, f));
          EXPECT_EQ(map4d_cell(g, d), cell);
          EXPECT_EQ(map4d_subcell(g, d), sub);
          EXPECT_EQ(map4d_fine_subcell(g, d), f);
          const double e = 0.125 * g.position_step_m;
          EXPECT_NEAR(d.z - c.z, (f & 1U) != 0 ? e : -e, 1e-9);
          EXPECT_NEAR(d.tilt - c.tilt, ((f & 2U) != 0 ? 0.125 : -0.125) * kPi / g.tilt_cells, 1e-9);
          EXPECT_NEAR(d.x - c.x, (f & 4U) != 0 ? e : -e, 1e-9);
          EXPECT_NEAR(d.y - c.y, (f & 8U) != 0 ? e : -e, 1e-9);
          if (!free_roll) {
            EXPECT_NEAR(angle_difference(d.roll, c.roll),
                        ((f & 16U) != 0 ? 0.125 : -0.125) * 2.0 * kPi / g.roll_cells, 1e-9);
          }
        }
      }
    }
  }
  // The tilt of pi belongs to the last cell's upper half; a roll of pi is one of -pi, the lower
  // end of the first cell.
  const Map4dGrid g = make_grid(0.5, -1.0, 4, 1.0, 4, 2, 4);
  Map4dCoordinates c;
  c.z = -1.0;  // the lower end of the first cell: its lower half
  c.tilt = kPi;
  c.roll = kPi;
  EXPECT_EQ(map4d_subcell(g, c), 0b00010U);
  c.roll = kPi - 0.1;
  EXPECT_EQ(map4d_subcell(g, c), 0b10010U);
  // ...and to the upper half of that half; the lower end to the lower half of the lower half.
  c.roll = kPi;
  EXPECT_EQ(map4d_fine_subcell(g, c), 0b00010U);
}

// Limits of [-90, 90] deg and four bins with centres -135, -45, 45, 135 deg.
TEST(Map4d, FirstJointMaskAdmitsTheBinsTheTurnKeepsWithinTheLimits) {
  Map4dGrid g;
  g.joint1_bins = 4;
  Map4dSymmetry s;
  s.joint1_lower = -kPi / 2.0;
  s.joint1_upper = kPi / 2.0;
  EXPECT_EQ(joint1_admissible_bins(g, s, 0.0), 0b0110U);
  EXPECT_EQ(joint1_admissible_bins(g, s, kPi / 2.0), 0b0011U);   // -45 and -135 move in
  EXPECT_EQ(joint1_admissible_bins(g, s, -kPi / 2.0), 0b1100U);  // 45 and 135 move in
  EXPECT_EQ(joint1_admissible_bins(g, s, kPi), 0b1001U);         // 135 -> -45, -135 -> 45
  EXPECT_EQ(joint1_admissible_bins(g, s, 3.0 * kPi), 0b1001U);   // the same turn
  EXPECT_EQ(joint1_bin(g, -kPi), 0U);
  EXPECT_EQ(joint1_bin(g, kPi / 4.0 + 0.01), 2U);
  EXPECT_EQ(joint1_bin(g, kPi + kPi / 4.0 + 0.01), 0U);  // wrapped to -135 deg
  // A full turn admits every bin whatever the turn.
  s.joint1_lower = -kPi;
  s.joint1_upper = kPi;
  EXPECT_EQ(joint1_admissible_bins(g, s, 1.0), 0b1111U);
}

TEST(Map4d, QueryReadsTheCellAndTheMask) {
  ReachabilityMap4d map;
  map.grid = make_grid(0.5, -1.0, 4, 1.0, 4, 2, 1);
  map.grid.joint1_bins = 4;
  map.symmetry.free_roll = true;
  map.symmetry.joint1_lower = -kPi / 2.0;
  map.symmetry.joint1_upper = kPi / 2.0;
  map.cells.assign(map.grid.cell_count(), 0U);
  // A tool pointing along +x and down (tilt 108 deg, azimuth 0) at (0.4, 0.1, 0.1).
  Pose T = Pose::Identity();
  T.linear() = Eigen::AngleAxisd(0.6 * kPi, Vector3::UnitY()).toRotationMatrix();
  T.translation() = Vector3(0.4, 0.1, 0.1);
  const Map4dAnswer empty = query_map4d(map, T);
  ASSERT_TRUE(empty.cell.has_value());
  EXPECT_FALSE(empty.reachable);
  map.cells[*empty.cell] = 0b0001U;  // reached with the first joint at -135 deg only
  EXPECT_FALSE(query_map4d(map, T).reachable);
  // The same pose turned by 90 deg needs -135 + 90 = -45 deg: within the limits.
  const Pose turned = Eigen::AngleAxisd(kPi / 2.0, Vector3::UnitZ()) * T;
  EXPECT_TRUE(query_map4d(map, turned).reachable);
  map.cells[*empty.cell] = 0b0010U;  // -45 deg: reachable as it is
  EXPECT_TRUE(query_map4d(map, T).reachable);
  EXPECT_EQ(reachable_cells(map), 1U);
  // Split, the cell answers by the sub-cell the pose lies in: with cells of 0.5 m from -1 m,
  // x* = 0.4 lies in the upper half of its cell, y* = z = 0.1 in the lower; a tilt of 108 deg in
  // the lower half of the second of two tilt cells: sub-cell 0b0100, answered by bit 4.
  map.split_cells = {*empty.cell};
  map.split_bits = {0xffffU & ~(1U << 4U)};
  const Map4dAnswer split = query_map4d(map, T);
  EXPECT_TRUE(split.split);
  EXPECT_EQ(split.subcell, 0b0100U);
  EXPECT_FALSE(split.reachable);
  map.split_bits = {1U << 4U};
  EXPECT_TRUE(query_map4d(map, T).reachable);
  // Split once more, the sub-cell answers by the finer sub-cell the pose lies in: x* = 0.4 in
  // the upper half of its sub-cell [0.25, 0.5), the rest in the lower halves: 0b0100 again.
  map.fine_subcells = {map4d_fine_key(*empty.cell, 0b0100U)};
  map.fine_bits = {0xffffU & ~(1U << 4U)};
  const Map4dAnswer fine = query_map4d(map, T);
  EXPECT_TRUE(fine.fine);
  EXPECT_EQ(fine.subcell, 0b0100U);
  EXPECT_EQ(fine.fine_subcell, 0b0100U);
  EXPECT_FALSE(fine.reachable);
  map.fine_bits = {1U << 4U};
  EXPECT_TRUE(query_map4d(map, T).reachable);
  // Another sub-cell's finer split does not answer for this one.
  map.fine_subcells = {map4d_fine_key(*empty.cell, 0b0101U)};
  map.fine_bits = {0U};
  EXPECT_FALSE(query_map4d(map, T).fine);
  EXPECT_TRUE(query_map4d(map, T).reachable);
  map.fine_subcells.clear();
  map.fine_bits.clear();
  // The sub-cell answers only for first-joint angles the mask admits.
  map.cells[*empty.cell] = 0b0001U;
  EXPECT_FALSE(query_map4d(map, T).reachable);
  EXPECT_TRUE(query_map4d(map, turned).reachable);
  Pose far = T;
  far.translation().z() = 5.0;
  EXPECT_FALSE(query_map4d(map, far).cell.has_value());
  EXPECT_FALSE(query_map4d(map, far).reachable);
}

}  // namespace
}  // namespace reuleaux

namespace reuleaux {
namespace {

// A 4-D map with random masks, a mount that is turned and offset, and tasks at random heights
// and orientations: every candidate base of the union map must reach its task by the map's own
// answer (the base is put where the task lands on a reached cell's centre).
TEST(Map4dUnion, EveryCandidateReachesItsTaskByTheMap) {
  for (const bool limited : {false, true}) {
    ReachabilityMap4d map;
    Map4dGrid& g = map.grid;
    g = make_grid(0.1, -0.4, 10, 0.8, 16, 6, 3);
    g.joint1_bins = limited ? 8 : 1;
    map.symmetry.axis_point = Vector3(0.05, -0.03, 0.1);
    map.symmetry.axis_sign = -1.0;
    map.symmetry.free_roll = false;
    map.symmetry.joint1_lower = limited ? -2.5 : -kPi;
    map.symmetry.joint1_upper = limited ? 2.5 : kPi;
    std::mt19937_64 rng(limited ? 21 : 22);
    std::uniform_int_distribution<std::uint32_t> bits(0, (1U << g.joint1_bins) - 1U);
    std::bernoulli_distribution reached(0.3);
    map.cells.resize(g.cell_count());
    for (std::uint32_t& m : map.cells) {
      m = reached(rng) ? bits(rng) : 0U;
    }
    std::vector<Pose> tasks;
    std::uniform_real_distribution<double> u(-1.0, 1.0);
    for (int i = 0; i < 6; ++i) {
      Pose T = random_pose(rng);
      T.translation() = Vector3(u(rng), u(rng), 0.3 + 0.2 * u(rng));
      tasks.push_back(T);
    }
    UnionMapOptions o;
    o.floor.enabled = true;
    o.floor.z_m = 0.2;
    o.keep_voxels = 1000;
    // The chain base 0.15 m above the placed frame, 0.1 m forward, turned by 30 deg.
    Pose T_placed_chainbase = Pose::Identity();
    T_placed_chainbase.linear() = Eigen::AngleAxisd(kPi / 6.0, Vector3::UnitZ()).toRotationMatrix();
    T_placed_chainbase.translation() = Vector3(0.1, 0.0, 0.15);
    o.T_armbase_base = T_placed_chainbase.inverse();
    const UnionMap um = build_union_map4d(tasks, map, o);
    ASSERT_GT(um.candidate_count, 0U);
    std::size_t checked = 0;
    for (const UnionVoxel& v : um.voxels) {
      EXPECT_EQ(v.candidate_count, v.candidates.size());
      for (const UnionCandidate& c : v.candidates) {
        EXPECT_NEAR(c.position.z(), o.floor.z_m, 1e-12);
        const Pose T_chainbase_task = (c.pose() * T_placed_chainbase).inverse() * tasks[c.task];
        const Map4dAnswer a = query_map4d(map, T_chainbase_task);
        EXPECT_TRUE(a.reachable) << "task " << c.task << " limited " << limited;
        ++checked;
      }
    }
    EXPECT_EQ(checked, um.candidate_count);  // every voxel kept
    // Split cells give a candidate only where a sub-cell at the task's height, tilt and roll is
    // reachable (a candidate puts the task at the middle of the cell in x*, y*, where all four
    // planar halves meet).
    ReachabilityMap4d split = map;
    std::uniform_int_distribution<std::uint32_t> subcells(1, 0xffffffffU);
    for (std::uint64_t cell = 0; cell < split.cells.size(); ++cell) {
      if (split.cells[cell] != 0) {
        split.split_cells.push_back(cell);
        split.split_bits.push_back(subcells(rng) & subcells(rng) & subcells(rng));
        if (split.split_bits.back() == 0) {
          split.split_bits.back() = 1U;
        }
      }
    }
    o.T_armbase_base = T_placed_chainbase.inverse();
    const UnionMap us = build_union_map4d(tasks, split, o);
    EXPECT_GT(us.candidate_count, 0U);
    EXPECT_LT(us.candidate_count, um.candidate_count);
    for (const UnionVoxel& v : us.voxels) {
      for (const UnionCandidate& c : v.candidates) {
        const Pose T_chainbase_task = (c.pose() * T_placed_chainbase).inverse() * tasks[c.task];
        const Map4dAnswer a = query_map4d(map, T_chainbase_task);
        ASSERT_TRUE(a.cell.has_value());
        const std::uint32_t at = map4d_subcell(g, a.coordinates) & ~0b1100U;
        const std::uint32_t sub = map4d_subcell_bits(split, *a.cell);
        EXPECT_TRUE(((sub >> at) & 1U) != 0 || ((sub >> (at | 4U)) & 1U) != 0 ||
                    ((sub >> (at | 8U)) & 1U) != 0 || ((sub >> (at | 12U)) & 1U) != 0)
            << "task " << c.task << " cell " << *a.cell;
      }
    }
    // A tilted mount cannot stand upright on the floor.
    o.T_armbase_base = Pose(Eigen::AngleAxisd(0.2, Vector3::UnitX())) * o.T_armbase_base;
    EXPECT_THROW((void)build_union_map4d(tasks, map, o), Error);
  }
}

}  // namespace
}  // namespace reuleaux
