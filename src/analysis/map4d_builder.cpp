// SPDX-License-Identifier: BSD-3-Clause
#include "reuleaux/analysis/map4d_builder.hpp"

#include "reuleaux/core/error.hpp"
#include "reuleaux/core/parallel.hpp"
#include "reuleaux/robot/kinematics.hpp"

#include <algorithm>
#include <atomic>
#include <bit>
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
        const std::uint32_t bit = std::uint32_t{1} << joint1_bin(g, q[0] - s.axis_sign * turn);
        // (A bin already held needs no second valid configuration.)
        if ((bits & bit) != 0 || (validator != nullptr && !validator->is_valid(q, *validity))) {
          continue;
        }
        bits |= bit;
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

/// A worker of the passes over the draws.
struct DrawWorker {
  DrawWorker(const KinematicChain& chain, const StateValidator* validator)
      : fk(chain), q(static_cast<Eigen::Index>(chain.dof())) {
    if (validator != nullptr) {
      validity = validator->make_workspace();
    }
  }
  KinematicsWorkspace fk;
  JointVector q;
  std::unique_ptr<ValidityWorkspace> validity;
  std::uint64_t outside = 0;  ///< draws whose tool fell outside the grid
  std::uint64_t checks = 0;   ///< validity checks run
};

/// The build's `total` random configurations (draw i from the generator of its block, so the
/// same draws on every pass and for any number of threads): `visit(worker, coordinates, cell)`
/// for each whose tool lies in the grid, with worker.q the configuration (first joint at 0).
/// `done` counts the draws.
template <typename Visit>
ParallelStatus for_each_draw(const KinematicChain& chain, const Map4dSymmetry& symmetry,
                             const Map4dGrid& grid, const Map4dBuildOptions& options,
                             std::uint64_t total, const ParallelOptions& loop,
                             std::vector<std::optional<DrawWorker>>& workers,
                             std::atomic<std::uint64_t>& done, const Visit& visit) {
  const std::uint64_t blocks = (total + kDrawsPerBlock - 1) / kDrawsPerBlock;
  workers.resize(std::max(workers.size(), parallel_worker_count(blocks, loop)));
  return parallel_for(blocks, loop, [&](std::size_t w, std::size_t block) {
    std::optional<DrawWorker>& worker = workers[w];
    if (!worker) {
      worker.emplace(chain, options.validator);
    }
    std::mt19937_64 rng = block_generator(options.seed, block);
    const std::uint64_t begin = block * kDrawsPerBlock;
    const std::uint64_t end = std::min(begin + kDrawsPerBlock, total);
    for (std::uint64_t i = begin; i < end; ++i) {
      draw_configuration(chain, rng, worker->q);
      const Pose T = forward_kinematics(chain, worker->q, worker->fk);
      const Map4dCoordinates c = map4d_coordinates(symmetry, T);
      const std::optional<std::uint64_t> cell = map4d_cell(grid, c);
      if (!cell) {
        ++worker->outside;
        continue;
      }
      visit(*worker, c, *cell);
    }
    done.fetch_add(end - begin, std::memory_order_relaxed);
  });
}

/// `set` of sub-cells (or of finer sub-cells of one sub-cell; `count` of them) with the ones
/// next to them: those that differ from one in `set` along one axis.
std::uint32_t with_neighbours(std::uint32_t set, std::uint32_t count) {
  std::uint32_t out = set;
  for (std::uint32_t axis = 1; axis < count; axis <<= 1U) {
    for (std::uint32_t s = 0; s < count; ++s) {
      if (((set >> s) & 1U) != 0) {
        out |= std::uint32_t{1} << (s ^ axis);
      }
    }
  }
  return out;
}

