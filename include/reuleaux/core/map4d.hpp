// SPDX-License-Identifier: BSD-3-Clause
#pragma once

/// @file
/// The 4-D reachability map: a forward and an inverse map in one, for arms whose first joint
/// turns about the vertical axis of the chain's base (after RM4D, Rudorfer et al., ICRA 2025).
///
/// Turning the first joint by an angle turns the whole arm, and so its tool, rigidly about that
/// axis. A tool pose T therefore says no more about reachability than its *canonical* form, the
/// pose turned about the axis until the tool axis a (the last joint's axis, in the tool frame
/// `tool_axis`) points along +x in the horizontal plane:
///
///   psi = atan2(a_y, a_x)               the azimuth of the tool axis (0 when a is vertical)
///   p*  = Rz(-psi) (p - axis_point)     the canonical position: x*, y*, and the height z
///   tilt = acos(a_z)                    the angle of the tool axis from +z, in [0, pi]
///
/// and, when the rotation about the tool axis is not free, the roll: the angle of the tool's
/// `roll_reference` axis (turned by Rz(-psi)) about the canonical tool axis
/// a* = (sin tilt, 0, cos tilt), measured from +y towards a* x +y.
///
/// The rotation about the tool axis is free when the last joint turns fully about a line through
/// the tool's origin: turning it then spins the tool in place. The map's cells are then
/// (z, tilt, x*, y*); otherwise (z, tilt, x*, y*, roll).
///
/// A configuration q reaching the canonical pose reaches T = Rz(psi) * canonical with its first
/// joint moved by psi (times the axis sign): q1 = q1* + sign * psi. A first joint with a full
/// turn of range always allows that; a limited one (e.g. +-170 deg) does not, so each cell keeps
/// the set of first-joint angles q1* with which it was reached, as a mask of `joint1_bins` bins
/// over [-pi, pi), and T is reachable when one bin's centre, moved by sign * psi, lies within the
/// joint's limits.

#include "reuleaux/core/reachability_map.hpp"
#include "reuleaux/core/types.hpp"

#include <array>
#include <cstdint>
#include <optional>
#include <vector>

namespace reuleaux {

/// The most joint-1 bins a cell's mask holds.
inline constexpr std::uint32_t kMaxJoint1Bins = 32;

/// The symmetries a 4-D map relies on, in the chain's base frame.
struct Map4dSymmetry {
  /// A point on the first joint's axis (m); the axis is the base frame's z direction.
  Vector3 axis_point = Vector3::Zero();
  /// +1 when increasing the first joint turns the arm counter-clockwise about +z, -1 otherwise.
  double axis_sign = 1.0;
  double joint1_lower = 0.0;  ///< rad
  double joint1_upper = 0.0;  ///< rad
  /// The tool axis (unit) in the tool frame: the direction of the last joint's axis.
  Vector3 tool_axis = Vector3::UnitZ();
  /// True when the last joint turns fully about a line through the tool's origin.
  bool free_roll = false;
  /// A unit vector of the tool frame perpendicular to tool_axis; measures the roll.
  Vector3 roll_reference = Vector3::UnitX();

  /// True when the first joint's range covers a full turn (no mask is needed).
  [[nodiscard]] bool joint1_full_turn() const noexcept;

  friend bool operator==(const Map4dSymmetry&, const Map4dSymmetry&) = default;
};

/// The cells of a 4-D map: a regular grid over z, tilt, x*, y* (and roll).
struct Map4dGrid {
  double position_step_m = 0.05;  ///< edge of a cell in z, x* and y*
  double z_min_m = 0.0;           ///< lower end of the z range (base frame)
  std::uint32_t z_cells = 0;
  /// x* and y* span [-planar_radius_m, planar_radius_m] around the first joint's axis.
  double planar_radius_m = 0.0;
  std::uint32_t planar_cells = 0;  ///< cells along x* (and along y*)
  std::uint32_t tilt_cells = 36;   ///< over [0, pi]
  std::uint32_t roll_cells = 1;    ///< over [-pi, pi); 1 when the roll is free
  /// Bins of the first-joint mask over [-pi, pi); 1 when the first joint turns fully.
  std::uint32_t joint1_bins = 1;

