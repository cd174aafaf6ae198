// SPDX-License-Identifier: BSD-3-Clause
#include "reuleaux/analysis/base_placement.hpp"

#include "reuleaux/core/error.hpp"
#include "reuleaux/core/map4d_union.hpp"
#include "reuleaux/core/parallel.hpp"
#include "reuleaux/robot/reach.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>
#include <memory>
#include <numbers>
#include <optional>
#include <string>

namespace reuleaux {

std::string_view to_string(PlacementMethod method) noexcept {
  switch (method) {
    case PlacementMethod::Pca:
      return "pca";
    case PlacementMethod::GraspReachability:
      return "grasp-reachability";
    case PlacementMethod::IkSolution:
      return "ik-solution";
    case PlacementMethod::Vertical:
      return "vertical";
    case PlacementMethod::User:
      return "user";
  }
  return "?";
}

std::optional<PlacementMethod> parse_placement_method(std::string_view name) noexcept {
  for (const PlacementMethod m :
       {PlacementMethod::Pca, PlacementMethod::GraspReachability, PlacementMethod::IkSolution,
        PlacementMethod::Vertical, PlacementMethod::User}) {
    if (to_string(m) == name) {
      return m;
    }
  }
  return std::nullopt;
}

namespace {

// Thrown when PlacementOptions::cancel is seen, caught by place_base (which returns a result
// marked cancelled): it unwinds the nested search stages without a status check after each.
struct SearchCancelled {};

// One evaluation workspace per worker thread, shared by every stage of a placement run (a
// workspace depends on the chain, solver and validators, not on the tasks).
struct Workers {
  std::size_t count = 1;
  std::vector<std::unique_ptr<EvaluationWorkspace>> ws;
  const std::atomic<bool>* cancel = nullptr;
  /// A loop over these workers taking `chunk` items at a time.
  [[nodiscard]] ParallelOptions loop(std::size_t chunk) const {
    return ParallelOptions{.threads = count, .chunk = chunk, .cancel = cancel};
  }
  [[nodiscard]] bool cancelled() const noexcept {
    return cancel != nullptr && cancel->load(std::memory_order_relaxed);
  }
  void throw_if_cancelled() const {
    if (cancelled()) {
      throw SearchCancelled{};
    }
  }
};

struct Search {
  const PlacementOptions* options = nullptr;
  /// How the search ranks bases (count_solutions off: see BaseEvaluationOptions), and how the
  /// bases it returns are evaluated.
  BaseEvaluationOptions evaluation;
  BaseEvaluationOptions exact;
  Workers* workers = nullptr;
  const UnionMapSource* source = nullptr;  // the inverse map, prepared (not for User)
  std::size_t evaluated = 0;
  double resolution = 0.0;  // of the union map (for the refinement step)
  std::size_t widened = 0;  // bases sampled around the tasks (widen_search)
};

std::vector<BaseEvaluation> evaluate_all(const PlacementProblem& problem,
                                         const std::vector<Pose>& bases, Search& s,
                                         bool keep_solutions = false) {
  std::vector<BaseEvaluation> out(bases.size());
  parallel_for(bases.size(), s.workers->loop(4), [&](std::size_t w, std::size_t i) {
    out[i] = evaluate_base(problem, bases[i], keep_solutions ? s.exact : s.evaluation,
                           *s.workers->ws[w], keep_solutions);
  });
  s.workers->throw_if_cancelled();
  s.evaluated += bases.size();
  return out;
}

double circular_mean_yaw(const UnionVoxel& voxel) {
  double c = 0.0;
  double sn = 0.0;
  for (const UnionCandidate& cand : voxel.candidates) {
    const double yaw = yaw_of(cand.orientation.toRotationMatrix());
    c += std::cos(yaw);
    sn += std::sin(yaw);
  }
  return std::atan2(sn, c);
}

bool allowed(const Pose& T, const PlacementOptions& opt) {
  return opt.region.contains(T.translation()) && opt.region.contains_yaw(yaw_of(T.linear()));
}

// The sampling of the widened search: the box of the task positions grown by the arm's reach
// and its mount's offset (x, y; and z but for a floor), stepped so that it holds at most about
// kWidenedPositions positions.
constexpr double kWidenedPositions = 1500.0;
constexpr std::size_t kWidenedYaws = 8;

struct WidenedBox {
  Vector3 lo = Vector3::Zero();
  Vector3 hi = Vector3::Zero();
  int dims = 3;
};

WidenedBox widened_box(const PlacementProblem& problem, const PlacementOptions& opt) {
  const double reach =
      workspace_reach(*problem.chain) + problem.T_base_chainbase.translation().norm();
  WidenedBox b;
  b.dims = opt.method == PlacementMethod::Vertical ? 2 : 3;
  b.lo = b.hi = problem.T_world_tasks.front().translation();
  for (const Pose& T : problem.T_world_tasks) {
    b.lo = b.lo.cwiseMin(T.translation());
    b.hi = b.hi.cwiseMax(T.translation());
  }
  b.lo -= Vector3::Constant(reach);
  b.hi += Vector3::Constant(reach);
  b.lo = b.lo.cwiseMax(opt.region.lower);
  b.hi = b.hi.cwiseMin(opt.region.upper);
  return b;
}

double widened_step(const PlacementProblem& problem, const PlacementOptions& opt) {
  const WidenedBox b = widened_box(problem, opt);
  double volume = 1.0;
  for (int a = 0; a < b.dims; ++a) {
    volume *= std::max(b.hi[a] - b.lo[a], 1e-3);
  }
  return std::max(0.02, std::pow(volume / kWidenedPositions, 1.0 / b.dims));
}

// Upright bases on a grid over the widened box (on the floor for the vertical method), each at
// kWidenedYaws headings and facing the tasks' centre, within the region and its yaws.
std::vector<Pose> widened_bases(const PlacementProblem& problem, const PlacementOptions& opt) {
  const WidenedBox b = widened_box(problem, opt);
  const double step = widened_step(problem, opt);
  Vector3 centre = Vector3::Zero();
  for (const Pose& T : problem.T_world_tasks) {
    centre += T.translation() / static_cast<double>(problem.T_world_tasks.size());
  }
  const auto cells = [&](int a) {
    return a < b.dims ? static_cast<int>(std::floor((b.hi[a] - b.lo[a]) / step)) + 1 : 1;
  };
  std::vector<Pose> bases;
  for (int i = 0; i < cells(0); ++i) {
    for (int j = 0; j < cells(1); ++j) {
      for (int k = 0; k < cells(2); ++k) {
        const double x = b.lo.x() + (i + 0.5) * step;
        const double y = b.lo.y() + (j + 0.5) * step;
        const double z = b.dims == 2 ? opt.floor_z_m : b.lo.z() + (k + 0.5) * step;
        std::vector<double> yaws{std::atan2(centre.y() - y, centre.x() - x)};
        for (std::size_t n = 0; n < kWidenedYaws; ++n) {
          yaws.push_back(-std::numbers::pi + 2.0 * std::numbers::pi * static_cast<double>(n) /
                                                 static_cast<double>(kWidenedYaws));
        }
        for (const double yaw : yaws) {
          const Pose T = upright_pose(x, y, z, yaw);
          if (allowed(T, opt)) {
            bases.push_back(T);
          }
        }
      }
    }
  }
  return bases;
}

// The method's pool of evaluated bases, best first, one per union-map voxel (or per user base).
// How far (rad, in [0, pi]) the heading of a base (its x axis about the world z axis) turns
// away from the direction to `target`: ties between bases are broken toward facing the tasks.
double heading_off(const Pose& T_world_base, const Vector3& target) {
  const Vector3 d = target - T_world_base.translation();
  if (d.head<2>().norm() < 1e-9) {
    return 0.0;
  }
  const double off = std::atan2(d.y(), d.x()) - yaw_of(T_world_base.linear());
  return std::abs(std::remainder(off, 2.0 * std::numbers::pi));
}

std::vector<BaseEvaluation> search(const PlacementProblem& problem, Search& s,
                                   UnionMapSummary* summary) {
  const PlacementOptions& opt = *s.options;
  std::vector<BaseEvaluation> pool;
  if (opt.method == PlacementMethod::User) {
    pool = evaluate_all(problem, opt.user_bases, s);
  } else {
    UnionMapOptions umo = union_map_options(problem, opt);
    umo.list_cells = opt.union_cells && summary != nullptr;
    const std::vector<Pose> poses = union_map_poses(problem);
    UnionMap um = opt.map4d != nullptr ? build_union_map4d(poses, *opt.map4d, umo)
                                       : build_union_map(poses, *s.source, umo);
    s.workers->throw_if_cancelled();
    s.resolution = um.resolution_m;
    if (summary != nullptr) {
      summary->resolution_m = um.resolution_m;
      summary->candidates = um.candidate_count;
      summary->occupied_voxels = um.occupied_voxels;
      summary->kept_voxels = um.voxels.size();
      summary->best_voxel_tasks = um.voxels.empty() ? 0 : um.voxels.front().tasks.size();
      summary->cells = std::move(um.cells);
    }

    std::vector<Pose> bases;
    std::vector<std::size_t> group;  // voxel of each base
    for (std::size_t v = 0; v < um.voxels.size(); ++v) {
      const UnionVoxel& vox = um.voxels[v];
      switch (opt.method) {
        case PlacementMethod::Pca: {
          std::vector<Eigen::Quaterniond> q;
          q.reserve(vox.candidates.size());
          Vector3 mean = Vector3::Zero();
          for (const UnionCandidate& c : vox.candidates) {
            q.push_back(c.orientation);
            mean += c.position;
          }
          mean /= static_cast<double>(std::max<std::size_t>(1, vox.candidates.size()));
          Pose T = Pose::Identity();
          T.linear() = average_orientation(q).toRotationMatrix();
          T.translation() = opt.pca_candidate_mean ? mean : vox.centre;
          bases.push_back(T);
          group.push_back(v);
          break;
        }
        case PlacementMethod::GraspReachability:
        case PlacementMethod::IkSolution: {
          const std::size_t n = vox.candidates.size();
          const std::size_t take = std::min(n, std::max<std::size_t>(1, opt.candidates_per_voxel));
          for (std::size_t k = 0; k < take; ++k) {
            bases.push_back(vox.candidates[k * n / take].pose());
            group.push_back(v);
          }
          break;
        }
        case PlacementMethod::Vertical: {
          const double two_pi = 2.0 * std::numbers::pi;
          const bool full = opt.region.full_yaw();
          double lo = opt.region.yaw_min_rad;
          double width = full ? two_pi : opt.region.yaw_max_rad - opt.region.yaw_min_rad;
          if (!full && width < 0.0) {
            width += two_pi;
          }
          const std::size_t n = opt.yaw_samples;
          for (std::size_t k = 0; k < n; ++k) {
            const double yaw =
                full ? lo + width * static_cast<double>(k) / static_cast<double>(n)
                     : lo + width * (n == 1 ? 0.5
                                            : static_cast<double>(k) / static_cast<double>(n - 1));
            bases.push_back(upright_pose(vox.centre.x(), vox.centre.y(), opt.floor_z_m, yaw));
            group.push_back(v);
          }
          // Also the candidates' own mean heading, which the map says works for many tasks.
          const double mean_yaw = circular_mean_yaw(vox);
          if (opt.region.contains_yaw(mean_yaw)) {
            bases.push_back(upright_pose(vox.centre.x(), vox.centre.y(), opt.floor_z_m, mean_yaw));
            group.push_back(v);
          }
          break;
        }
        case PlacementMethod::User:
          break;
      }
    }
    std::vector<BaseEvaluation> all = evaluate_all(problem, bases, s);
    pool.resize(um.voxels.size());
    std::vector<bool> filled(um.voxels.size(), false);
    Vector3 centroid = Vector3::Zero();
    for (const Pose& T : problem.T_world_tasks) {
      centroid += T.translation() / static_cast<double>(problem.T_world_tasks.size());
    }
    const auto kind = s.evaluation.kind;
    for (std::size_t i = 0; i < all.size(); ++i) {
      const std::size_t v = group[i];
      const bool tie =
          filled[v] && !better_base(all[i], pool[v], kind) && !better_base(pool[v], all[i], kind);
      if (!filled[v] || better_base(all[i], pool[v], kind) ||
          (tie && heading_off(all[i].T_world_base, centroid) <
                      heading_off(pool[v].T_world_base, centroid) - 1e-9)) {
        pool[v] = std::move(all[i]);
        pool[v].place_base_index = um.voxels[v].place_base_index;
        filled[v] = true;
      }
    }
  }
  if (opt.widen && opt.method != PlacementMethod::User) {
    const auto reaching = static_cast<std::size_t>(std::count_if(
        pool.begin(), pool.end(), [](const BaseEvaluation& b) { return b.reached > 0; }));
    if (reaching < opt.n_bases) {
      // Too few candidates from the map: bases sampled around the tasks, validated exactly.
      const std::vector<Pose> wide = widened_bases(problem, opt);
      std::vector<BaseEvaluation> more = evaluate_all(problem, wide, s);
      s.widened += wide.size();
      if (s.resolution <= 0.0) {
        s.resolution = widened_step(problem, opt);
      }
      for (BaseEvaluation& b : more) {
        if (b.reached > 0) {
          pool.push_back(std::move(b));
        }
      }
    }
  }
  std::stable_sort(pool.begin(), pool.end(), [&](const BaseEvaluation& a, const BaseEvaluation& b) {
    return better_base(a, b, s.evaluation.kind);
  });
  return pool;
}

// Local pattern search around one base: x, y, z (not on the floor) and yaw about the world z
// axis, steps halving from half a voxel (levels first..last-1 of 3); a move is taken only when
// it ranks better.
BaseEvaluation refine(const PlacementProblem& problem, BaseEvaluation best, const Search& s,
                      EvaluationWorkspace& ws, std::size_t& evaluated, int first, int last) {
  const PlacementOptions& opt = *s.options;
  const bool floor = opt.method == PlacementMethod::Vertical;
  const double shrink = std::ldexp(1.0, -first);
  double step_p = 0.5 * s.resolution * shrink;
  double step_yaw =
      shrink * std::numbers::pi / static_cast<double>(std::max<std::size_t>(4, opt.yaw_samples));
  const int dims = floor ? 3 : 4;  // x, y, [z,] yaw
  for (int level = first; level < last; ++level) {
    for (int iter = 0; iter < 8; ++iter) {
      if (s.workers->cancelled()) {
        return best;  // the caller sees the flag and drops the result
      }
      bool improved = false;
      for (int d = 0; d < dims; ++d) {
        for (const double sign : {1.0, -1.0}) {
          Pose T = best.T_world_base;
          const bool yaw = d == dims - 1;
          if (yaw) {
            T.linear() = Eigen::AngleAxisd(sign * step_yaw, Vector3::UnitZ()).toRotationMatrix() *
                         T.linear();
          } else {
            T.translation()[d] += sign * step_p;
          }
          if (!allowed(T, opt)) {
            continue;
          }
          // Only a base that ranks before the current one is kept: stop evaluating a move as
          // soon as it cannot reach as many tasks.
          const std::size_t stop_below =
              s.evaluation.kind == TaskScoreKind::IkSolutions ? 0 : best.reached;
          BaseEvaluation e = evaluate_base(problem, T, s.evaluation, ws, false, stop_below);
          ++evaluated;
          if (better_base(e, best, s.evaluation.kind)) {
            e.place_base_index = best.place_base_index;
            best = std::move(e);
            improved = true;
          }
        }
      }
      if (!improved) {
        break;
      }
    }
    step_p *= 0.5;
    step_yaw *= 0.5;
  }
  return best;
}

// Whether `a` is far enough from `b` (PlacementOptions::min_separation_m / _rad).
bool separated(const Pose& a, const Pose& b, const PlacementOptions& opt) {
  if ((a.translation() - b.translation()).norm() >= opt.min_separation_m) {
    return true;
  }
  if (opt.min_separation_rad <= 0.0) {
    return false;
  }
  const double turn = yaw_of(a.linear()) - yaw_of(b.linear());
  return std::abs(std::remainder(turn, 2.0 * std::numbers::pi)) >= opt.min_separation_rad;
}

// The first (best-ranked) bases of `ranked`, up to n, each separated from those kept before it.
std::vector<BaseEvaluation> spread_out(std::vector<BaseEvaluation> ranked, std::size_t n,
                                       const PlacementOptions& opt) {
  if (!(opt.min_separation_m > 0.0 || opt.min_separation_rad > 0.0) ||
      opt.method == PlacementMethod::User) {
    ranked.resize(std::min(n, ranked.size()));
    return ranked;
  }
  std::vector<BaseEvaluation> kept;
  for (BaseEvaluation& b : ranked) {
    if (kept.size() == n) {
      break;
    }
    if (std::all_of(kept.begin(), kept.end(), [&](const BaseEvaluation& k) {
          return separated(b.T_world_base, k.T_world_base, opt);
        })) {
      kept.push_back(std::move(b));
    }
  }
  return kept;
}

// The n best of the method's pool, refined and evaluated with their joint solutions.
std::vector<BaseEvaluation> best_bases(const PlacementProblem& problem, Search& s, std::size_t n,
                                       UnionMapSummary* summary) {
  std::vector<BaseEvaluation> pool = search(problem, s, summary);
  const PlacementOptions& opt = *s.options;
  if (opt.refine && opt.method != PlacementMethod::User && s.resolution > 0.0) {
    const auto refine_all = [&](int first, int last) {
      std::vector<std::size_t> counts(pool.size(), 0);
      parallel_for(pool.size(), s.workers->loop(1), [&](std::size_t w, std::size_t i) {
        pool[i] = refine(problem, std::move(pool[i]), s, *s.workers->ws[w], counts[i], first, last);
      });
      s.workers->throw_if_cancelled();
      for (const std::size_t c : counts) {
        s.evaluated += c;
      }
    };
    // The coarsest step on a wider pool, then the finer ones on the n best.
    const std::size_t tasks = std::max<std::size_t>(1, problem.T_world_tasks.size());
    const std::size_t wide =
        std::max(n, std::min(opt.refine_candidates, opt.refine_task_budget / tasks));
    pool = spread_out(std::move(pool), wide, opt);
    refine_all(0, 1);
    std::stable_sort(pool.begin(), pool.end(),
                     [&](const BaseEvaluation& a, const BaseEvaluation& b) {
                       return better_base(a, b, s.evaluation.kind);
                     });
    pool = spread_out(std::move(pool), n, opt);
    refine_all(1, 3);
  }
  pool = spread_out(std::move(pool), n, opt);
  std::vector<Pose> poses;
  std::vector<double> pbi;
  for (const BaseEvaluation& b : pool) {
    poses.push_back(b.T_world_base);
    pbi.push_back(b.place_base_index);
  }
  std::vector<BaseEvaluation> out = evaluate_all(problem, poses, s, true);
  for (std::size_t i = 0; i < out.size(); ++i) {
    out[i].place_base_index = pbi[i];
  }
  std::stable_sort(out.begin(), out.end(), [&](const BaseEvaluation& a, const BaseEvaluation& b) {
    return better_base(a, b, s.evaluation.kind);
  });
  // The last refinement may have moved two bases closer than the separation.
  return spread_out(std::move(out), n, opt);
}

void validate_options(const PlacementOptions& opt) {
  if (opt.n_bases == 0) {
    throw Error("base placement: the number of bases n must be >= 1");
  }
  if (opt.keep_voxels == 0) {
    throw Error("base placement: the number of voxels searched m must be >= 1");
  }
  if (!(opt.min_separation_m >= 0.0 && opt.min_separation_m < 1e6) ||
      !(opt.min_separation_rad >= 0.0 && opt.min_separation_rad <= std::numbers::pi)) {
    throw Error("base placement: the minimum separation must be in [0, 1e6) m and [0, pi] rad");
  }
  if (opt.method == PlacementMethod::Vertical && opt.yaw_samples == 0) {
    throw Error("base placement: the vertical method needs at least one yaw sample");
  }
  if (opt.map4d != nullptr && opt.method != PlacementMethod::Vertical) {
    throw Error("base placement: a 4-D map serves the vertical method (upright bases on a floor)");
  }
  if (opt.method == PlacementMethod::User && opt.user_bases.empty()) {
    throw Error("base placement: the user method needs base poses to score");
  }
  if (opt.evaluation.max_branches == 0) {
    throw Error("base placement: max_branches must be >= 1");
  }
  if ((opt.region.lower.array() > opt.region.upper.array()).any()) {
    throw Error("base placement: the base region's lower corner exceeds its upper corner");
  }
  for (std::size_t i = 0; i < opt.user_bases.size(); ++i) {
    if (!opt.user_bases[i].matrix().allFinite()) {
      throw Error("base placement: user base " + std::to_string(i) + " is not finite");
    }
  }
}

// The method's bases (and the cover) into `result`.
void place_with(const PlacementProblem& problem, const PlacementOptions& options, Search& s,
                PlacementResult& result) {
  result.bases = best_bases(problem, s, options.n_bases, &result.union_map);

  const std::size_t task_count = problem.T_world_tasks.size();
  if (options.cover) {
    if (!result.bases.empty() && result.bases.front().reached == task_count) {
      result.cover.push_back(result.bases.front());
    } else {
      // Greedy set cover with the method as the oracle: each round places a base for the tasks
      // still uncovered, and keeps the best one found.
      std::vector<std::size_t> uncovered(task_count);
      for (std::size_t i = 0; i < task_count; ++i) {
        uncovered[i] = i;
      }
      std::vector<Pose> chosen;
      while (!uncovered.empty() && chosen.size() < options.max_cover_bases) {
        PlacementProblem sub = problem;
        sub.T_world_tasks.clear();
        for (const std::size_t i : uncovered) {
          sub.T_world_tasks.push_back(problem.T_world_tasks[i]);
        }
        const std::vector<BaseEvaluation> round = best_bases(sub, s, 1, nullptr);
        if (round.empty() || round.front().reached == 0) {
          break;
        }
        chosen.push_back(round.front().T_world_base);
        std::vector<std::size_t> left;
        for (std::size_t k = 0; k < uncovered.size(); ++k) {
          if (!round.front().tasks[k].reached) {
            left.push_back(uncovered[k]);
          }
        }
        uncovered = std::move(left);
      }
      // Evaluate the chosen bases against every task and drop any that the others make
      // redundant.
      std::vector<BaseEvaluation> full = evaluate_all(problem, chosen, s, true);
      std::vector<std::vector<std::size_t>> sets(full.size());
      std::vector<double> priority(full.size());
      for (std::size_t b = 0; b < full.size(); ++b) {
        for (std::size_t i = 0; i < task_count; ++i) {
          if (full[b].tasks[i].reached) {
            sets[b].push_back(i);
          }
        }
        priority[b] = full[b].score;
      }
      const SetCover sc = greedy_set_cover(sets, task_count, priority);
      for (const std::size_t b : sc.chosen) {
        result.cover.push_back(std::move(full[b]));
      }
      result.uncovered_tasks = sc.uncovered;
    }
  }
}

}  // namespace

std::vector<Pose> union_map_poses(const PlacementProblem& problem) {
  if (problem.freedom.empty()) {
    return problem.T_world_tasks;
  }
  return all_tool_alternatives(problem.T_world_tasks, problem.freedom, problem.freedom_step_rad)
      .T_world_poses;
}

UnionMapOptions union_map_options(const PlacementProblem& problem,
                                  const PlacementOptions& options) {
  UnionMapOptions umo;
  umo.resolution_m = options.resolution_m;
  umo.keep_voxels = options.keep_voxels;
  umo.max_candidates = options.max_candidates;
  umo.T_armbase_base = problem.T_base_chainbase.inverse();
  umo.region = options.region;
  if (!problem.freedom.empty()) {
    umo.task_of =
        all_tool_alternatives(problem.T_world_tasks, problem.freedom, problem.freedom_step_rad)
            .task;
  }
  umo.threads = options.threads;
  if (options.method == PlacementMethod::Vertical) {
    umo.floor.enabled = true;
    umo.floor.z_m = options.floor_z_m;
    umo.floor.tolerance_m = options.floor_tolerance_m;
    umo.floor.tilt_tolerance_rad = options.tilt_tolerance_rad;
  }
  return umo;
}

PlacementEstimate estimate_placement(const PlacementProblem& problem, const ReachabilityMap& irm,
                                     const PlacementOptions& options) {
  validate_problem(problem);
  validate_options(options);
  using Clock = std::chrono::steady_clock;
  const auto since = [](Clock::time_point t0) {
    return std::chrono::duration<double>(Clock::now() - t0).count();
  };
  PlacementEstimate e;
  const std::size_t T = problem.T_world_tasks.size();
  // The union map's poses: a task whose tool may turn or tilt stands for several.
  const double U =
      problem.freedom.empty()
          ? static_cast<double>(T)
          : static_cast<double>(all_tool_alternatives(problem.T_world_tasks, problem.freedom,
                                                      problem.freedom_step_rad)
                                    .T_world_poses.size());
  const std::size_t n = options.n_bases;
  const double threads = static_cast<double>(
      parallel_worker_count(std::size_t{1} << 20, ParallelOptions{.threads = options.threads}));
  EvaluationWorkspace ws(problem);
  std::optional<Pose> sample_base;
  double union_seconds = 0.0;
  if (options.method == PlacementMethod::User) {
    e.evaluations = options.user_bases.size() + n;
    sample_base = options.user_bases.front();
  } else if (options.map4d != nullptr) {
    // The 4-D map's union map: one task's pass timed (the passes run one after another); at
    // most one candidate per task and slice cell.
    const auto t0 = Clock::now();
    UnionMapOptions single = union_map_options(problem, options);
    single.task_of.clear();
    const UnionMap one = build_union_map4d({problem.T_world_tasks.front()}, *options.map4d, single);
    union_seconds = since(t0) * U;
    if (!one.voxels.empty() && !one.voxels.front().candidates.empty()) {
      sample_base = one.voxels.front().candidates.front().pose();
    }
    const Map4dGrid& g = options.map4d->grid;
    e.candidates = U * g.planar_cells * g.planar_cells;
    e.grid_voxels = e.candidates;
    e.evaluations = options.keep_voxels * (options.yaw_samples + 1) + n;
    e.memory_bytes = e.candidates * static_cast<double>(2 * sizeof(UnionCandidate));
  } else {
    // The union map: one task's pass timed, the grid and memory bounded from the sizes.
    const auto t0 = Clock::now();
    std::optional<UnionMapSource> own;
    if (options.union_source == nullptr) {
      own.emplace(prepare_union_source(irm, problem.T_base_chainbase.inverse()));
    } else if (options.union_source->irm != &irm) {
      throw Error("base placement: the prepared union-map source was made from another map");
    }
    const UnionMapSource& source = own ? *own : *options.union_source;
    const double prepare = since(t0);
    UnionMapOptions umo = union_map_options(problem, options);
    umo.threads = 1;
    umo.task_of.clear();
    const auto t1 = Clock::now();
    const UnionMap one = build_union_map({problem.T_world_tasks.front()}, source, umo);
    const double per_task = since(t1);
    union_seconds = prepare + per_task * U / threads;
    for (const UnionVoxel& v : one.voxels) {
      if (!v.candidates.empty()) {
        sample_base = v.candidates.front().pose();
        break;
      }
    }
    const double P = static_cast<double>(source.size());
    e.candidates = P * U;
    const double res = options.resolution_m > 0.0 ? options.resolution_m : irm.resolution_m;
    Vector3 lo = problem.T_world_tasks.front().translation();
    Vector3 hi = lo;
    for (const Pose& T_task : problem.T_world_tasks) {
      lo = lo.cwiseMin(T_task.translation());
      hi = hi.cwiseMax(T_task.translation());
    }
    e.grid_voxels = 1.0;
    for (int a = 0; a < (options.method == PlacementMethod::Vertical ? 2 : 3); ++a) {
      e.grid_voxels *= std::floor((hi[a] - lo[a] + 2.0 * (source.extent + res)) / res) + 2.0;
    }
    const double blocks = std::min(threads, static_cast<double>(T));
    const double per_voxel =
        options.method == PlacementMethod::Pca ? 1.0
        : options.method == PlacementMethod::Vertical
            ? static_cast<double>(options.yaw_samples) + 1.0
            : static_cast<double>(std::max<std::size_t>(1, options.candidates_per_voxel));
    e.evaluations =
        static_cast<std::size_t>(static_cast<double>(options.keep_voxels) * per_voxel) + n;
    // Count arrays per block, merged counts, slots; the keys kept between the passes; every
    // candidate kept (an upper bound: only the searched voxels' are); the prepared map.
    const double key_bytes =
        e.candidates *
        static_cast<double>(union_key_bytes(static_cast<std::size_t>(e.grid_voxels)));
    const bool checked = options.region.bounded() || !options.region.full_yaw();
    const double keys =
        checked && key_bytes <= static_cast<double>(umo.key_memory_bytes) ? key_bytes : 0.0;
    e.memory_bytes = e.grid_voxels * (12.0 * blocks + 16.0) + keys +
                     e.candidates * static_cast<double>(sizeof(UnionCandidate)) +
                     P * static_cast<double>(3 * sizeof(Vector3) + sizeof(Eigen::Quaterniond));
  }
  if (options.widen && options.method != PlacementMethod::User) {
    e.widened = widened_bases(problem, options).size();  // when the map gives too few
  }
  if (options.refine && options.method != PlacementMethod::User) {
    const std::size_t moves = 2 * (options.method == PlacementMethod::Vertical ? 3 : 4);
    const std::size_t wide =
        std::max(n, std::min(options.refine_candidates,
                             options.refine_task_budget / std::max<std::size_t>(1, T)));
    e.evaluations += (wide + 2 * n) * 8 * moves;  // up to 8 rounds per level
  }
  if (options.cover) {
    e.evaluations *= 1 + options.max_cover_bases;
  }
  e.memory_bytes += static_cast<double>(e.evaluations) * static_cast<double>(T) * sizeof(TaskReach);
  double per_base = 0.0;
  if (sample_base) {
    // The fastest of three (the first one also warms the workspace up).
    per_base = std::numeric_limits<double>::infinity();
    for (int k = 0; k < 3; ++k) {
      const auto t2 = Clock::now();
      static_cast<void>(evaluate_base(problem, *sample_base, options.evaluation, ws));
      per_base = std::min(per_base, since(t2));
    }
  }
  e.seconds = union_seconds + per_base * static_cast<double>(e.evaluations) / threads;
  return e;
}

PlacementResult place_base(const PlacementProblem& problem, const ReachabilityMap& irm,
                           const PlacementOptions& options) {
  validate_problem(problem);
  validate_options(options);
  Workers workers;
  workers.count =
      parallel_worker_count(std::size_t{1} << 20, ParallelOptions{.threads = options.threads});
  for (std::size_t w = 0; w < workers.count; ++w) {
    workers.ws.push_back(std::make_unique<EvaluationWorkspace>(problem));
  }
  workers.cancel = options.cancel;
  Search s;
  s.options = &options;
  s.evaluation = options.evaluation;
  if (options.method == PlacementMethod::IkSolution) {
    s.evaluation.kind = TaskScoreKind::IkSolutions;
  }
  s.exact = s.evaluation;
  s.evaluation.count_solutions = false;
  s.workers = &workers;
  std::optional<UnionMapSource> own_source;
  if (options.method != PlacementMethod::User && options.map4d == nullptr) {
    if (options.union_source == nullptr) {
      own_source.emplace(prepare_union_source(irm, problem.T_base_chainbase.inverse()));
    } else if (options.union_source->irm != &irm) {
      throw Error("base placement: the prepared union-map source was made from another map");
    }
    s.source = own_source ? &*own_source : options.union_source;
  }

  PlacementResult result;
  result.method = options.method;
  try {
    place_with(problem, options, s, result);
  } catch (const SearchCancelled&) {
    result.bases.clear();
    result.cover.clear();
    result.uncovered_tasks.clear();
    result.cancelled = true;
  }
  result.bases_evaluated = s.evaluated;
  result.widened_bases = s.widened;
  return result;
}

}  // namespace reuleaux