/// The edge cells' split before it is written into the map.
struct EdgeSplit {
  std::vector<std::uint64_t> cells;  ///< the edge cells, ascending
  std::vector<std::uint32_t> bits;   ///< their reachable sub-cells
  std::vector<std::uint32_t> masks;  ///< the draws' and IK's first-joint bins in them
  /// Sub-cells the edge of the reach passes through, to split once more: those whose centre IK
  /// finds no configuration for, and that a draw entered or that lie next to a reachable one.
  std::vector<std::uint32_t> contested;
  /// Per edge cell: the place of its first contested sub-cell's finer bits in `fine_bits`.
  std::vector<std::uint64_t> fine_first;
  std::vector<std::uint32_t> fine_bits;  ///< per contested sub-cell, its reachable finer ones
};

ParallelOptions solve_loop(const Map4dBuildOptions& options, std::size_t chunk) {
  ParallelOptions loop;
  loop.threads = options.threads;
  loop.chunk = chunk;
  loop.cancel = options.cancel;
  return loop;
}

/// `loop` polling `progress` (if set) with `done` of `total` and the seconds since `t0`.
void poll_progress(ParallelOptions& loop,
                   const std::function<void(std::uint64_t, std::uint64_t, double)>& progress,
                   const std::atomic<std::uint64_t>& done, std::uint64_t total,
                   std::chrono::steady_clock::time_point t0) {
  if (progress) {
    loop.poll = [&progress, &done, total, t0] {
      progress(done.load(std::memory_order_relaxed), total,
               std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count());
    };
    loop.poll_interval_s = 0.2;
  }
}

/// Splits the cells on the edge of `map` into sub-cells (see map4d_builder.hpp): `drawn` holds
/// the draws' masks, `entered` the sub-cells the draws entered. False when cancelled.
bool split_edge_cells(const ReachabilityMap4d& map, const std::vector<std::uint32_t>& drawn,
                      const std::vector<std::uint32_t>& entered, const Map4dBuildOptions& options,
                      std::vector<std::optional<CellSolver>>& solvers, EdgeSplit& split) {
  const auto t0 = std::chrono::steady_clock::now();
  for (std::uint64_t c = 0; c < map.cells.size(); ++c) {
    if (on_edge(map.grid, map.cells, c)) {
      split.cells.push_back(c);
    }
  }
  const std::size_t n = split.cells.size();
  const std::uint32_t subcells = map4d_subcells_per_cell(map.grid);
  split.bits.assign(n, 0);
  split.masks.assign(n, 0);
  split.contested.assign(n, 0);
  std::atomic<std::uint64_t> done{0};
  ParallelOptions loop = solve_loop(options, 16);
  poll_progress(loop, options.on_split_progress, done, n, t0);
  solvers.resize(std::max(solvers.size(), parallel_worker_count(n, loop)));
  const ParallelStatus status = parallel_for(n, loop, [&](std::size_t w, std::size_t i) {
    if (!solvers[w]) {
      solvers[w].emplace(*options.solver, options.validator);
    }
    CellSolver& solver = *solvers[w];
    const std::uint64_t c = split.cells[i];
    // A draw's entry proves a sub-cell reachable when draws need no check, or when some draw
    // of the cell passed it.
    const bool entries_count = options.validator == nullptr || drawn[c] != 0;
    std::uint32_t mask = drawn[c];
    std::uint32_t b = 0;
    std::uint32_t entries = 0;
    std::uint32_t unsolved = 0;
    for (std::uint32_t sub = 0; sub < subcells; ++sub) {
      const std::uint32_t m =
          solver.mask(map.grid, map.symmetry, *options.solver, options.validator,
                      map4d_subcell_pose(map.grid, map.symmetry, c, sub));
      mask |= m;
      const bool entered_here = entries_count && ((entered[c] >> sub) & 1U) != 0;
      if (m != 0 || (entered_here && !solver.solved)) {
        b |= std::uint32_t{1} << sub;
      }
      if (entered_here) {
        entries |= std::uint32_t{1} << sub;
      }
      if (!solver.solved) {
        unsolved |= std::uint32_t{1} << sub;
      }
    }
    split.bits[i] = b;
    split.masks[i] = mask;
    // (Only where the draws' entries count: the finer split relies on them.)
    split.contested[i] = entries_count ? unsolved & (entries | with_neighbours(b, subcells)) : 0U;
    done.fetch_add(1, std::memory_order_relaxed);
  });
  return status == ParallelStatus::Completed;
}

