// SPDX-License-Identifier: BSD-3-Clause
#pragma once

/// @file
/// Building a 4-D reachability map (core/map4d.hpp) by forward kinematics: random joint
/// configurations with the first joint at 0 are drawn within the other joints' limits; each
/// tool pose is brought to its canonical form, and its cell records the first-joint angle that
/// reaches the canonical pose once the configuration (with that angle) passes the validity
/// check (self-collision). The check runs only for configurations that would set a bit not yet
/// set, so most draws cost one forward kinematics.
///
/// The result is the union over all draws, so it is the same for any number of threads: draw i
/// comes from a generator seeded by the build's seed and i's block of draws.
///
/// Random draws leave two kinds of error at the edges of the reachable set: a cell only partly
/// reachable is marked whole, and a reachable cell that few configurations enter (those whose
/// tool axis is near vertical, where tilt cells are small) may be missed. With an IK solver,
/// refinement passes then decide every cell on that edge (a marked cell next to an unmarked one,
/// or the reverse) by the exact answer at its centre: IK with the limits and the validity check,
/// the first joint's angles taken from the solutions.
///
/// The cells still on that edge after the refinement are then split in two along each axis, and
/// each sub-cell is decided on its own: reachable when IK reaches its centre with a valid
/// configuration, or when a draw entered it and IK at its centre found no configuration at all
/// (the reachable set's boundary passes through it; where IK finds configurations that are all
/// invalid, that answer stands). The map's answers on its edge are then as fine as half a cell.
///
/// Where the edge of the reach still passes through a sub-cell (IK finds no configuration at its
/// centre, and a draw entered it or a reachable sub-cell lies next to it) that sub-cell is split
/// once more, into finer sub-cells a quarter of the cell wide. A second pass over the same draws
/// finds the finer sub-cells they entered; a finer sub-cell is reachable when IK reaches its
/// centre with a valid configuration, or when IK finds no configuration there and a draw
/// entered it or a finer sub-cell next to it (the draws pile up along the edge of the reach).
/// There the map's answers are as fine as a quarter of a cell. With `probe_contested`, the
/// finer sub-cells IK finds no configuration for at their centre, and that lie next to a
/// reachable finer sub-cell or to one a draw entered, are decided by IK instead of by the
/// draws: reachable when IK reaches one of 16 (32 with a roll) probe points inside them, the
/// centres of their halves, with a valid configuration. That follows thin reachable slivers
/// along the edge better than the sparse draws (fk accuracy up by 0.16-0.5 points on the UR5
/// and the MH5, BENCHMARKS.md), at the cost of the probes' IK.

#include "reuleaux/core/map4d.hpp"
#include "reuleaux/robot/ik.hpp"
#include "reuleaux/robot/kinematic_chain.hpp"
#include "reuleaux/robot/state_validity.hpp"

#include <atomic>
#include <cstdint>
#include <functional>

namespace reuleaux {

struct Map4dBuildOptions {
  double position_step_m = 0.04;               ///< cell edge in z, x*, y*
  double tilt_step_rad = 0.0872664626;         ///< 5 deg
  double roll_step_rad = 0.523598776;          ///< 30 deg, when the roll is not free
  std::uint32_t joint1_bins = kMaxJoint1Bins;  ///< when the first joint does not turn fully
  /// Configurations to draw; 0: configurations_per_cell times the grid's cells.
  std::uint64_t configurations = 0;
  double configurations_per_cell = 8.0;
  std::uint64_t seed = 1;
  std::size_t threads = 0;                                   ///< 0: all cores
  const StateValidator* validator = nullptr;                 ///< e.g. self-collision; null: none
  std::uint64_t max_memory_bytes = std::uint64_t{8} << 30U;  ///< refuse larger grids
  /// Optional: decides the cells on the edge of the reachable set by IK at their centres (see
  /// the file comment). Must be built for the chain.
  const IkSolver* solver = nullptr;
  std::size_t refine_passes = 2;  ///< passes of that refinement (each may move the edge)
  /// With a solver: split the cells left on the edge into sub-cells (see the file comment).
  bool split_edges = true;
  /// With split_edges: split the sub-cells the edge passes through once more.
  bool split_contested = true;
  /// With split_contested: decide the finer sub-cells whose centre IK cannot reach by IK at
  /// probe points inside them (see the file comment).
  bool probe_contested = false;
  const std::atomic<bool>* cancel = nullptr;
  /// Called about every 0.2 s with the configurations drawn so far and the total.
  std::function<void(std::uint64_t done, std::uint64_t total, double elapsed_s)> on_progress;
  /// Called about every 0.2 s while the edge cells are split, with the cells split so far and
  /// the total; elapsed_s counts from the start of the split.
  std::function<void(std::uint64_t done, std::uint64_t total, double elapsed_s)> on_split_progress;
  /// Called about every 0.2 s while the configurations are drawn again for the finer split, as
  /// on_progress; elapsed_s counts from the start of that pass.
  std::function<void(std::uint64_t done, std::uint64_t total, double elapsed_s)> on_redraw_progress;
  /// Called about every 0.2 s while the sub-cells the edge passes through are split, with the
  /// sub-cells split so far and the total; elapsed_s counts from the start of that split.
  std::function<void(std::uint64_t done, std::uint64_t total, double elapsed_s)> on_fine_progress;
};

/// The grid a build with `options` uses for `chain`: z and the planar radius span the tool
/// positions of `probe` random configurations plus 5 % of the reach and one cell.
[[nodiscard]] Map4dGrid plan_map4d_grid(const KinematicChain& chain, const Map4dSymmetry& symmetry,
                                        const Map4dBuildOptions& options,
                                        std::uint64_t probe = 200000);

struct Map4dBuildResult {
  bool complete = false;  ///< false when cancelled (the map is then partial)
  ReachabilityMap4d map;
  std::uint64_t outside = 0;          ///< draws whose tool fell outside the grid (should be 0)
  std::uint64_t checks = 0;           ///< validity checks run
  std::uint64_t refined = 0;          ///< cells decided by IK at their centres
  std::uint64_t added = 0;            ///< of them, cells no draw had marked that IK found reachable
  std::uint64_t removed = 0;          ///< of them, marked cells whose centre IK found unreachable
  std::uint64_t split = 0;            ///< edge cells split into sub-cells (map.split_cells)
  std::uint64_t subcells_solved = 0;  ///< sub-cell centres solved by IK
  std::uint64_t fine = 0;             ///< sub-cells split once more (map.fine_subcells)
  std::uint64_t fine_solved = 0;      ///< finer sub-cell centres solved by IK
  std::uint64_t probed = 0;           ///< finer sub-cells decided by probe points
  double seconds = 0.0;
};

/// Builds the 4-D map of `chain` with `symmetry` (from map4d_symmetry). The metadata is left for
/// the caller. Throws reuleaux::Error for invalid steps or a grid above max_memory_bytes.
[[nodiscard]] Map4dBuildResult build_map4d(const KinematicChain& chain,
                                           const Map4dSymmetry& symmetry,
                                           const Map4dBuildOptions& options);

}  // namespace reuleaux
