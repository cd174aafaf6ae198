// SPDX-License-Identifier: BSD-3-Clause
#include "reuleaux/core/error.hpp"
#include "reuleaux/core/voxel_grid.hpp"

#include "support/test_support.hpp"
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <random>

namespace reuleaux {
namespace {

using ::testing::HasSubstr;
using ::testing::ThrowsMessage;

TEST(VoxelGrid, CentreOfIndexRoundTrips) {
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> origin(-3.0, 3.0);
  std::uniform_real_distribution<double> res(0.001, 0.3);
  std::uniform_int_distribution<std::int32_t> dim(1, 40);
  for (int trial = 0; trial < test::scaled(50); ++trial) {
    const VoxelGrid grid(Vector3(origin(rng), origin(rng), origin(rng)), res(rng),
                         {dim(rng), dim(rng), dim(rng)});
    for (std::size_t n = 0; n < grid.size(); n += 1 + grid.size() / 500) {
      const VoxelIndex v = grid.unlinear(n);
      ASSERT_TRUE(grid.contains(v));
      EXPECT_EQ(grid.linear(v), n);
      EXPECT_EQ(grid.voxel_of(grid.centre(v)), v);
      EXPECT_EQ(grid.find(grid.centre(v)), n);
    }
  }
}

TEST(VoxelGrid, CentresFollowTheDocumentedFormula) {
  const VoxelGrid grid(Vector3(-1.0, 0.5, 2.0), 0.1, {3, 4, 5});
  const VoxelIndex v{2, 1, 4};
  const Vector3 expected(-1.0 + 2.5 * 0.1, 0.5 + 1.5 * 0.1, 2.0 + 4.5 * 0.1);
  EXPECT_EQ(grid.centre(v), expected);  // the same expression: bit-identical
  EXPECT_EQ(grid.size(), 60U);
}

TEST(VoxelGrid, LookupFindsTheVoxelWhoseCellHoldsThePoint) {
  const VoxelGrid grid(Vector3(-0.4, -0.3, -0.2), 0.05, {16, 12, 8});
  std::mt19937_64 rng(11);
  std::uniform_real_distribution<double> u(-0.6, 0.6);
  for (int i = 0; i < test::scaled(2000); ++i) {
    const Vector3 p(u(rng), u(rng), u(rng));
    // Brute force: the voxel whose centre is within half a voxel on every axis.
    std::optional<std::size_t> expected;
    for (std::size_t n = 0; n < grid.size(); ++n) {
      const Vector3 d = (p - grid.centre(grid.unlinear(n))).cwiseAbs();
      if (d.maxCoeff() < 0.5 * grid.resolution() - 1e-12) {
        expected = n;
      }
    }
    const auto found = grid.find(p);
    if (expected) {
      EXPECT_EQ(found, expected) << p.transpose();
    } else if (found) {
      // Only points within rounding of a cell face may be found without a brute-force match.
      const Vector3 d = (p - grid.centre(grid.unlinear(*found))).cwiseAbs();
      EXPECT_NEAR(d.maxCoeff(), 0.5 * grid.resolution(), 1e-9);
    }
  }
  EXPECT_FALSE(grid.find(Vector3(10.0, 0.0, 0.0)));
  EXPECT_FALSE(grid.find(Vector3(std::numeric_limits<double>::quiet_NaN(), 0.0, 0.0)));
}

TEST(VoxelGrid, CentredCubeHasIntegerMultipleCentres) {
  const VoxelGrid grid = VoxelGrid::centred_cube(Vector3::Zero(), 1.0, 0.08);
  // |k 0.08| <= 1 for k = -12..12.
  EXPECT_EQ(grid.dims(), (VoxelIndex{25, 25, 25}));
  EXPECT_LT(grid.centre({12, 12, 12}).norm(), 1e-15);
  for (std::int32_t i = 0; i < 25; ++i) {
    EXPECT_NEAR(grid.centre({i, 0, 0}).x(), (i - 12) * 0.08, 1e-12);
  }
  // A half-width that is an exact multiple keeps its outermost centres.
  EXPECT_EQ(VoxelGrid::centred_cube(Vector3::Zero(), 0.24, 0.08).dims()[0], 7);
}

TEST(VoxelGrid, LatticeReproducesTheOriginalToolsGrid) {
  const VoxelGrid grid = VoxelGrid::lattice(-1.5, 1.5, 0.08);
  EXPECT_EQ(grid.size(), 54872U);  // 38^3, as the original's 0.08 m map
  EXPECT_NEAR(grid.centre({0, 0, 0}).x(), -1.5, 1e-12);
  EXPECT_NEAR(grid.centre({37, 0, 0}).x(), -1.5 + 37 * 0.08, 1e-12);
}

TEST(VoxelGrid, BallRegionKeepsExactlyTheCentresWithinTheRadius) {
  const VoxelGrid grid = VoxelGrid::centred_cube(Vector3::Zero(), 0.5, 0.1);
  const std::vector<std::size_t> ball =
      region_voxels(grid, RegionShape::Ball, Vector3::Zero(), 0.5);
  std::size_t inside = 0;
  for (std::size_t n = 0; n < grid.size(); ++n) {
    const VoxelIndex v = grid.unlinear(n);
    // Integer arithmetic on the lattice indices: centre = (v - 5) * 0.1.
    const int dx = v[0] - 5;
    const int dy = v[1] - 5;
    const int dz = v[2] - 5;
    inside += dx * dx + dy * dy + dz * dz <= 25 ? 1U : 0U;
  }
  EXPECT_EQ(ball.size(), inside);
  EXPECT_EQ(region_voxels(grid, RegionShape::Cube, Vector3::Zero(), 0.5).size(), grid.size());
}

TEST(VoxelGrid, GridOfCentresRecoversALattice) {
  const VoxelGrid grid = VoxelGrid::centred_cube(Vector3::Zero(), 0.3, 0.1);
  std::vector<Vector3> centres{grid.centre({1, 2, 3}), grid.centre({4, 0, 6}),
                               grid.centre({2, 5, 0})};
  const VoxelGrid g = grid_of_centres(centres, 0.1);
  EXPECT_EQ(g.dims(), (VoxelIndex{4, 6, 7}));
  for (const Vector3& c : centres) {
    ASSERT_TRUE(g.find(c));
    EXPECT_LT((g.centre(g.voxel_of(c)) - c).norm(), 1e-12);
  }
}

TEST(VoxelGrid, BadInputIsNamed) {
  EXPECT_THAT(
      [] {
        (void)VoxelGrid(Vector3::Zero(), -0.05, {1, 1, 1});
      },
      ThrowsMessage<Error>(HasSubstr("voxel resolution must be > 0, got -0.05")));
  EXPECT_THAT(
      [] {
        (void)VoxelGrid(Vector3::Zero(), 0.1, {1, 0, 1});
      },
      ThrowsMessage<Error>(HasSubstr("dimensions must be >= 1, got 0")));
  EXPECT_THAT(
      [] {
        (void)VoxelGrid(Vector3::Zero(), 0.1, {100000, 100000, 100000});
      },
      ThrowsMessage<Error>(HasSubstr("too large")));
  EXPECT_THAT([] { (void)VoxelGrid::centred_cube(Vector3::Zero(), 0.0, 0.1); },
              ThrowsMessage<Error>(HasSubstr("workspace radius must be > 0")));
  EXPECT_THAT([] { (void)grid_of_centres({}, 0.1); },
              ThrowsMessage<Error>(HasSubstr("no centres")));
}

}  // namespace
}  // namespace reuleaux