/// Whether IK reaches, with a valid configuration, one of the probe points of finer sub-cell
/// `fine` of sub-cell `sub` of `cell`: the centres of its halves along every axis (16, or 32
/// with a roll). The first-joint bins found are added to `mask`.
bool probe_fine_subcell(const ReachabilityMap4d& map, const Map4dBuildOptions& options,
                        CellSolver& solver, std::uint64_t cell, std::uint32_t sub,
                        std::uint32_t fine, std::uint32_t& mask) {
  const std::uint32_t points = map4d_subcells_per_cell(map.grid);
  for (std::uint32_t p = 0; p < points; ++p) {
    const std::uint32_t m =
        solver.mask(map.grid, map.symmetry, *options.solver, options.validator,
                    map4d_fine_probe_pose(map.grid, map.symmetry, cell, sub, fine, p));
    if (m != 0) {
      mask |= m;
      return true;
    }
  }
  return false;
}

/// Splits the contested sub-cells of `split` once more (see map4d_builder.hpp): a second pass
/// over the draws finds the finer sub-cells they entered, and each finer sub-cell is decided as
/// the sub-cells were. `slot` is scratch of one entry per cell. False when cancelled.
bool split_contested(const KinematicChain& chain, const ReachabilityMap4d& map,
                     const Map4dBuildOptions& options, std::uint64_t total,
                     std::vector<std::uint32_t>& slot,
                     std::vector<std::optional<DrawWorker>>& workers,
                     std::vector<std::optional<CellSolver>>& solvers, EdgeSplit& split,
                     Map4dBuildResult& result) {
  const auto t0 = std::chrono::steady_clock::now();
  const std::size_t n = split.cells.size();
  std::fill(slot.begin(), slot.end(), 0U);
  split.fine_first.assign(n, 0);
  std::vector<std::uint32_t> contested_edges;
  std::uint64_t pairs = 0;
  for (std::size_t i = 0; i < n; ++i) {
    if (split.contested[i] != 0) {
      split.fine_first[i] = pairs;
      pairs += static_cast<std::uint64_t>(std::popcount(split.contested[i]));
      contested_edges.push_back(static_cast<std::uint32_t>(i));
      slot[split.cells[i]] = static_cast<std::uint32_t>(i) + 1U;
    }
  }
  split.fine_bits.assign(pairs, 0);
  if (pairs == 0) {
    return true;
  }
  // The finer sub-cells the draws entered (the same draws as the first pass).
  std::vector<std::uint32_t> entered(pairs, 0);
  std::atomic<std::uint64_t> drawn{0};
  ParallelOptions draws;
  draws.threads = options.threads;
  draws.cancel = options.cancel;
  poll_progress(draws, options.on_redraw_progress, drawn, total, t0);
  const ParallelStatus redraw = for_each_draw(
      chain, map.symmetry, map.grid, options, total, draws, workers, drawn,
      [&](DrawWorker&, const Map4dCoordinates& c, std::uint64_t cell) {
        const std::uint32_t s = slot[cell];
        if (s == 0) {
          return;
        }
        const std::uint32_t contested = split.contested[s - 1];
        const std::uint32_t sub = map4d_subcell(map.grid, c);
        if (((contested >> sub) & 1U) == 0) {
          return;
        }
        const std::uint32_t below = contested & ((std::uint32_t{1} << sub) - 1U);
        std::atomic_ref<std::uint32_t>(
            entered[split.fine_first[s - 1] + static_cast<std::uint64_t>(std::popcount(below))])
            .fetch_or(std::uint32_t{1} << map4d_fine_subcell(map.grid, c),
                      std::memory_order_relaxed);
      });
  if (redraw != ParallelStatus::Completed) {
    return false;
  }
  const std::uint32_t subcells = map4d_subcells_per_cell(map.grid);
  std::atomic<std::uint64_t> done{0};
  ParallelOptions loop = solve_loop(options, 4);
  poll_progress(loop, options.on_fine_progress, done, pairs, std::chrono::steady_clock::now());
  solvers.resize(std::max(solvers.size(), parallel_worker_count(contested_edges.size(), loop)));
  std::atomic<std::uint64_t> probed_total{0};
  const ParallelStatus status =
      parallel_for(contested_edges.size(), loop, [&](std::size_t w, std::size_t k) {
        if (!solvers[w]) {
          solvers[w].emplace(*options.solver, options.validator);
        }
        CellSolver& solver = *solvers[w];
        const std::size_t i = contested_edges[k];
        const std::uint64_t c = split.cells[i];
        std::uint64_t at = split.fine_first[i];
        std::uint64_t probed = 0;
        for (std::uint32_t sub = 0; sub < subcells; ++sub) {
          if (((split.contested[i] >> sub) & 1U) == 0) {
            continue;
          }
          std::uint32_t valid = 0;
          std::uint32_t unsolved = 0;
          for (std::uint32_t f = 0; f < subcells; ++f) {
            const std::uint32_t m =
                solver.mask(map.grid, map.symmetry, *options.solver, options.validator,
                            map4d_fine_subcell_pose(map.grid, map.symmetry, c, sub, f));
            split.masks[i] |= m;
            valid |= m != 0 ? std::uint32_t{1} << f : 0U;
            unsolved |= !solver.solved ? std::uint32_t{1} << f : 0U;
          }
          std::uint32_t bits = valid;
          if (options.probe_contested) {
            // The finer sub-cells next to a reachable one or to one the draws entered: reachable
            // when IK reaches one of their probe points.
            const std::uint32_t near = unsolved & with_neighbours(valid | entered[at], subcells);
            for (std::uint32_t f = 0; f < subcells; ++f) {
              if (((near >> f) & 1U) != 0 &&
                  probe_fine_subcell(map, options, solver, c, sub, f, split.masks[i])) {
                bits |= std::uint32_t{1} << f;
              }
            }
            probed += static_cast<std::uint64_t>(std::popcount(near));
          } else {
            // A finer sub-cell IK finds no configuration for is kept where the draws entered it
            // or one next to it: the edge passes there, and draws pile up along it.
            bits |= unsolved & with_neighbours(entered[at], subcells);
          }
          split.fine_bits[at++] = bits;
          done.fetch_add(1, std::memory_order_relaxed);
        }
        probed_total.fetch_add(probed, std::memory_order_relaxed);
      });
  result.probed += probed_total.load();
  result.fine_solved += pairs * subcells;
  return status == ParallelStatus::Completed;
}

