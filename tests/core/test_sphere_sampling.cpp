// SPDX-License-Identifier: BSD-3-Clause
#include "reuleaux/core/error.hpp"
#include "reuleaux/core/sphere_sampling.hpp"

#include "support/test_support.hpp"
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

namespace reuleaux {
namespace {

using ::testing::HasSubstr;
using ::testing::ThrowsMessage;

constexpr double kPi = std::numbers::pi;

/// tf's Quaternion::setRPY written out from its half-angle formula (fixed axes X, Y, Z).
Eigen::Quaterniond tf_rpy(double roll, double pitch, double yaw) {
  const double cr = std::cos(roll / 2);
  const double sr = std::sin(roll / 2);
  const double cp = std::cos(pitch / 2);
  const double sp = std::sin(pitch / 2);
  const double cy = std::cos(yaw / 2);
  const double sy = std::sin(yaw / 2);
  return {cr * cp * cy + sr * sp * sy, sr * cp * cy - cr * sp * sy, cr * sp * cy + sr * cp * sy,
          cr * cp * sy - sr * sp * cy};
}

TEST(SphereSampling, Reuleaux50MatchesTheOriginalScheme) {
  const SphereOffsets s = sphere_offsets(SphereSampling{});
  ASSERT_EQ(s.rotation.size(), 50U);
  EXPECT_EQ(sample_count(SphereSampling{}), 50U);
  const Vector3 centre(0.3, -0.2, 0.5);
  const double r = 0.08;
  int at_pole = 0;
  for (int a = 0; a < 10; ++a) {
    for (int p = 0; p < 5; ++p) {
      const auto k = static_cast<std::size_t>(5 * a + p);
      const double phi = a * 36.0 * kPi / 180.0;
      const double theta = p * 36.0 * kPi / 180.0;
      const Pose T = sample_pose(s, k, centre, r);
      const Vector3 expected_position =
          centre + r * Vector3(std::cos(phi) * std::sin(theta), std::sin(phi) * std::sin(theta),
                               std::cos(theta));
      EXPECT_LT((T.translation() - expected_position).norm(), 1e-15);
      // Orientation RPY(0, pi/2 + theta, phi) as tf builds it.
      const Eigen::Quaterniond q = tf_rpy(0.0, kPi / 2 + theta, phi);
      EXPECT_NEAR(std::abs(q.dot(s.orientation[k])), 1.0, 1e-12) << "sample " << k;
      // Its x-axis points at the centre.
      const Vector3 x = T.linear().col(0);
      EXPECT_LT((T.translation() + r * x - centre).norm(), 1e-15);
      EXPECT_LT((s.approach[k] - x).norm(), 1e-15);
      EXPECT_GE(s.orientation[k].w(), 0.0);
      at_pole += p == 0 ? 1 : 0;
      EXPECT_LT(theta, kPi - 0.1);  // the south pole is never sampled
    }
  }
  EXPECT_EQ(at_pole, 10);
}

TEST(SphereSampling, FibonacciFramesPointTheirZAxisAtTheCentre) {
  const SphereSampling spec{SamplingScheme::Fibonacci, 64, 3};
  const SphereOffsets s = sphere_offsets(spec);
  ASSERT_EQ(s.rotation.size(), 192U);
  for (std::size_t k = 0; k < s.rotation.size(); ++k) {
    const Eigen::Matrix3d& R = s.rotation[k];
    EXPECT_LT((R.transpose() * R - Eigen::Matrix3d::Identity()).norm(), 1e-12);
    EXPECT_NEAR(R.determinant(), 1.0, 1e-12);
    EXPECT_NEAR(s.direction[k].norm(), 1.0, 1e-12);
    EXPECT_LT((R.col(2) + s.direction[k]).norm(), 1e-12);  // z toward the centre
    EXPECT_LT((s.approach[k] - R.col(2)).norm(), 1e-15);
    EXPECT_NEAR(R.col(0).dot(s.direction[k]), 0.0, 1e-12);  // x tangential
    // The k-th rotation about z of point i.
    const std::size_t i = k / 3;
    const std::size_t j = k % 3;
    const Eigen::Matrix3d& R0 = s.rotation[3 * i];
    const double angle = std::atan2(R0.col(1).dot(R.col(0)), R0.col(0).dot(R.col(0)));
    EXPECT_NEAR(std::remainder(angle - 2.0 * kPi * static_cast<double>(j) / 3.0, 2.0 * kPi), 0.0,
                1e-12);
  }
}

TEST(SphereSampling, FibonacciPointsAreNearUniform) {
  const std::size_t n = 2000;
  const SphereOffsets s = sphere_offsets({SamplingScheme::Fibonacci, n, 1});
  // Every spherical cap of half-angle 30 deg holds close to its share of the points.
  const double cap_share = (1.0 - std::cos(kPi / 6)) / 2.0;
  std::mt19937_64 rng(3);
  std::normal_distribution<double> g;
  for (int trial = 0; trial < 50; ++trial) {
    const Vector3 axis = Vector3(g(rng), g(rng), g(rng)).normalized();
    std::size_t inside = 0;
    for (const Vector3& d : s.direction) {
      inside += d.dot(axis) >= std::cos(kPi / 6) ? 1U : 0U;
    }
    EXPECT_NEAR(static_cast<double>(inside), cap_share * n, 0.06 * cap_share * n);
  }
  // No two points much closer than the mean spacing.
  double closest = 10.0;
  for (std::size_t a = 0; a < n; a += 7) {
    for (std::size_t b = 0; b < n; ++b) {
      if (a != b) {
        closest = std::min(closest, (s.direction[a] - s.direction[b]).norm());
      }
    }
  }
  EXPECT_GT(closest, 0.5 * std::sqrt(4.0 * kPi / n));
}

TEST(SphereSampling, OffsetsAreDeterministic) {
  const SphereSampling spec{SamplingScheme::Fibonacci, 100, 2};
  const SphereOffsets a = sphere_offsets(spec);
  const SphereOffsets b = sphere_offsets(spec);
  for (std::size_t k = 0; k < a.rotation.size(); ++k) {
    EXPECT_EQ(a.rotation[k], b.rotation[k]);
    EXPECT_EQ(a.direction[k], b.direction[k]);
  }
}

TEST(SphereSampling, TextRoundTrips) {
  for (const char* text : {"reuleaux50", "fibonacci:64,rotations=1", "fibonacci:200,rotations=4"}) {
    EXPECT_EQ(to_string(parse_sampling(text)), text);
  }
  const SphereSampling s = parse_sampling("fibonacci:32");
  EXPECT_EQ(s.scheme, SamplingScheme::Fibonacci);
  EXPECT_EQ(s.points, 32U);
  EXPECT_EQ(s.rotations, 1U);
}

TEST(SphereSampling, BadTextIsNamed) {
  for (const char* text : {"grid", "fibonacci:", "fibonacci:x", "fibonacci:10,rot=2",
                           "fibonacci:10,rotations=", "fibonacci:-3"}) {
    EXPECT_THAT([&] { (void)parse_sampling(text); },
                ThrowsMessage<Error>(HasSubstr("unknown sampling '" + std::string(text) + "'")));
  }
  EXPECT_THAT([] { (void)parse_sampling("fibonacci:0"); },
              ThrowsMessage<Error>(HasSubstr("points must be 1..100000")));
  EXPECT_THAT([] { (void)parse_sampling("fibonacci:10,rotations=1000"); },
              ThrowsMessage<Error>(HasSubstr("rotations 1..360")));
}

}  // namespace
}  // namespace reuleaux
