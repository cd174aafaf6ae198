// SPDX-License-Identifier: BSD-3-Clause
// Hot paths must not allocate: this test binary counts every operator new call.

#include "reuleaux/robot/kinematics.hpp"

#include "support/planar.hpp"
#include "support/test_support.hpp"
#include <gtest/gtest.h>

#include <atomic>
#include <cstdlib>
#include <new>
#include <random>

namespace {
std::atomic<long> g_allocations{0};
}  // namespace

void* operator new(std::size_t size) {
  g_allocations.fetch_add(1, std::memory_order_relaxed);
  if (void* p = std::malloc(size == 0 ? 1 : size)) {
    return p;
  }
  throw std::bad_alloc();
}
void operator delete(void* p) noexcept { std::free(p); }
void operator delete(void* p, std::size_t /*size*/) noexcept { std::free(p); }

namespace reuleaux {
namespace {

TEST(NoAllocation, ForwardKinematicsJacobianAndLinkPoses) {
  const RobotModel model = test::planar_arm({0.5, 0.4, 0.3});
  const KinematicChain chain(model, {"base_link", "tip", Pose::Identity(), {}});
  KinematicsWorkspace ws(chain);
  Jacobian J(6, 3);
  std::vector<Pose> T_base_link(model.links().size());
  std::mt19937_64 rng(1);
  std::vector<JointVector> qs;
  for (int k = 0; k < 100; ++k) {
    qs.push_back(test::random_configuration(chain, rng));
  }
  const long before = g_allocations.load();
  double sink = 0.0;
  for (const JointVector& q : qs) {
    sink += forward_kinematics(chain, q, ws).translation().x();
    jacobian(chain, ws, J);
    link_poses(chain, ws, T_base_link);
    sink += J(0, 0) + T_base_link.back().translation().y();
  }
  EXPECT_EQ(g_allocations.load() - before, 0) << sink;
  // The counter itself works: an allocation is seen.
  const long probe = g_allocations.load();
  auto* p = new std::vector<double>(4);
  EXPECT_GT(g_allocations.load(), probe);
  delete p;
}

}  // namespace
}  // namespace reuleaux