  /// z_cells * tilt_cells * planar_cells^2 * roll_cells.
  [[nodiscard]] std::uint64_t cell_count() const noexcept;

  friend bool operator==(const Map4dGrid&, const Map4dGrid&) = default;
};

/// The canonical coordinates of a tool pose (see the file comment).
struct Map4dCoordinates {
  double z = 0.0;        ///< m, base frame
  double tilt = 0.0;     ///< rad, [0, pi]
  double x = 0.0;        ///< x*, m
  double y = 0.0;        ///< y*, m
  double roll = 0.0;     ///< rad, [-pi, pi]
  double azimuth = 0.0;  ///< psi, rad: the turn from the canonical pose to the pose
};

/// The canonical coordinates of T_base_tool.
[[nodiscard]] Map4dCoordinates map4d_coordinates(const Map4dSymmetry& symmetry,
                                                 const Pose& T_base_tool) noexcept;

/// The cell holding `c`, or nothing outside the grid.
[[nodiscard]] std::optional<std::uint64_t> map4d_cell(const Map4dGrid& grid,
                                                      const Map4dCoordinates& c) noexcept;

/// A cell's place along each axis of the grid.
struct Map4dCellPlace {
  std::uint32_t z = 0;
  std::uint32_t tilt = 0;
  std::uint32_t x = 0;
  std::uint32_t y = 0;
  std::uint32_t roll = 0;
};

[[nodiscard]] Map4dCellPlace map4d_place(const Map4dGrid& grid, std::uint64_t cell) noexcept;
[[nodiscard]] std::uint64_t map4d_index(const Map4dGrid& grid, const Map4dCellPlace& p) noexcept;

/// The canonical tool pose (azimuth 0) at the centre of `cell`, in the chain's base frame. With
/// a free roll, the tool's roll reference lies along +y.
[[nodiscard]] Pose map4d_cell_pose(const Map4dGrid& grid, const Map4dSymmetry& symmetry,
                                   std::uint64_t cell) noexcept;

/// Sub-cells per cell when a cell is split in two along each of its axes: 16, or 32 when the
/// roll is a dimension.
[[nodiscard]] std::uint32_t map4d_subcells_per_cell(const Map4dGrid& grid) noexcept;

/// The bits of every sub-cell of a cell (map4d_subcells_per_cell of them).
[[nodiscard]] std::uint32_t map4d_all_subcells(const Map4dGrid& grid) noexcept;

/// The sub-cell of its cell that `c` (inside the grid) lies in: bit 0 set in the upper half of
/// the cell along z, bit 1 along the tilt, 2 along x*, 3 along y*, 4 along the roll.
[[nodiscard]] std::uint32_t map4d_subcell(const Map4dGrid& grid,
                                          const Map4dCoordinates& c) noexcept;

/// The canonical tool pose at the centre of sub-cell `subcell` of `cell` (as map4d_cell_pose).
[[nodiscard]] Pose map4d_subcell_pose(const Map4dGrid& grid, const Map4dSymmetry& symmetry,
                                      std::uint64_t cell, std::uint32_t subcell) noexcept;

/// The finer sub-cell of its sub-cell that `c` (inside the grid) lies in, when a sub-cell is
/// split in two along each axis again (quarters of the cell): bits as map4d_subcell.
[[nodiscard]] std::uint32_t map4d_fine_subcell(const Map4dGrid& grid,
                                               const Map4dCoordinates& c) noexcept;

/// The canonical tool pose at the centre of finer sub-cell `fine` of sub-cell `subcell` of
/// `cell` (as map4d_cell_pose).
[[nodiscard]] Pose map4d_fine_subcell_pose(const Map4dGrid& grid, const Map4dSymmetry& symmetry,
                                           std::uint64_t cell, std::uint32_t subcell,
                                           std::uint32_t fine) noexcept;

/// The canonical tool pose at probe point `probe` of finer sub-cell `fine` of sub-cell
/// `subcell` of `cell`: the centre of the half of the finer sub-cell along each axis given by
/// the probe's bits (numbered as the sub-cells), an eighth of the cell from its other halves.
[[nodiscard]] Pose map4d_fine_probe_pose(const Map4dGrid& grid, const Map4dSymmetry& symmetry,
                                         std::uint64_t cell, std::uint32_t subcell,
                                         std::uint32_t fine, std::uint32_t probe) noexcept;

/// The canonical tool pose at the point of `cell` whose place along each axis (0: the cell's
/// lower end, 1: its upper end) is given by `at`: z, tilt, x*, y*, roll (unused without a roll).
[[nodiscard]] Pose map4d_cell_point_pose(const Map4dGrid& grid, const Map4dSymmetry& symmetry,
                                         std::uint64_t cell,
                                         const std::array<double, 5>& at) noexcept;

/// The key of sub-cell `subcell` of `cell` in ReachabilityMap4d::fine_subcells.
[[nodiscard]] constexpr std::uint64_t map4d_fine_key(std::uint64_t cell,
                                                     std::uint32_t subcell) noexcept {
  return cell * 32U + subcell;
}

/// The bin of a first-joint angle (rad, any value: wrapped into [-pi, pi)).
[[nodiscard]] std::uint32_t joint1_bin(const Map4dGrid& grid, double q1) noexcept;

/// The mask bits whose first-joint angle, moved by `turn` (rad), lies within the symmetry's
/// limits (all bits when the joint turns fully).
[[nodiscard]] std::uint32_t joint1_admissible_bins(const Map4dGrid& grid,
                                                   const Map4dSymmetry& symmetry,
                                                   double turn) noexcept;

struct ReachabilityMap4d {
  Map4dGrid grid;
  Map4dSymmetry symmetry;
  /// One mask per cell (cell_count() entries): bit b set when a valid configuration reaches the
  /// cell with its first joint in bin b. 0: unreachable.
  std::vector<std::uint32_t> cells;
  /// Cells on the edge of the reachable set, split into sub-cells (map4d_subcell) that answer
  /// on their own: `split_cells` ascending, and for each, `split_bits` with bit s set when
  /// sub-cell s is reachable (with the first-joint angles of the cell's mask, which is not 0).
  std::vector<std::uint64_t> split_cells;
  std::vector<std::uint32_t> split_bits;
  /// Reachable sub-cells of split cells through which the edge still passes, split once more
  /// (map4d_fine_subcell) and answering by their finer sub-cells: `fine_subcells` ascending, as
  /// map4d_fine_key(cell, subcell) of a split cell and a sub-cell whose split bit is set, and
  /// for each, `fine_bits` with bit f set when finer sub-cell f is reachable (neither 0 nor
  /// every finer sub-cell).
  std::vector<std::uint64_t> fine_subcells;
  std::vector<std::uint32_t> fine_bits;
  std::uint64_t configurations_sampled = 0;  ///< random configurations the build drew
  std::uint64_t seed = 0;                    ///< the build's random seed
  MapMetadata metadata;
};

/// What a 4-D map says about a tool pose.
struct Map4dAnswer {
  Map4dCoordinates coordinates;
  std::optional<std::uint64_t> cell;  ///< the cell holding the pose (none outside the grid)
  std::uint32_t mask = 0;             ///< the cell's first-joint mask
  bool split = false;                 ///< the cell is split: its sub-cell answered
  std::uint32_t subcell = 0;          ///< the sub-cell holding the pose, when split
  bool fine = false;                  ///< that sub-cell is split too: its finer sub-cell answered
  std::uint32_t fine_subcell = 0;     ///< the finer sub-cell holding the pose, when fine
  bool reachable = false;             ///< a bin of the mask is admissible for the pose
};

[[nodiscard]] Map4dAnswer query_map4d(const ReachabilityMap4d& map,
                                      const Pose& T_base_tool) noexcept;

/// The reachable sub-cells of `cell` (bit s for sub-cell s): its split bits when it is split,
/// every sub-cell when it is not and its mask is not 0, none otherwise.
[[nodiscard]] std::uint32_t map4d_subcell_bits(const ReachabilityMap4d& map,
                                               std::uint64_t cell) noexcept;

/// Cells whose mask is not 0.
[[nodiscard]] std::uint64_t reachable_cells(const ReachabilityMap4d& map) noexcept;

}  // namespace reuleaux
