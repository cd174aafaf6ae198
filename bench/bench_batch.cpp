// SPDX-License-Identifier: BSD-3-Clause
// Batches of forward and inverse kinematics in a plain C++ loop, the reference for the same
// batches through Python (bench/python_batch.py runs both on the same configurations).
//
// Robots: the UR5 (closed-form UR solver; its +-2 pi limits give every configuration dozens of
// equivalents, so its IK batch mostly stores solutions) and the KUKA KR6 R900-2 (OPW solver,
// up to 8 solutions). The configurations come from the raw float64 file REULEAUX_BATCH_Q + "_" +
// robot + ".bin" (N x 6, row major) when REULEAUX_BATCH_Q is set, else 10,000 seeded uniform
// ones within the limits (at most +-pi).

#include "reuleaux/pipeline/arm.hpp"
#include "reuleaux/robot/kinematics.hpp"

#include <benchmark/benchmark.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <random>
#include <string>
#include <vector>

namespace {

struct Batch {
  std::shared_ptr<const reuleaux::pipeline::Arm> arm;
  std::vector<double> q;  ///< row-major, dof per configuration
  std::vector<reuleaux::Pose> T;
  std::size_t count = 0;
};

struct Robot {
  const char* name;
  const char* file;  ///< below the shared robots folder
};

const Robot kUr5{"ur5", "ur5/ur5.urdf"};
const Robot kKr6{"kr6", "kuka_kr6r900_2/kuka_kr6r900_2.urdf"};

Batch load_batch(const Robot& robot) {
  reuleaux::pipeline::RobotRequest request;
  request.urdf = std::filesystem::path(REULEAUX_SHARED_DIR) / "robots" / robot.file;
  request.base_link = "base_link";
  request.tip_link = "tool0";
  reuleaux::pipeline::ArmOptions options;
  options.self_collision = false;
  Batch b;
  b.arm = reuleaux::pipeline::make_arm(request, options);
  const reuleaux::KinematicChain& chain = b.arm->chain();
  const std::size_t dof = chain.dof();
  if (const char* prefix = std::getenv("REULEAUX_BATCH_Q")) {
    std::ifstream in(std::string(prefix) + "_" + robot.name + ".bin", std::ios::binary);
    in.seekg(0, std::ios::end);
    const auto bytes = static_cast<std::size_t>(in.tellg());
    in.seekg(0);
    b.q.resize(bytes / sizeof(double));
    in.read(reinterpret_cast<char*>(b.q.data()), static_cast<std::streamsize>(bytes));
  } else {
    std::mt19937_64 rng(1);
    for (int k = 0; k < 10000; ++k) {
      for (std::size_t i = 0; i < dof; ++i) {
        const auto j = static_cast<Eigen::Index>(i);
        b.q.push_back(std::uniform_real_distribution<double>(
            std::max(chain.lower_limits()[j], -3.141592653589793),
            std::min(chain.upper_limits()[j], 3.141592653589793))(rng));
      }
    }
  }
  b.count = b.q.size() / dof;
  reuleaux::KinematicsWorkspace ws(chain);
  for (std::size_t k = 0; k < b.count; ++k) {
    b.T.push_back(
        reuleaux::forward_kinematics(chain,
                                     Eigen::Map<const reuleaux::JointVector>(
                                         b.q.data() + k * dof, static_cast<Eigen::Index>(dof)),
                                     ws));
  }
  return b;
}

bool have_shared(benchmark::State& state) {
  if (!std::filesystem::is_directory(std::filesystem::path(REULEAUX_SHARED_DIR) / "robots")) {
    state.SkipWithError("../shared/robots not found");
    return false;
  }
  return true;
}

/// FK of the whole batch into a row-major (N, 4, 4) buffer, as the Python module fills its array.
void BM_FkBatch(benchmark::State& state, const Robot& robot) {
  if (!have_shared(state)) {
    return;
  }
  const Batch b = load_batch(robot);
  const reuleaux::KinematicChain& chain = b.arm->chain();
  const auto dof = static_cast<Eigen::Index>(chain.dof());
  std::vector<double> out(16 * b.count);
  for (auto _ : state) {
    reuleaux::KinematicsWorkspace ws(chain);
    for (std::size_t k = 0; k < b.count; ++k) {
      Eigen::Map<Eigen::Matrix<double, 4, 4, Eigen::RowMajor>>(out.data() + 16 * k) =
          reuleaux::forward_kinematics(
              chain, Eigen::Map<const reuleaux::JointVector>(b.q.data() + k * chain.dof(), dof), ws)
              .matrix();
    }
    benchmark::DoNotOptimize(out.data());
  }
  state.counters["batch"] = static_cast<double>(b.count);
}

/// IK of the whole batch, every solution appended to one buffer, as the Python module stores
/// them.
void BM_IkBatch(benchmark::State& state, const Robot& robot) {
  if (!have_shared(state)) {
    return;
  }
  const Batch b = load_batch(robot);
  const reuleaux::IkSolver& solver = b.arm->solver();
  const std::size_t dof = b.arm->chain().dof();
  std::size_t solutions = 0;
  for (auto _ : state) {
    std::vector<double> out;
    const auto ws = solver.make_workspace();
    reuleaux::IkResult result;
    for (const reuleaux::Pose& T : b.T) {
      solver.solve(T, *ws, result);
      for (std::size_t k = 0; k < result.count; ++k) {
        const auto q = result.solution(k);
        out.insert(out.end(), q.data(), q.data() + dof);
      }
    }
    solutions = out.size() / dof;
    benchmark::DoNotOptimize(out.data());
  }
  state.counters["batch"] = static_cast<double>(b.count);
  state.counters["solutions"] = static_cast<double>(solutions);
}

}  // namespace

BENCHMARK_CAPTURE(BM_FkBatch, ur5, kUr5)->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_IkBatch, ur5, kUr5)->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_FkBatch, kr6, kKr6)->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_IkBatch, kr6, kKr6)->Unit(benchmark::kMillisecond);
BENCHMARK_MAIN();
