// SPDX-License-Identifier: BSD-3-Clause
// Numeric IK: time per solve and success rate on random reachable poses (FK of random in-limit
// configurations), on reachable poses of configurations with joints at their limits, time on
// unreachable poses, and Orocos KDL's position solvers on the same
// poses as a baseline. Arms the shoulder solver fits (spherical shoulder, joint 7 swept: Panda,
// iiwa) are also timed with it on the same sets. Each benchmark runs exactly once over its pose
// set, so the "success" counter is the fraction of that set solved.

#include "reuleaux/io/urdf_loader.hpp"
#include "reuleaux/robot/ik_numeric.hpp"
#include "reuleaux/robot/ik_shoulder.hpp"
#include "reuleaux/robot/kinematics.hpp"

#include <benchmark/benchmark.h>
#include <kdl/chain.hpp>
#include <kdl/chainfksolverpos_recursive.hpp>
#include <kdl/chainiksolverpos_lma.hpp>
#include <kdl/chainiksolverpos_nr_jl.hpp>
#include <kdl/chainiksolvervel_pinv.hpp>

#include <cmath>
#include <filesystem>
#include <memory>
#include <numbers>
#include <random>
#include <string>
#include <vector>

namespace {

using reuleaux::IkResult;
using reuleaux::IkStatus;
using reuleaux::JointVector;
using reuleaux::KinematicChain;
using reuleaux::Pose;

constexpr int kPoses = 2000;

struct Problem {
  std::string name;
  std::unique_ptr<KinematicChain> chain;
  std::unique_ptr<reuleaux::IkSolver> solver;
  std::unique_ptr<reuleaux::IkSolver> shoulder;  ///< when the chain fits it, else null
  std::vector<Pose> reachable;
  std::vector<Pose> some_at_limits;  ///< FK of configurations with about half the joints at limits
  std::vector<Pose> all_at_limits;   ///< FK of configurations with every bounded joint at a limit
  std::vector<Pose> far;             ///< beyond the reach bound: rejected at once
  std::vector<Pose> hard;            ///< random poses near the reach bound: mostly unreachable
};

Pose random_rotation(std::mt19937_64& rng) {
  std::normal_distribution<double> n(0.0, 1.0);
  Eigen::Quaterniond q(n(rng), n(rng), n(rng), n(rng));
  q.normalize();
  Pose T = Pose::Identity();
  T.linear() = q.toRotationMatrix();
  return T;
}

std::unique_ptr<Problem> make_problem(const std::string& name, const std::filesystem::path& urdf,
                                      const std::string& base, const std::string& tip) {
  auto p = std::make_unique<Problem>();
  p->name = name;
  const reuleaux::RobotModel model = reuleaux::io::load_urdf(urdf).model;
  p->chain = std::make_unique<KinematicChain>(
      model, reuleaux::ChainOptions{base, tip, Pose::Identity(), {}});
  p->solver = reuleaux::make_numeric_solver(*p->chain);
  if (reuleaux::check_shoulder_fit(*p->chain).fits) {
    p->shoulder = reuleaux::make_shoulder_solver(*p->chain);
  }
  const double reach = reuleaux::numeric_reach_bound(*p->chain);
  const reuleaux::Vector3 centre = p->chain->fixed_transforms().front().translation();
  reuleaux::KinematicsWorkspace kin(*p->chain);
  std::mt19937_64 rng(2024);
  std::mt19937_64 limit_rng(7);  // apart, so the other sets stay as they were
  for (int k = 0; k < kPoses; ++k) {
    JointVector q(static_cast<Eigen::Index>(p->chain->dof()));
    for (Eigen::Index i = 0; i < q.size(); ++i) {
      std::uniform_real_distribution<double> u(p->chain->lower_limits()[i],
                                               p->chain->upper_limits()[i]);
      q[i] = u(rng);
    }
    p->reachable.push_back(reuleaux::forward_kinematics(*p->chain, q, kin));
    // The same configuration with joints moved to a limit (lower or upper at random): each
    // joint with probability 1/2, then all of them. Continuous joints have no limit to sit at.
    for (const double probability : {0.5, 1.0}) {
      JointVector q_limit = q;
      std::uniform_real_distribution<double> u(0.0, 1.0);
      for (Eigen::Index i = 0; i < q.size(); ++i) {
        const bool bounded =
            p->chain->joints()[static_cast<std::size_t>(i)].type != reuleaux::JointType::Continuous;
        const bool at_limit = u(limit_rng) < probability;
        const bool upper = u(limit_rng) < 0.5;
        if (bounded && at_limit) {
          q_limit[i] = upper ? p->chain->upper_limits()[i] : p->chain->lower_limits()[i];
        }
      }
      (probability < 1.0 ? p->some_at_limits : p->all_at_limits)
          .push_back(reuleaux::forward_kinematics(*p->chain, q_limit, kin));
    }
    for (double scale : {1.5, 0.95}) {
      Pose T = random_rotation(rng);
      const reuleaux::Vector3 dir = random_rotation(rng).linear().col(0);
      T.translation() = centre + scale * reach * dir;
      (scale > 1.0 ? p->far : p->hard).push_back(T);
    }
  }
  return p;
}

std::vector<std::unique_ptr<Problem>> make_problems() {
  std::vector<std::unique_ptr<Problem>> problems;
  const std::filesystem::path shared = std::filesystem::path(REULEAUX_SHARED_DIR) / "robots";
  const std::filesystem::path data = std::filesystem::path(REULEAUX_DATA_DIR) / "robots";
  struct Case {
    const char* name;
    std::filesystem::path urdf;
    const char* base;
    const char* tip;
  };
  const std::vector<Case> cases{
      {"panda", shared / "panda/panda.urdf", "panda_link0", "panda_link8"},
      {"iiwa14", shared / "iiwa14/iiwa14.urdf", "iiwa_link_0", "iiwa_link_ee"},
      {"ur5", shared / "ur5/ur5.urdf", "base_link", "tool0"},
      {"fetch_arm", shared / "fetch/fetch.urdf", "torso_lift_link", "gripper_link"},
      {"pr2_arm", shared / "pr2/pr2.urdf", "torso_lift_link", "r_wrist_roll_link"},
      {"arm7", data / "arm7/arm7.urdf", "arm7_link_0", "arm7_link_ee"},
  };
  for (const Case& c : cases) {
    if (std::filesystem::exists(c.urdf)) {
      problems.push_back(make_problem(c.name, c.urdf, c.base, c.tip));
    }
  }
  return problems;
}

void bm_solver(benchmark::State& state, const reuleaux::IkSolver* solver,
               const std::vector<Pose>* poses) {
  const auto ws = solver->make_workspace();
  IkResult result;
  std::size_t k = 0;
  std::size_t solved = 0;
  for (auto _ : state) {
    solver->solve((*poses)[k % poses->size()], *ws, result);
    solved += result.status == IkStatus::Solved ? 1U : 0U;
    ++k;
    benchmark::DoNotOptimize(result.count);
  }
  state.counters["success"] = static_cast<double>(solved) / static_cast<double>(k);
}

// ---- KDL baseline ----------------------------------------------------------------------------

KDL::Frame to_kdl(const Pose& T) {
  const Eigen::Matrix3d& R = T.linear();
  return {KDL::Rotation(R(0, 0), R(0, 1), R(0, 2), R(1, 0), R(1, 1), R(1, 2), R(2, 0), R(2, 1),
                        R(2, 2)),
          KDL::Vector(T.translation().x(), T.translation().y(), T.translation().z())};
}

/// The same kinematics as a KDL chain: F_0, then per joint its motion followed by F_i.
KDL::Chain to_kdl(const KinematicChain& chain) {
  KDL::Chain k;
  const std::vector<Pose>& fixed = chain.fixed_transforms();
  k.addSegment(KDL::Segment("base", KDL::Joint(KDL::Joint::None), to_kdl(fixed[0])));
  for (std::size_t i = 0; i < chain.dof(); ++i) {
    const reuleaux::ChainJoint& j = chain.joints()[i];
    const KDL::Vector axis(j.axis.x(), j.axis.y(), j.axis.z());
    const auto type =
        j.type == reuleaux::JointType::Prismatic ? KDL::Joint::TransAxis : KDL::Joint::RotAxis;
    k.addSegment(KDL::Segment(chain.joint_names()[i],
                              KDL::Joint(chain.joint_names()[i], KDL::Vector::Zero(), axis, type),
                              to_kdl(fixed[i + 1])));
  }
  return k;
}

/// KDL's answer counts when it reproduces the pose (1e-4 m / rad) within our limits (revolute
/// joints may be shifted by 2 pi).
bool kdl_solution_ok(const Problem& p, const KDL::JntArray& q_kdl, const Pose& target,
                     reuleaux::KinematicsWorkspace& kin) {
  JointVector q = q_kdl.data;
  for (Eigen::Index i = 0; i < q.size(); ++i) {
    const double lo = p.chain->lower_limits()[i];
    const double hi = p.chain->upper_limits()[i];
    if (p.chain->joints()[static_cast<std::size_t>(i)].type != reuleaux::JointType::Prismatic) {
      q[i] += 2.0 * std::numbers::pi * std::ceil((lo - q[i]) / (2.0 * std::numbers::pi));
    }
    if (q[i] < lo - 1e-9 || q[i] > hi + 1e-9) {
      return false;
    }
  }
  const Pose T = reuleaux::forward_kinematics(*p.chain, q, kin);
  const double dr = Eigen::AngleAxisd(T.linear().transpose() * target.linear()).angle();
  return (T.translation() - target.translation()).norm() < 1e-4 && std::abs(dr) < 1e-4;
}

void bm_kdl_lma(benchmark::State& state, const Problem* p) {
  const KDL::Chain chain = to_kdl(*p->chain);
  KDL::ChainIkSolverPos_LMA ik(chain);
  const JointVector mid = (p->chain->lower_limits() + p->chain->upper_limits()) / 2.0;
  KDL::JntArray seed(chain.getNrOfJoints());
  seed.data = mid;
  KDL::JntArray out(chain.getNrOfJoints());
  reuleaux::KinematicsWorkspace kin(*p->chain);
  std::size_t k = 0;
  std::size_t solved = 0;
  for (auto _ : state) {
    const Pose& target = p->reachable[k % p->reachable.size()];
    const int rc = ik.CartToJnt(seed, to_kdl(target), out);
    state.PauseTiming();
    solved += rc >= 0 && kdl_solution_ok(*p, out, target, kin) ? 1U : 0U;
    state.ResumeTiming();
    ++k;
  }
  state.counters["success"] = static_cast<double>(solved) / static_cast<double>(k);
}

/// KDL's joint-limited Newton-Raphson, restarted from up to 20 seeds (mid-range, then random).
void bm_kdl_nr_jl(benchmark::State& state, const Problem* p) {
  const KDL::Chain chain = to_kdl(*p->chain);
  const unsigned n = chain.getNrOfJoints();
  KDL::JntArray q_min(n);
  KDL::JntArray q_max(n);
  q_min.data = p->chain->lower_limits();
  q_max.data = p->chain->upper_limits();
  KDL::ChainFkSolverPos_recursive fk(chain);
  KDL::ChainIkSolverVel_pinv vel(chain);
  KDL::ChainIkSolverPos_NR_JL ik(chain, q_min, q_max, fk, vel, 100, 1e-6);
  KDL::JntArray seed(n);
  KDL::JntArray out(n);
  reuleaux::KinematicsWorkspace kin(*p->chain);
  std::size_t k = 0;
  std::size_t solved = 0;
  for (auto _ : state) {
    const Pose& target = p->reachable[k % p->reachable.size()];
    std::mt19937_64 rng(k);
    bool ok = false;
    for (int attempt = 0; attempt < 20 && !ok; ++attempt) {
      for (unsigned i = 0; i < n; ++i) {
        const double lo = q_min(i);
        const double hi = q_max(i);
        seed(i) =
            attempt == 0 ? (lo + hi) / 2.0 : std::uniform_real_distribution<double>(lo, hi)(rng);
      }
      ok = ik.CartToJnt(seed, to_kdl(target), out) >= 0 && kdl_solution_ok(*p, out, target, kin);
    }
    solved += ok ? 1U : 0U;
    ++k;
  }
  state.counters["success"] = static_cast<double>(solved) / static_cast<double>(k);
}

}  // namespace

