// SPDX-License-Identifier: BSD-3-Clause
// Hot paths must not allocate: this test binary counts every operator new call.

#include "reuleaux/io/urdf_loader.hpp"
#include "reuleaux/robot/ik_factory.hpp"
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

/// Solves FK poses of random configurations with the given solver; after one warm-up round,
/// the solves must not allocate.
void expect_solves_do_not_allocate(const std::string& urdf, const std::string& base,
                                   const std::string& tip, const std::string& spec) {
  const RobotModel model = io::load_urdf(urdf).model;
  const KinematicChain chain(model, {base, tip, Pose::Identity(), {}});
  const auto solver = make_ik_solver(chain, spec);
  const auto ws = solver->make_workspace();
  KinematicsWorkspace fk(chain);
  std::mt19937_64 rng(4);
  std::vector<Pose> targets;
  for (int k = 0; k < 50; ++k) {
    targets.push_back(forward_kinematics(chain, test::random_configuration(chain, rng), fk));
  }
  IkResult result;
  for (const Pose& T : targets) {
    solver->solve(T, *ws, result);
  }
  const long before = g_allocations.load();
  std::size_t solved = 0;
  for (const Pose& T : targets) {
    solver->solve(T, *ws, result);
    solved += result.count > 0 ? 1U : 0U;
  }
  EXPECT_EQ(g_allocations.load() - before, 0) << spec << " on " << urdf;
  EXPECT_GT(solved, 45U);
}

TEST(NoAllocation, NumericSolve) {
  expect_solves_do_not_allocate(test::bundled("robots/arm7/arm7.urdf"), "arm7_link_0",
                                "arm7_link_ee", "numeric");
}

}  // namespace
}  // namespace reuleaux