/// Writes `split` into `map`: the edge cells' masks, the split cells and the finer sub-cells.
void apply_split(ReachabilityMap4d& map, const EdgeSplit& split, Map4dBuildResult& result) {
  const std::uint32_t subcells = map4d_subcells_per_cell(map.grid);
  const std::uint32_t all = map4d_all_subcells(map.grid);
  map.split_cells.clear();
  map.split_bits.clear();
  map.fine_subcells.clear();
  map.fine_bits.clear();
  for (std::size_t i = 0; i < split.cells.size(); ++i) {
    const std::uint64_t c = split.cells[i];
    std::uint32_t bits = split.bits[i];
    bool fine = false;
    std::uint64_t at = split.fine_first.empty() ? 0U : split.fine_first[i];
    const std::size_t first_fine = map.fine_subcells.size();
    for (std::uint32_t sub = 0; sub < subcells && !split.fine_bits.empty(); ++sub) {
      if (((split.contested[i] >> sub) & 1U) == 0) {
        continue;
      }
      const std::uint32_t f = split.fine_bits[at++];
      bits = f != 0 ? bits | (std::uint32_t{1} << sub) : bits & ~(std::uint32_t{1} << sub);
      if (f != 0 && f != all) {
        map.fine_subcells.push_back(map4d_fine_key(c, sub));
        map.fine_bits.push_back(f);
        fine = true;
      }
    }
    map.cells[c] = bits != 0 ? split.masks[i] : 0U;
    if (bits != 0 && (bits != all || fine)) {
      map.split_cells.push_back(c);
      map.split_bits.push_back(bits);
    } else {
      map.fine_subcells.resize(first_fine);
      map.fine_bits.resize(first_fine);
    }
  }
  result.split = map.split_cells.size();
  result.fine = map.fine_subcells.size();
  result.subcells_solved += split.cells.size() * subcells;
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
  // Draws per cell, valid or not: the refinement's measure of how much of a cell is reached.
  std::vector<std::uint32_t> hits(options.solver != nullptr ? map.cells.size() : 0, 0U);
  // For the split of the edge cells: the sub-cells each cell's draws entered, valid or not.
  const bool split = options.solver != nullptr && options.split_edges;
  std::vector<std::uint32_t> entered(split ? map.cells.size() : 0, 0U);

  ParallelOptions loop;
  loop.threads = options.threads;
  loop.cancel = options.cancel;
  std::vector<std::optional<DrawWorker>> workers;
  std::atomic<std::uint64_t> done{0};
  poll_progress(loop, options.on_progress, done, total, t0);
  const ParallelStatus status = for_each_draw(
      chain, symmetry, map.grid, options, total, loop, workers, done,
      [&](DrawWorker& worker, const Map4dCoordinates& c, std::uint64_t cell) {
        // The configuration turned to the canonical pose: its first joint at -sign * psi.
        const double q1 = -symmetry.axis_sign * c.azimuth;
        const std::uint32_t bit = std::uint32_t{1} << joint1_bin(map.grid, q1);
        std::atomic_ref<std::uint32_t> mask(map.cells[cell]);
        if (!hits.empty()) {
          std::atomic_ref<std::uint32_t>(hits[cell]).fetch_add(1, std::memory_order_relaxed);
        }
        if (split) {
          const std::uint32_t sub = std::uint32_t{1} << map4d_subcell(map.grid, c);
          std::atomic_ref<std::uint32_t> seen(entered[cell]);
          if ((seen.load(std::memory_order_relaxed) & sub) == 0) {
            seen.fetch_or(sub, std::memory_order_relaxed);
          }
        }
        if ((mask.load(std::memory_order_relaxed) & bit) != 0) {
          return;
        }
        if (options.validator != nullptr) {
          worker.q[0] = q1;
          ++worker.checks;
          if (!options.validator->is_valid(worker.q, *worker.validity)) {
            return;
          }
        }
        mask.fetch_or(bit, std::memory_order_relaxed);
      });
  result.complete = status == ParallelStatus::Completed;
  for (const std::optional<DrawWorker>& w : workers) {
    if (w) {
      result.outside += w->outside;
      result.checks += w->checks;
    }
  }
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
      const ParallelOptions refine = solve_loop(options, 64);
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
    EdgeSplit edges;
    result.complete = split_edge_cells(map, drawn, entered, options, solvers, edges);
    std::vector<std::uint32_t>().swap(drawn);
    std::vector<std::uint32_t>().swap(entered);
    if (result.complete && options.split_contested) {
      result.complete =
          split_contested(chain, map, options, total, hits, workers, solvers, edges, result);
    }
    if (result.complete) {
      apply_split(map, edges, result);
    }
  }
  result.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return result;
}

}  // namespace reuleaux
