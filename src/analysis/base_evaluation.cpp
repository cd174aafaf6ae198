// SPDX-License-Identifier: BSD-3-Clause
#include "reuleaux/analysis/base_evaluation.hpp"

#include "reuleaux/analysis/path_move.hpp"
#include "reuleaux/core/error.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <string>

namespace reuleaux {

namespace {

bool finite(const Pose& T) { return T.matrix().allFinite(); }

// Yoshikawa's measure for any chain: the product of the Jacobian's singular values, i.e.
// sqrt(det(J J^T)) with 6 or more joints and sqrt(det(J^T J)) with fewer.
double manipulability_any(const Jacobian& J) {
  if (J.cols() >= 6) {
    return manipulability(J);
  }
  const double det = (J.transpose() * J).determinant();
  return det > 0.0 ? std::sqrt(det) : 0.0;
}

double wrap(double a) {
  const double two_pi = 2.0 * std::numbers::pi;
  a = std::fmod(a + std::numbers::pi, two_pi);
  if (a < 0.0) {
    a += two_pi;
  }
  return a - std::numbers::pi;
}

}  // namespace

void validate_problem(const PlacementProblem& problem) {
  if (problem.chain == nullptr) {
    throw Error("base placement: no kinematic chain given");
  }
  if (problem.ik == nullptr) {
    throw Error("base placement: no IK solver given");
  }
  if (problem.ik->dof() != problem.chain->dof()) {
    throw Error("base placement: the IK solver has " + std::to_string(problem.ik->dof()) +
                " joints but the chain has " + std::to_string(problem.chain->dof()));
  }
  if (problem.T_world_tasks.empty()) {
    throw Error("base placement: no task poses");
  }
  for (std::size_t i = 0; i < problem.T_world_tasks.size(); ++i) {
    if (!finite(problem.T_world_tasks[i])) {
      throw Error("base placement: task " + std::to_string(i) + " has a non-finite pose");
    }
  }
  if (!finite(problem.T_base_chainbase)) {
    throw Error("base placement: the mount transform is not finite");
  }
  for (const PlacementValidator* v : problem.validators) {
    if (v == nullptr) {
      throw Error("base placement: a validator is missing (null)");
    }
  }
  std::vector<char> taken(problem.T_world_tasks.size(), 0);
  for (const PathSpan& span : problem.paths) {
    const std::string name = "base placement: path '" + span.name + "'";
    if (span.count == 0) {
      throw Error(name + " has no sample");
    }
    if (span.first >= taken.size() || span.count > taken.size() - span.first) {
      throw Error(name + " runs past the " + std::to_string(taken.size()) + " tasks (tasks " +
                  std::to_string(span.first) + " to " +
                  std::to_string(span.first + span.count - 1) + ")");
    }
    for (std::size_t i = span.first; i < span.first + span.count; ++i) {
      if (taken[i] != 0) {
        throw Error(name + " shares task " + std::to_string(i) + " with another path");
      }
      taken[i] = 1;
    }
  }
  if (!problem.freedom.empty() && problem.freedom.size() != problem.T_world_tasks.size()) {
    throw Error("base placement: " + std::to_string(problem.freedom.size()) +
                " tool freedoms for " + std::to_string(problem.T_world_tasks.size()) + " tasks");
  }
  for (const ToolFreedom& t : problem.freedom) {
    if (t.any()) {
      (void)tool_alternatives(Pose::Identity(), t, problem.freedom_step_rad);  // throws if bad
    }
  }
  const PathFollowingOptions& f = problem.path_following;
  for (const auto& [value, what] : {std::pair{f.max_joint_step_rad, "joint step (rad)"},
                                    {f.max_joint_step_m, "joint step (m)"},
                                    {f.max_deviation_m, "deviation (m)"},
                                    {f.max_deviation_rad, "deviation (rad)"},
                                    {f.collision_step_rad, "collision step"}}) {
    if (!(value > 0.0) || !std::isfinite(value)) {
      throw Error(std::string("base placement: the path-following ") + what +
                  " must be positive and finite, not " + std::to_string(value));
    }
  }
}

EvaluationWorkspace::EvaluationWorkspace(const PlacementProblem& problem)
    : ik(problem.ik->make_workspace()),
      kinematics(*problem.chain),
      J(6, static_cast<Eigen::Index>(problem.chain->dof())) {
  for (const PlacementValidator* v : problem.validators) {
    validators.push_back(v->make_workspace());
  }
}

BaseEvaluation evaluate_base(const PlacementProblem& problem, const Pose& T_world_base,
                             const BaseEvaluationOptions& options, EvaluationWorkspace& ws,
                             bool keep_solutions, std::size_t stop_below_reached) {
  const KinematicChain& chain = *problem.chain;
  const auto dof = static_cast<Eigen::Index>(chain.dof());
  BaseEvaluation out;
  out.T_world_base = T_world_base;
  out.tasks.resize(problem.T_world_tasks.size());
  const Pose T_chainbase_world = (T_world_base * problem.T_base_chainbase).inverse();
  const double reach = chain.reach_radius() + 1e-9;
  double total = 0.0;         // of the task qualities
  double branch_total = 0.0;  // of the branch shares times the qualities
  const bool rank_only = !options.count_solutions && options.kind != TaskScoreKind::IkSolutions;
  const bool needs_equivalents = std::any_of(
      options.quality.terms.begin(), options.quality.terms.end(),
      [](const ScoreTerm& t) { return t.metric == SolutionMetric::JointLimitDistance; });

  // A search that stops at its first solution (numeric IK) goes on past configurations that
  // collide: a redundant arm may reach the task with another one of its self-motion. (Closed
  // forms return every solution and ignore the test.)
  if (problem.validators.empty() || problem.ik->closed_form()) {
    ws.result.accept = nullptr;
  } else {
    ws.result.accept = [&problem, &ws, T_world_base](const Eigen::Ref<const JointVector>& q) {
      for (std::size_t v = 0; v < problem.validators.size(); ++v) {
        if (!problem.validators[v]->is_valid(T_world_base, q, *ws.validators[v])) {
          return false;
        }
      }
      return true;
    };
  }
  const std::size_t task_count = problem.T_world_tasks.size();
  // A path's samples need every valid configuration, copies turned by 2 pi included: the
  // trajectory through them is chosen afterwards.
  ws.in_path.assign(task_count, 0);
  ws.path_configurations.resize(task_count);
  for (const PathSpan& span : problem.paths) {
    for (std::size_t i = span.first; i < span.first + span.count; ++i) {
      ws.in_path[i] = 1;
      ws.path_configurations[i].resize(dof, 0);
    }
  }
  for (std::size_t i = 0; i < task_count; ++i) {
    // i - reached tasks have failed: the rest cannot make up for them.
    if (task_count - (i - out.reached) < stop_below_reached) {
      break;
    }
    TaskReach& task = out.tasks[i];
    const Pose T_base_tool = T_chainbase_world * problem.T_world_tasks[i];
    if (T_base_tool.translation().norm() > reach) {
      continue;  // beyond any configuration: no need to ask the solver
    }
    // Equivalents q + 2 pi k are one physical configuration (same pose, same collisions, same
    // manipulability): unless a joint-limit score tells them apart, each is checked once and
    // counted with its equivalents.
    const bool on_path = ws.in_path[i] != 0;
    const bool rank_task = rank_only && !on_path;  // a path sample needs all its solutions
    ws.result.expand_equivalents = needs_equivalents;
    ws.pooled.reset(chain.dof());
    std::size_t equivalents = 0;
    ws.branches.clear();
    ws.ranked.clear();
    ws.unchecked.clear();
    // A valid solution k of quality `quality`: ranked, counted, and its branch noted.
    auto accept = [&](Eigen::Index k, double quality) {
      const auto q = ws.pooled.solution(static_cast<std::size_t>(k));
      ws.ranked.emplace_back(quality, k);
      equivalents += needs_equivalents ? 1U : count_equivalents(chain, q);
      JointVector w = q;
      for (Eigen::Index j = 0; j < dof; ++j) {
        if (chain.joints()[static_cast<std::size_t>(j)].type != JointType::Prismatic) {
          w[j] = wrap(w[j]);
        }
      }
      const bool is_new = std::none_of(ws.branches.begin(), ws.branches.end(), [&](const auto& b) {
        JointVector d = (b - w).cwiseAbs();
        for (Eigen::Index j = 0; j < dof; ++j) {
          d[j] = std::min(d[j], 2.0 * std::numbers::pi - d[j]);
        }
        return d.maxCoeff() <= 1e-6;
      });
      if (is_new) {
        ws.branches.push_back(std::move(w));
      }
    };
    auto valid = [&](const Eigen::Ref<const JointVector>& q) {
      for (std::size_t v = 0; v < problem.validators.size(); ++v) {
        if (!problem.validators[v]->is_valid(T_world_base, q, *ws.validators[v])) {
          return false;
        }
      }
      return true;
    };
    // A task whose tool may turn or tilt is solved for each allowed orientation; their
    // solutions are pooled.
    const bool free = !problem.freedom.empty() && problem.freedom[i].any();
    if (free) {
      ws.alternatives =
          tool_alternatives(problem.T_world_tasks[i], problem.freedom[i], problem.freedom_step_rad);
    }
    const std::size_t alternatives = free ? ws.alternatives.size() : 1;
    for (std::size_t alt = 0; alt < alternatives; ++alt) {
      const Pose T_base_alt = free ? Pose(T_chainbase_world * ws.alternatives[alt]) : T_base_tool;
      problem.ik->solve(T_base_alt, *ws.ik, ws.result);
      for (std::size_t r = 0; r < ws.result.count; ++r) {
        const auto q_solved = ws.result.solution(r);
        if (!chain.within_limits(q_solved, 1e-9)) {
          continue;
        }
        // Trust no solver blindly: the solution must reproduce the task pose.
        const Pose T_fk = forward_kinematics(chain, q_solved, ws.kinematics);
        const double dp = (T_fk.translation() - T_base_alt.translation()).norm();
        const double dr =
            Eigen::AngleAxisd(T_fk.linear().transpose() * T_base_alt.linear()).angle();
        if (!(dp <= options.fk_tolerance_m) || !(std::abs(dr) <= options.fk_tolerance_rad)) {
          continue;
        }
        if (!rank_task && !valid(q_solved)) {
          continue;
        }
        ws.pooled.push(q_solved);
        const std::size_t k = ws.pooled.count - 1;
        const auto q = ws.pooled.solution(k);
        ws.term_values.clear();
        for (const ScoreTerm& term : options.quality.terms) {
          if (term.metric == SolutionMetric::Manipulability) {
            jacobian(chain, ws.kinematics, ws.J);
            ws.term_values.push_back(manipulability_any(ws.J));
          } else {
            ws.term_values.push_back(
                joint_limit_distance(q, chain.lower_limits(), chain.upper_limits()));
          }
        }
        const double quality = combine_scores(ws.term_values, options.quality);
        if (rank_task) {
          ws.unchecked.emplace_back(quality, static_cast<Eigen::Index>(k));
        } else {
          accept(static_cast<Eigen::Index>(k), quality);
        }
      }
    }
    if (rank_task) {
      // Best quality first; the first valid solution is the task's best.
      std::stable_sort(ws.unchecked.begin(), ws.unchecked.end(),
                       [](const auto& a, const auto& b) { return a.first > b.first; });
      for (const auto& [quality, k] : ws.unchecked) {
        if (valid(ws.pooled.solution(static_cast<std::size_t>(k)))) {
          accept(k, quality);
          break;
        }
      }
    }
    if (ws.ranked.empty()) {
      continue;
    }
    std::stable_sort(ws.ranked.begin(), ws.ranked.end(),
                     [](const auto& a, const auto& b) { return a.first > b.first; });
    task.reached = true;
    task.solution_count = equivalents;
    task.branch_count = ws.branches.size();
    task.quality = ws.ranked.front().first;
    if (keep_solutions) {
      task.solutions.resize(dof, static_cast<Eigen::Index>(ws.ranked.size()));
      for (std::size_t r = 0; r < ws.ranked.size(); ++r) {
        task.solutions.col(static_cast<Eigen::Index>(r)) =
            ws.pooled.solutions.col(ws.ranked[r].second);
      }
    }
    if (on_path) {
      Eigen::MatrixXd& kept = ws.path_configurations[i];
      kept.resize(dof, static_cast<Eigen::Index>(ws.ranked.size()));
      for (std::size_t r = 0; r < ws.ranked.size(); ++r) {
        kept.col(static_cast<Eigen::Index>(r)) = ws.pooled.solutions.col(ws.ranked[r].second);
      }
    }
    ++out.reached;
  }
  // Paths: their samples count as far as one trajectory follows them.
  // A trajectory may pass through any 2 pi copy of a revolute joint's solution within its
  // limits (the same pose, the same collisions).
  ws.path_step.resize(dof);
  ws.path_joints.periodic.assign(chain.dof(), 0);
  ws.path_joints.lower = chain.lower_limits();
  ws.path_joints.upper = chain.upper_limits();
  for (Eigen::Index j = 0; j < dof; ++j) {
    const bool prismatic = chain.joints()[static_cast<std::size_t>(j)].type == JointType::Prismatic;
    ws.path_step[j] = prismatic ? problem.path_following.max_joint_step_m
                                : problem.path_following.max_joint_step_rad;
    ws.path_joints.periodic[static_cast<std::size_t>(j)] = prismatic ? 0 : 1;
  }
  for (const PathSpan& span : problem.paths) {
    ws.span_configurations.resize(span.count);
    for (std::size_t s = 0; s < span.count; ++s) {
      std::swap(ws.span_configurations[s], ws.path_configurations[span.first + s]);
    }
    const auto check = [&](std::size_t k, const JointVector& from, const JointVector& to) {
      const std::size_t a = span.first + k - 1;
      const bool turns =
          !problem.freedom.empty() && (problem.freedom[a].any() || problem.freedom[a + 1].any());
      return check_path_move(problem, T_world_base, T_chainbase_world * problem.T_world_tasks[a],
                             T_chainbase_world * problem.T_world_tasks[a + 1], from, to, ws,
                             !turns);
    };
    PathReach path = follow_configurations(ws.span_configurations, ws.path_step, check,
                                           keep_solutions, 4, &ws.path_joints);
    for (std::size_t s = path.followed_samples; s < span.count; ++s) {
      TaskReach& task = out.tasks[span.first + s];
      if (task.reached) {
        task = TaskReach{};
        --out.reached;
      }
    }
    out.paths.push_back(std::move(path));
  }
  for (const TaskReach& task : out.tasks) {
    if (!task.reached) {
      continue;
    }
    out.total_solutions += task.solution_count;
    total += task.quality;
    branch_total += static_cast<double>(std::min(task.branch_count, options.max_branches)) /
                    static_cast<double>(std::max<std::size_t>(1, options.max_branches)) *
                    task.quality;
  }
  const double tasks = static_cast<double>(std::max<std::size_t>(1, out.tasks.size()));
  out.score = 100.0 * total / tasks;
  out.branch_score = 100.0 * branch_total / tasks;
  return out;
}

bool better_base(const BaseEvaluation& a, const BaseEvaluation& b, TaskScoreKind kind) noexcept {
  constexpr double kEps = 1e-9;
  if (kind == TaskScoreKind::IkSolutions) {
    if (std::abs(a.branch_score - b.branch_score) > kEps) {
      return a.branch_score > b.branch_score;
    }
    if (a.reached != b.reached) {
      return a.reached > b.reached;
    }
    return a.score > b.score + kEps;
  }
  if (a.reached != b.reached) {
    return a.reached > b.reached;
  }
  return a.score > b.score + kEps;
}

}  // namespace reuleaux