int main(int argc, char** argv) {
  const std::vector<std::unique_ptr<Problem>> problems = make_problems();
  for (const auto& p : problems) {
    const auto n = static_cast<benchmark::IterationCount>(p->reachable.size());
    benchmark::RegisterBenchmark(("numeric_ik/" + p->name + "/reachable").c_str(), bm_solver,
                                 p->solver.get(), &p->reachable)
        ->Iterations(n)
        ->Unit(benchmark::kMicrosecond);
    benchmark::RegisterBenchmark(("numeric_ik/" + p->name + "/some_at_limits").c_str(), bm_solver,
                                 p->solver.get(), &p->some_at_limits)
        ->Iterations(n)
        ->Unit(benchmark::kMicrosecond);
    benchmark::RegisterBenchmark(("numeric_ik/" + p->name + "/all_at_limits").c_str(), bm_solver,
                                 p->solver.get(), &p->all_at_limits)
        ->Iterations(n)
        ->Unit(benchmark::kMicrosecond);
    benchmark::RegisterBenchmark(("numeric_ik/" + p->name + "/unreachable_far").c_str(), bm_solver,
                                 p->solver.get(), &p->far)
        ->Iterations(n)
        ->Unit(benchmark::kMicrosecond);
    benchmark::RegisterBenchmark(("numeric_ik/" + p->name + "/near_reach_bound").c_str(), bm_solver,
                                 p->solver.get(), &p->hard)
        ->Iterations(n)
        ->Unit(benchmark::kMicrosecond);
    if (p->shoulder) {
      const std::vector<std::pair<const char*, const std::vector<Pose>*>> sets{
          {"reachable", &p->reachable},
          {"some_at_limits", &p->some_at_limits},
          {"all_at_limits", &p->all_at_limits},
          {"near_reach_bound", &p->hard}};
      for (const auto& [set, poses] : sets) {
        benchmark::RegisterBenchmark(("shoulder_ik/" + p->name + "/" + set).c_str(), bm_solver,
                                     p->shoulder.get(), poses)
            ->Iterations(n)
            ->Unit(benchmark::kMicrosecond);
      }
    }
    benchmark::RegisterBenchmark(("kdl_lma/" + p->name + "/reachable").c_str(), bm_kdl_lma, p.get())
        ->Iterations(n)
        ->Unit(benchmark::kMicrosecond);
    benchmark::RegisterBenchmark(("kdl_nr_jl_restarts/" + p->name + "/reachable").c_str(),
                                 bm_kdl_nr_jl, p.get())
        ->Iterations(n)
        ->Unit(benchmark::kMicrosecond);
  }
  benchmark::Initialize(&argc, argv);
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return 0;
}
