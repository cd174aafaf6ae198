// SPDX-License-Identifier: BSD-3-Clause
// Forward kinematics and Jacobian time per call on real robot descriptions.

#include "reuleaux/io/urdf_loader.hpp"
#include "reuleaux/robot/kinematics.hpp"

#include <benchmark/benchmark.h>

#include <filesystem>
#include <random>
#include <string>
#include <vector>

namespace {

using reuleaux::JointVector;
using reuleaux::KinematicChain;

struct Robot {
  const char* file;
  const char* base;
  const char* tip;
};

const Robot kUr5{"ur5/ur5.urdf", "base_link", "tool0"};
const Robot kPanda{"panda/panda.urdf", "panda_link0", "panda_hand_tcp"};

/// Loads the robot once per benchmark run; random in-limit configurations, seeded.
struct Fixture {
  explicit Fixture(const Robot& r)
      : model(
            reuleaux::io::load_urdf(std::filesystem::path(REULEAUX_SHARED_DIR) / "robots" / r.file)
                .model),
        chain(model, {r.base, r.tip, reuleaux::Pose::Identity(), {}}),
        ws(chain) {
    std::mt19937_64 rng(1);
    for (int k = 0; k < 1024; ++k) {
      JointVector q(static_cast<Eigen::Index>(chain.dof()));
      for (Eigen::Index i = 0; i < q.size(); ++i) {
        q[i] = std::uniform_real_distribution<double>(chain.lower_limits()[i],
                                                      chain.upper_limits()[i])(rng);
      }
      configurations.push_back(q);
    }
  }
  reuleaux::RobotModel model;
  KinematicChain chain;
  reuleaux::KinematicsWorkspace ws;
  std::vector<JointVector> configurations;
};

bool have_shared(benchmark::State& state) {
  if (!std::filesystem::is_directory(std::filesystem::path(REULEAUX_SHARED_DIR) / "robots")) {
    state.SkipWithError("../shared/robots not found");
    return false;
  }
  return true;
}

void forward_kinematics(benchmark::State& state, const Robot& robot) {
  if (!have_shared(state)) {
    return;
  }
  Fixture f(robot);
  std::size_t k = 0;
  for (auto _ : state) {
    benchmark::DoNotOptimize(
        reuleaux::forward_kinematics(f.chain, f.configurations[k++ & 1023U], f.ws));
  }
  state.SetItemsProcessed(state.iterations());
}

void fk_and_jacobian(benchmark::State& state, const Robot& robot) {
  if (!have_shared(state)) {
    return;
  }
  Fixture f(robot);
  reuleaux::Jacobian J(6, static_cast<Eigen::Index>(f.chain.dof()));
  std::size_t k = 0;
  for (auto _ : state) {
    reuleaux::forward_kinematics(f.chain, f.configurations[k++ & 1023U], f.ws);
    reuleaux::jacobian(f.chain, f.ws, J);
    benchmark::DoNotOptimize(J.data());
  }
  state.SetItemsProcessed(state.iterations());
}

BENCHMARK_CAPTURE(forward_kinematics, ur5, kUr5);
BENCHMARK_CAPTURE(forward_kinematics, panda, kPanda);
BENCHMARK_CAPTURE(fk_and_jacobian, ur5, kUr5);
BENCHMARK_CAPTURE(fk_and_jacobian, panda, kPanda);

}  // namespace

BENCHMARK_MAIN();
