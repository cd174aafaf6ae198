// SPDX-License-Identifier: BSD-3-Clause
#include "reuleaux/analysis/map4d_builder.hpp"

#include "reuleaux/core/error.hpp"
#include "reuleaux/core/parallel.hpp"
#include "reuleaux/robot/kinematics.hpp"

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <memory>
#include <numbers>
#include <optional>
#include <random>
#include <string>
#include <vector>

namespace reuleaux {
namespace {

constexpr std::uint64_t kDrawsPerBlock = 16384;

/// The generator of block `block` of a build seeded with `seed`.
std::mt19937_64 block_generator(std::uint64_t seed, std::uint64_t block) {
  std::seed_seq seq{static_cast<std::uint32_t>(seed), static_cast<std::uint32_t>(seed >> 32U),
                    static_cast<std::uint32_t>(block), static_cast<std::uint32_t>(block >> 32U)};
  return std::mt19937_64(seq);
}

/// A configuration with the first joint at 0 and the others uniform within their limits.
void draw_configuration(const KinematicChain& chain, std::mt19937_64& rng, JointVector& q) {
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  const JointVector& lower = chain.lower_limits();
  const JointVector& upper = chain.upper_limits();
  q[0] = 0.0;
  for (Eigen::Index j = 1; j < q.size(); ++j) {
    q[j] = lower[j] + unit(rng) * (upper[j] - lower[j]);
  }
}

std::uint32_t cells_over(double extent, double step, const char* what) {
  const double n = std::ceil(extent / step - 1e-9);
  if (!(n >= 1.0) || n > 1e6) {
    throw Error(std::string("4-D map: ") + what + " of " + std::to_string(extent) +
                " at a step of " + std::to_string(step) + " gives " + std::to_string(n) +
                " cells (1 to 1e6 allowed)");
  }
  return static_cast<std::uint32_t>(n);
}

/// Whether a cell lies on the edge of the reachable set: marked with an unmarked neighbour (or
/// the grid's end) along some axis, or unmarked with a marked neighbour.
bool on_edge(const Map4dGrid& g, const std::vector<std::uint32_t>& cells, std::uint64_t cell) {
  const bool marked = cells[cell] != 0;
  const Map4dCellPlace p = map4d_place(g, cell);
  bool edge = false;
  const auto visit = [&](Map4dCellPlace n, std::uint32_t Map4dCellPlace::*axis, std::uint32_t size,
                         bool wraps) {
    for (const int d : {-1, 1}) {
      const std::int64_t v = static_cast<std::int64_t>(p.*axis) + d;
      if (v < 0 || v >= static_cast<std::int64_t>(size)) {
        if (!wraps) {
          edge = edge || marked;  // beyond the grid counts as unmarked
          continue;
        }
      }
      n.*axis = static_cast<std::uint32_t>((v + size) % size);
      edge = edge || ((cells[map4d_index(g, n)] != 0) != marked);
    }
  };
  visit(p, &Map4dCellPlace::z, g.z_cells, false);
  visit(p, &Map4dCellPlace::tilt, g.tilt_cells, false);
  visit(p, &Map4dCellPlace::x, g.planar_cells, false);
  visit(p, &Map4dCellPlace::y, g.planar_cells, false);
  if (g.roll_cells > 1) {
    visit(p, &Map4dCellPlace::roll, g.roll_cells, true);
  }
  return edge;
}

/// Whether a cell is entered by at least half as many draws as its marked neighbours on average.
bool well_reached(const Map4dGrid& g, const std::vector<std::uint32_t>& cells,
                  const std::vector<std::uint32_t>& hits, std::uint64_t cell) {
  const Map4dCellPlace p = map4d_place(g, cell);
  std::uint64_t sum = 0;
  std::uint64_t count = 0;
  const auto add = [&](std::uint32_t Map4dCellPlace::*axis, std::uint32_t size) {
    for (const int d : {-1, 1}) {
      const std::int64_t v = static_cast<std::int64_t>(p.*axis) + d;
      if (v >= 0 && v < static_cast<std::int64_t>(size)) {
        Map4dCellPlace n = p;
        n.*axis = static_cast<std::uint32_t>(v);
        const std::uint64_t i = map4d_index(g, n);
        if (cells[i] != 0) {
          sum += hits[i];
          ++count;
        }
      }
    }
  };
  add(&Map4dCellPlace::z, g.z_cells);
  add(&Map4dCellPlace::tilt, g.tilt_cells);
  add(&Map4dCellPlace::x, g.planar_cells);
  add(&Map4dCellPlace::y, g.planar_cells);
  return count > 0 && 2 * hits[cell] * count >= sum;
}

/// The mask IK gives a cell: the bins of the first-joint angles of the valid solutions at its
/// centre. A limited first joint is solved at the centre turned by 0 and +-120 deg, so that
/// every solution branch falls within its limits once.
struct CellSolver {
  CellSolver(const IkSolver& solver, const StateValidator* validator)
      : ik(solver.make_workspace()) {
    result.expand_equivalents = false;
    if (validator != nullptr) {
      validity = validator->make_workspace();
    }
  }
  std::uint32_t mask(const Map4dGrid& g, const Map4dSymmetry& s, const IkSolver& solver,
                     const StateValidator* validator, std::uint64_t cell) {
    return mask(g, s, solver, validator, map4d_cell_pose(g, s, cell));
  }
  /// The bins of the valid solutions at the canonical pose `centre`; `solved` tells whether IK
  /// found any solution at all, valid or not.
  std::uint32_t mask(const Map4dGrid& g, const Map4dSymmetry& s, const IkSolver& solver,
                     const StateValidator* validator, const Pose& centre) {
    const bool limited = g.joint1_bins > 1;
    std::uint32_t bits = 0;
    solved = false;
    for (const double turn : {0.0, 2.0 * std::numbers::pi / 3.0, -2.0 * std::numbers::pi / 3.0}) {
      const Pose T = Eigen::Translation3d(s.axis_point) *
                     Eigen::AngleAxisd(turn, Vector3::UnitZ()) *
                     Eigen::Translation3d(-s.axis_point) * centre;
      solver.solve(T, *ik, result);
      solved = solved || result.count > 0;
      for (std::size_t k = 0; k < result.count; ++k) {
        const auto q = result.solution(k);
        if (validator != nullptr && !validator->is_valid(q, *validity)) {
          continue;
        }
        bits |= std::uint32_t{1} << joint1_bin(g, q[0] - s.axis_sign * turn);
        if (!limited) {
          return bits;
        }
      }
      if (!limited) {
        break;
      }
    }
    return bits;
  }
  std::unique_ptr<IkWorkspace> ik;
  std::unique_ptr<ValidityWorkspace> validity;
  IkResult result;
  bool solved = false;
};

/// Splits the cells on the edge of `map` into sub-cells (see map4d_builder.hpp): `drawn` holds
/// the draws' masks, `entered` the sub-cells the draws entered.
void split_edge_cells(ReachabilityMap4d& map, const std::vector<std::uint32_t>& drawn,
                      const std::vector<std::uint32_t>& entered, const Map4dBuildOptions& options,
                      std::vector<std::optional<CellSolver>>& solvers, Map4dBuildResult& result) {
  const auto t0 = std::chrono::steady_clock::now();
  std::vector<std::uint64_t> edge;
  for (std::uint64_t c = 0; c < map.cells.size(); ++c) {
    if (on_edge(map.grid, map.cells, c)) {
      edge.push_back(c);
    }
  }
  const std::uint32_t subcells = map4d_subcells_per_cell(map.grid);
  const std::uint32_t all = map4d_all_subcells(map.grid);
  std::vector<std::uint32_t> bits(edge.size(), 0);
  std::vector<std::uint32_t> masks(edge.size(), 0);
  std::atomic<std::uint64_t> done{0};
  ParallelOptions loop;
  loop.threads = options.threads;
  loop.chunk = 16;
  loop.cancel = options.cancel;
  if (options.on_split_progress) {
    loop.poll = [&] {
      options.on_split_progress(
          done.load(std::memory_order_relaxed), edge.size(),
          std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count());
    };
    loop.poll_interval_s = 0.2;
  }
  solvers.resize(std::max(solvers.size(), parallel_worker_count(edge.size(), loop)));
  const ParallelStatus status = parallel_for(edge.size(), loop, [&](std::size_t w, std::size_t i) {
    if (!solvers[w]) {
      solvers[w].emplace(*options.solver, options.validator);
    }
    CellSolver& solver = *solvers[w];
    const std::uint64_t c = edge[i];
    // A draw's entry proves a sub-cell reachable when draws need no check, or when some draw
    // of the cell passed it.
    const bool entries_count = options.validator == nullptr || drawn[c] != 0;
    std::uint32_t mask = drawn[c];
    std::uint32_t b = 0;
    for (std::uint32_t sub = 0; sub < subcells; ++sub) {
      const std::uint32_t m =
          solver.mask(map.grid, map.symmetry, *options.solver, options.validator,
                      map4d_subcell_pose(map.grid, map.symmetry, c, sub));
      mask |= m;
      const bool entered_here = entries_count && ((entered[c] >> sub) & 1U) != 0;
      if (m != 0 || (entered_here && !solver.solved)) {
        b |= std::uint32_t{1} << sub;
      }
    }
    bits[i] = b;
    masks[i] = b != 0 ? mask : 0U;
    done.fetch_add(1, std::memory_order_relaxed);
  });
  result.complete = status == ParallelStatus::Completed;
  if (!result.complete) {
    return;
  }
  result.subcells_solved += edge.size() * subcells;
  map.split_cells.clear();
  map.split_bits.clear();
  for (std::size_t i = 0; i < edge.size(); ++i) {
    const std::uint64_t c = edge[i];
    map.cells[c] = masks[i];
    if (bits[i] != 0 && bits[i] != all) {
      map.split_cells.push_back(c);
      map.split_bits.push_back(bits[i]);
    }
  }
  result.split = map.split_cells.size();
}

}  // namespace

Map4dGrid plan_map4d_grid(const KinematicChain& chain, const Map4dSymmetry& symmetry,
                          const Map4dBuildOptions& options, std::uint64_t probe) {
  if (!(options.position_step_m > 0.0) || !std::isfinite(options.position_step_m)) {
    throw Error("4-D map: the position step must be > 0 m, not " +
                std::to_string(options.position_step_m));
  }
  if (!(options.tilt_step_rad > 0.0) || !(options.tilt_step_rad <= std::numbers::pi)) {
    throw Error("4-D map: the tilt step must be in (0, pi] rad, not " +
                std::to_string(options.tilt_step_rad));
  }
  if (!symmetry.free_roll &&
      (!(options.roll_step_rad > 0.0) || !(options.roll_step_rad <= 2.0 * std::numbers::pi))) {
    throw Error("4-D map: the roll step must be in (0, 2 pi] rad, not " +
                std::to_string(options.roll_step_rad));
  }
  if (options.joint1_bins < 1 || options.joint1_bins > kMaxJoint1Bins) {
    throw Error("4-D map: joint-1 bins must be 1 to " + std::to_string(kMaxJoint1Bins) + ", not " +
                std::to_string(options.joint1_bins));
  }
  // The tool's extent over random configurations (the first joint does not change z or the
  // distance from its axis).
  std::mt19937_64 rng = block_generator(options.seed, ~std::uint64_t{0});
  KinematicsWorkspace fk(chain);
  JointVector q(static_cast<Eigen::Index>(chain.dof()));
  double z_lo = symmetry.axis_point.z();
  double z_hi = z_lo;
  double planar = 0.0;
  for (std::uint64_t i = 0; i < probe; ++i) {
    draw_configuration(chain, rng, q);
    const Vector3 p = forward_kinematics(chain, q, fk).translation();
    z_lo = std::min(z_lo, p.z());
    z_hi = std::max(z_hi, p.z());
    planar = std::max(planar, (p - symmetry.axis_point).head<2>().norm());
  }
  const double reach = std::max({planar, z_hi - symmetry.axis_point.z(),
                                 symmetry.axis_point.z() - z_lo, options.position_step_m});
  const double margin = 0.05 * reach + options.position_step_m;
  Map4dGrid grid;
  grid.position_step_m = options.position_step_m;
  grid.z_min_m = z_lo - margin;
  grid.z_cells = cells_over(z_hi - z_lo + 2.0 * margin, options.position_step_m, "a height range");
  grid.planar_cells =
      cells_over(2.0 * (planar + margin), options.position_step_m, "a planar width");
  grid.planar_radius_m = 0.5 * grid.planar_cells * options.position_step_m;
  grid.tilt_cells = cells_over(std::numbers::pi, options.tilt_step_rad, "the tilt range");
  grid.roll_cells = symmetry.free_roll ? 1U
                                       : cells_over(2.0 * std::numbers::pi, options.roll_step_rad,
                                                    "the roll range");
  grid.joint1_bins = symmetry.joint1_full_turn() ? 1U : options.joint1_bins;
  const double bytes = static_cast<double>(grid.cell_count()) * sizeof(std::uint32_t);
  if (bytes > static_cast<double>(options.max_memory_bytes)) {
    throw Error("4-D map: " + std::to_string(grid.cell_count()) + " cells need " +
                std::to_string(bytes / (1U << 20U)) + " MiB, above the limit of " +
                std::to_string(static_cast<double>(options.max_memory_bytes) / (1U << 20U)) +
                " MiB (--max-memory); take coarser steps");
  }
  return grid;
}

Map4dBuildResult build_map4d(const KinematicChain& chain, const Map4dSymmetry& symmetry,
                             const Map4dBuildOptions& options) {
  const auto t0 = std::chrono::steady_clock::now();
  Map4dBuildResult result;
  ReachabilityMap4d& map = result.map;
  map.symmetry = symmetry;
  map.grid = plan_map4d_grid(chain, symmetry, options);
  map.seed = options.seed;
  map.cells.assign(map.grid.cell_count(), 0U);
  const std::uint64_t total =
      options.configurations > 0
          ? options.configurations
          : static_cast<std::uint64_t>(std::ceil(options.configurations_per_cell *
                                                 static_cast<double>(map.grid.cell_count())));
  const std::uint64_t blocks = (total + kDrawsPerBlock - 1) / kDrawsPerBlock;
  // Draws per cell, valid or not: the refinement's measure of how much of a cell is reached.
  std::vector<std::uint32_t> hits(options.solver != nullptr ? map.cells.size() : 0, 0U);
  // For the split of the edge cells: the sub-cells each cell's draws entered, valid or not.
  const bool split = options.solver != nullptr && options.split_edges;
  std::vector<std::uint32_t> entered(split ? map.cells.size() : 0, 0U);

  struct Worker {
    explicit Worker(const KinematicChain& chain, const StateValidator* validator)
        : fk(chain), q(static_cast<Eigen::Index>(chain.dof())) {
      if (validator != nullptr) {
        validity = validator->make_workspace();
      }
    }
    KinematicsWorkspace fk;
    JointVector q;
    std::unique_ptr<ValidityWorkspace> validity;
  };
  ParallelOptions loop;
  loop.threads = options.threads;
  loop.cancel = options.cancel;
  std::vector<std::optional<Worker>> workers(parallel_worker_count(blocks, loop));
  std::atomic<std::uint64_t> done{0};
  std::atomic<std::uint64_t> outside{0};
  std::atomic<std::uint64_t> checks{0};
  if (options.on_progress) {
    loop.poll = [&] {
      options.on_progress(
          done.load(std::memory_order_relaxed), total,
          std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count());
    };
    loop.poll_interval_s = 0.2;
  }
  const ParallelStatus status = parallel_for(blocks, loop, [&](std::size_t w, std::size_t block) {
    std::optional<Worker>& worker = workers[w];
    if (!worker) {
      worker.emplace(chain, options.validator);
    }
    std::mt19937_64 rng = block_generator(options.seed, block);
    const std::uint64_t begin = block * kDrawsPerBlock;
    const std::uint64_t end = std::min(begin + kDrawsPerBlock, total);
    std::uint64_t block_outside = 0;
    std::uint64_t block_checks = 0;
    for (std::uint64_t i = begin; i < end; ++i) {
      draw_configuration(chain, rng, worker->q);
      const Pose T = forward_kinematics(chain, worker->q, worker->fk);
      const Map4dCoordinates c = map4d_coordinates(symmetry, T);
      const std::optional<std::uint64_t> cell = map4d_cell(map.grid, c);
      if (!cell) {
        ++block_outside;
        continue;
      }
      // The configuration turned to the canonical pose: its first joint at -sign * psi.
      const double q1 = -symmetry.axis_sign * c.azimuth;
      const std::uint32_t bit = std::uint32_t{1} << joint1_bin(map.grid, q1);
      std::atomic_ref<std::uint32_t> mask(map.cells[*cell]);
      if (!hits.empty()) {
        std::atomic_ref<std::uint32_t>(hits[*cell]).fetch_add(1, std::memory_order_relaxed);
      }
      if (split) {
        const std::uint32_t sub = std::uint32_t{1} << map4d_subcell(map.grid, c);
        std::atomic_ref<std::uint32_t> seen(entered[*cell]);
        if ((seen.load(std::memory_order_relaxed) & sub) == 0) {
          seen.fetch_or(sub, std::memory_order_relaxed);
        }
      }
      if ((mask.load(std::memory_order_relaxed) & bit) != 0) {
        continue;
      }
      if (options.validator != nullptr) {
        worker->q[0] = q1;
        ++block_checks;
        if (!options.validator->is_valid(worker->q, *worker->validity)) {
          continue;
        }
      }
      mask.fetch_or(bit, std::memory_order_relaxed);
    }
    outside.fetch_add(block_outside, std::memory_order_relaxed);
    checks.fetch_add(block_checks, std::memory_order_relaxed);
    done.fetch_add(end - begin, std::memory_order_relaxed);
  });
  result.complete = status == ParallelStatus::Completed;
  map.configurations_sampled = done.load();
  // The draws' masks, for the split: the refinement below may clear a cell the draws marked.
  std::vector<std::uint32_t> drawn;
  if (result.complete && split) {
    drawn = map.cells;
  }
  std::vector<std::optional<CellSolver>> solvers(std::max<std::size_t>(workers.size(), 1));
  if (result.complete && options.solver != nullptr) {
    // Refinement: the edge cells of the current map, decided by IK; cells decided once stay.
    std::vector<std::uint8_t> decided(map.cells.size(), 0);
    for (std::size_t pass = 0; pass < options.refine_passes && result.complete; ++pass) {
      std::vector<std::uint64_t> edge;
      for (std::uint64_t c = 0; c < map.cells.size(); ++c) {
        if (decided[c] == 0 && on_edge(map.grid, map.cells, c)) {
          edge.push_back(c);
        }
      }
      if (edge.empty()) {
        break;
      }
      std::vector<std::uint32_t> masks(edge.size(), 0);
      ParallelOptions refine;
      refine.threads = options.threads;
      refine.chunk = 64;
      refine.cancel = options.cancel;
      solvers.resize(std::max(solvers.size(), parallel_worker_count(edge.size(), refine)));
      const ParallelStatus s = parallel_for(edge.size(), refine, [&](std::size_t w, std::size_t i) {
        if (!solvers[w]) {
          solvers[w].emplace(*options.solver, options.validator);
        }
        masks[i] =
            solvers[w]->mask(map.grid, symmetry, *options.solver, options.validator, edge[i]);
      });
      result.complete = s == ParallelStatus::Completed;
      for (std::size_t i = 0; i < edge.size() && result.complete; ++i) {
        const std::uint64_t c = edge[i];
        if (map.cells[c] != 0 && masks[i] == 0 && well_reached(map.grid, map.cells, hits, c)) {
          // Unreachable at its centre, but entered by as many draws as its reached
          // neighbours: most of the cell is reached (the draws pile up at singular edges).
          masks[i] = map.cells[c];
        } else if (masks[i] != 0) {
          masks[i] |= map.cells[c];  // the first-joint angles of the draws in the cell stay
        }
        result.added += map.cells[c] == 0 && masks[i] != 0 ? 1U : 0U;
        result.removed += map.cells[c] != 0 && masks[i] == 0 ? 1U : 0U;
        map.cells[c] = masks[i];
        decided[c] = 1;
      }
      result.refined += edge.size();
    }
  }
  if (result.complete && split) {
    split_edge_cells(map, drawn, entered, options, solvers, result);
  }
  result.outside = outside.load();
  result.checks = checks.load();
  result.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return result;
}

}  // namespace reuleaux
