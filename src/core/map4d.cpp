// SPDX-License-Identifier: BSD-3-Clause
#include "reuleaux/core/map4d.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <numbers>

namespace reuleaux {
namespace {

constexpr double kPi = std::numbers::pi;
constexpr double kTwoPi = 2.0 * std::numbers::pi;

/// The index of `v` among `cells` equal cells starting at `lo` of width `step`, if within.
std::optional<std::uint32_t> bin_of(double v, double lo, double step, std::uint32_t cells) {
  const double f = std::floor((v - lo) / step);
  if (!(f >= 0.0) || f >= static_cast<double>(cells)) {
    return std::nullopt;
  }
  return static_cast<std::uint32_t>(f);
}

/// `a` wrapped into [-pi, pi).
double wrap(double a) noexcept {
  const double w = a - kTwoPi * std::floor((a + kPi) / kTwoPi);
  return w >= kPi ? w - kTwoPi : w;
}

/// The place of `cell` among the map's split cells, if it is split.
std::optional<std::size_t> split_index(const ReachabilityMap4d& map, std::uint64_t cell) noexcept {
  const auto it = std::lower_bound(map.split_cells.begin(), map.split_cells.end(), cell);
  if (it == map.split_cells.end() || *it != cell) {
    return std::nullopt;
  }
  return static_cast<std::size_t>(it - map.split_cells.begin());
}

}  // namespace

bool Map4dSymmetry::joint1_full_turn() const noexcept {
  return joint1_upper - joint1_lower >= kTwoPi - 1e-9;
}

std::uint64_t Map4dGrid::cell_count() const noexcept {
  return std::uint64_t{z_cells} * tilt_cells * planar_cells * planar_cells * roll_cells;
}

Map4dCoordinates map4d_coordinates(const Map4dSymmetry& symmetry,
                                   const Pose& T_base_tool) noexcept {
  Map4dCoordinates c;
  const Vector3 a = T_base_tool.linear() * symmetry.tool_axis;
  const double horizontal = std::hypot(a.x(), a.y());
  c.azimuth = horizontal > 1e-12 ? std::atan2(a.y(), a.x()) : 0.0;
  const double cos_psi = std::cos(c.azimuth);
  const double sin_psi = std::sin(c.azimuth);
  const Vector3 p = T_base_tool.translation() - symmetry.axis_point;
  c.x = cos_psi * p.x() + sin_psi * p.y();
  c.y = -sin_psi * p.x() + cos_psi * p.y();
  c.z = T_base_tool.translation().z();
  c.tilt = std::atan2(horizontal, a.z());
  if (!symmetry.free_roll) {
    const Vector3 r = T_base_tool.linear() * symmetry.roll_reference;
    const Vector3 r_canonical(cos_psi * r.x() + sin_psi * r.y(), -sin_psi * r.x() + cos_psi * r.y(),
                              r.z());
    // Basis of the plane normal to a* = (sin tilt, 0, cos tilt): e1 = +y, e2 = a* x e1.
    const Vector3 e2(-std::cos(c.tilt), 0.0, std::sin(c.tilt));
    c.roll = std::atan2(r_canonical.dot(e2), r_canonical.y());
  }
  return c;
}

std::optional<std::uint64_t> map4d_cell(const Map4dGrid& grid, const Map4dCoordinates& c) noexcept {
  const double step = grid.position_step_m;
  const auto z = bin_of(c.z, grid.z_min_m, step, grid.z_cells);
  const auto x = bin_of(c.x, -grid.planar_radius_m, step, grid.planar_cells);
  const auto y = bin_of(c.y, -grid.planar_radius_m, step, grid.planar_cells);
  if (!z || !x || !y || grid.tilt_cells == 0 || grid.roll_cells == 0) {
    return std::nullopt;
  }
  const double tilt_step = kPi / grid.tilt_cells;
  const std::uint32_t t = std::min(bin_of(c.tilt, 0.0, tilt_step, grid.tilt_cells + 1).value_or(0),
                                   grid.tilt_cells - 1);
  std::uint32_t r = 0;
  if (grid.roll_cells > 1) {
    r = std::min(
        bin_of(wrap(c.roll), -kPi, kTwoPi / grid.roll_cells, grid.roll_cells + 1).value_or(0),
        grid.roll_cells - 1);
  }
  return map4d_index(grid, {*z, t, *x, *y, r});
}

Map4dCellPlace map4d_place(const Map4dGrid& grid, std::uint64_t cell) noexcept {
  Map4dCellPlace p;
  p.roll = static_cast<std::uint32_t>(cell % grid.roll_cells);
  cell /= grid.roll_cells;
  p.y = static_cast<std::uint32_t>(cell % grid.planar_cells);
  cell /= grid.planar_cells;
  p.x = static_cast<std::uint32_t>(cell % grid.planar_cells);
  cell /= grid.planar_cells;
  p.tilt = static_cast<std::uint32_t>(cell % grid.tilt_cells);
  p.z = static_cast<std::uint32_t>(cell / grid.tilt_cells);
  return p;
}

std::uint64_t map4d_index(const Map4dGrid& grid, const Map4dCellPlace& p) noexcept {
  std::uint64_t index = p.z;
  index = index * grid.tilt_cells + p.tilt;
  index = index * grid.planar_cells + p.x;
  index = index * grid.planar_cells + p.y;
  return index * grid.roll_cells + p.roll;
}

Pose map4d_cell_point_pose(const Map4dGrid& grid, const Map4dSymmetry& symmetry, std::uint64_t cell,
                           const std::array<double, 5>& at) noexcept {
  const Map4dCellPlace p = map4d_place(grid, cell);
  const double step = grid.position_step_m;
  const double tilt = (p.tilt + at[1]) * kPi / grid.tilt_cells;
  const double roll =
      grid.roll_cells > 1 ? -kPi + (p.roll + at[4]) * kTwoPi / grid.roll_cells : 0.0;
  // The canonical tool axis and the roll reference at `roll` from +y about it.
  const Vector3 axis(std::sin(tilt), 0.0, std::cos(tilt));
  const Vector3 e1 = Vector3::UnitY();
  const Vector3 e2(-std::cos(tilt), 0.0, std::sin(tilt));
  const Vector3 reference = std::cos(roll) * e1 + std::sin(roll) * e2;
  Eigen::Matrix3d world;
  world << axis, reference, axis.cross(reference);
  Eigen::Matrix3d tool;
  tool << symmetry.tool_axis, symmetry.roll_reference,
      symmetry.tool_axis.cross(symmetry.roll_reference);
  Pose T = Pose::Identity();
  T.linear() = world * tool.transpose();
  T.translation() = Vector3(symmetry.axis_point.x() - grid.planar_radius_m + (p.x + at[2]) * step,
                            symmetry.axis_point.y() - grid.planar_radius_m + (p.y + at[3]) * step,
                            grid.z_min_m + (p.z + at[0]) * step);
  return T;
}

Pose map4d_cell_pose(const Map4dGrid& grid, const Map4dSymmetry& symmetry,
                     std::uint64_t cell) noexcept {
  return map4d_cell_point_pose(grid, symmetry, cell, {0.5, 0.5, 0.5, 0.5, 0.5});
}

std::uint32_t map4d_subcells_per_cell(const Map4dGrid& grid) noexcept {
  return grid.roll_cells > 1 ? 32U : 16U;
}

std::uint32_t map4d_all_subcells(const Map4dGrid& grid) noexcept {
  const std::uint32_t n = map4d_subcells_per_cell(grid);
  return n >= 32 ? ~std::uint32_t{0} : (std::uint32_t{1} << n) - 1U;
}

namespace {

/// The sub-cell of `c` at `level` (1: halves of the cell, 2: halves of those): along each axis,
/// bit `level` of the place of `c` within its cell in 2^level parts.
std::uint32_t subcell_at(const Map4dGrid& grid, const Map4dCoordinates& c, int level) noexcept {
  const double step = grid.position_step_m;
  const double parts = std::ldexp(1.0, level);
  // The bit for v along an axis of cells of width w from lo, clamped to `cells` (the tilt of pi
  // and the roll of pi belong to the last cell).
  const auto bit = [parts](double v, double lo, double w, std::uint32_t cells) {
    const double u = (v - lo) / w;
    const double cell = std::clamp(std::floor(u), 0.0, static_cast<double>(cells) - 1.0);
    const double part = std::clamp(std::floor((u - cell) * parts), 0.0, parts - 1.0);
    return static_cast<std::uint32_t>(part) & 1U;
  };
  std::uint32_t s = bit(c.z, grid.z_min_m, step, grid.z_cells);
  s |= bit(c.tilt, 0.0, kPi / grid.tilt_cells, grid.tilt_cells) << 1U;
  s |= bit(c.x, -grid.planar_radius_m, step, grid.planar_cells) << 2U;
  s |= bit(c.y, -grid.planar_radius_m, step, grid.planar_cells) << 3U;
  if (grid.roll_cells > 1) {
    s |= bit(wrap(c.roll), -kPi, kTwoPi / grid.roll_cells, grid.roll_cells) << 4U;
  }
  return s;
}

}  // namespace

std::uint32_t map4d_subcell(const Map4dGrid& grid, const Map4dCoordinates& c) noexcept {
  return subcell_at(grid, c, 1);
}

std::uint32_t map4d_fine_subcell(const Map4dGrid& grid, const Map4dCoordinates& c) noexcept {
  return subcell_at(grid, c, 2);
}

Pose map4d_subcell_pose(const Map4dGrid& grid, const Map4dSymmetry& symmetry, std::uint64_t cell,
                        std::uint32_t subcell) noexcept {
  std::array<double, 5> at{};
  for (std::size_t axis = 0; axis < at.size(); ++axis) {
    at[axis] = ((subcell >> axis) & 1U) != 0 ? 0.75 : 0.25;
  }
  return map4d_cell_point_pose(grid, symmetry, cell, at);
}

namespace {

/// The place in its cell (0 to 1 along each axis) of the centre of finer sub-cell `fine` of
/// sub-cell `subcell`.
std::array<double, 5> fine_subcell_centre(std::uint32_t subcell, std::uint32_t fine) noexcept {
  std::array<double, 5> at{};
  for (std::size_t axis = 0; axis < at.size(); ++axis) {
    at[axis] = 0.125 + (((subcell >> axis) & 1U) != 0 ? 0.5 : 0.0) +
               (((fine >> axis) & 1U) != 0 ? 0.25 : 0.0);
  }
  return at;
}

}  // namespace

Pose map4d_fine_subcell_pose(const Map4dGrid& grid, const Map4dSymmetry& symmetry,
                             std::uint64_t cell, std::uint32_t subcell,
                             std::uint32_t fine) noexcept {
  return map4d_cell_point_pose(grid, symmetry, cell, fine_subcell_centre(subcell, fine));
}

Pose map4d_fine_probe_pose(const Map4dGrid& grid, const Map4dSymmetry& symmetry, std::uint64_t cell,
                           std::uint32_t subcell, std::uint32_t fine,
                           std::uint32_t probe) noexcept {
  std::array<double, 5> at = fine_subcell_centre(subcell, fine);
  for (std::size_t axis = 0; axis < at.size(); ++axis) {
    at[axis] += ((probe >> axis) & 1U) != 0 ? 0.0625 : -0.0625;
  }
  return map4d_cell_point_pose(grid, symmetry, cell, at);
}

std::uint32_t joint1_bin(const Map4dGrid& grid, double q1) noexcept {
  if (grid.joint1_bins <= 1) {
    return 0;
  }
  const double width = kTwoPi / grid.joint1_bins;
  const auto b = static_cast<std::uint32_t>(std::floor((wrap(q1) + kPi) / width));
  return std::min(b, grid.joint1_bins - 1);
}

std::uint32_t joint1_admissible_bins(const Map4dGrid& grid, const Map4dSymmetry& symmetry,
                                     double turn) noexcept {
  if (grid.joint1_bins <= 1 || symmetry.joint1_full_turn()) {
    return grid.joint1_bins >= 32 ? ~std::uint32_t{0}
                                  : (std::uint32_t{1} << std::max(grid.joint1_bins, 1U)) - 1U;
  }
  const double width = kTwoPi / grid.joint1_bins;
  std::uint32_t bits = 0;
  for (std::uint32_t b = 0; b < grid.joint1_bins; ++b) {
    // The bin's centre moved by the turn, then the 2 pi equivalent nearest the limits' middle.
    const double q = -kPi + (b + 0.5) * width + turn;
    const double middle = 0.5 * (symmetry.joint1_lower + symmetry.joint1_upper);
    const double v = middle + wrap(q - middle);
    if (v >= symmetry.joint1_lower && v <= symmetry.joint1_upper) {
      bits |= std::uint32_t{1} << b;
    }
  }
  return bits;
}

Map4dAnswer query_map4d(const ReachabilityMap4d& map, const Pose& T_base_tool) noexcept {
  Map4dAnswer answer;
  answer.coordinates = map4d_coordinates(map.symmetry, T_base_tool);
  answer.cell = map4d_cell(map.grid, answer.coordinates);
  if (!answer.cell || *answer.cell >= map.cells.size()) {
    answer.cell.reset();
    return answer;
  }
  answer.mask = map.cells[*answer.cell];
  const double turn = map.symmetry.axis_sign * answer.coordinates.azimuth;
  answer.reachable = (answer.mask & joint1_admissible_bins(map.grid, map.symmetry, turn)) != 0;
  if (!answer.reachable) {
    return answer;
  }
  if (const std::optional<std::size_t> i = split_index(map, *answer.cell)) {
    answer.split = true;
    answer.subcell = map4d_subcell(map.grid, answer.coordinates);
    answer.reachable =
        *i < map.split_bits.size() && ((map.split_bits[*i] >> answer.subcell) & 1U) != 0;
    if (!answer.reachable || map.fine_subcells.empty()) {
      return answer;
    }
    const std::uint64_t key = map4d_fine_key(*answer.cell, answer.subcell);
    const auto it = std::lower_bound(map.fine_subcells.begin(), map.fine_subcells.end(), key);
    const auto f = static_cast<std::size_t>(it - map.fine_subcells.begin());
    if (it != map.fine_subcells.end() && *it == key && f < map.fine_bits.size()) {
      answer.fine = true;
      answer.fine_subcell = map4d_fine_subcell(map.grid, answer.coordinates);
      answer.reachable = ((map.fine_bits[f] >> answer.fine_subcell) & 1U) != 0;
    }
  }
  return answer;
}

std::uint32_t map4d_subcell_bits(const ReachabilityMap4d& map, std::uint64_t cell) noexcept {
  if (cell >= map.cells.size() || map.cells[cell] == 0) {
    return 0;
  }
  if (const std::optional<std::size_t> i = split_index(map, cell)) {
    return *i < map.split_bits.size() ? map.split_bits[*i] : 0U;
  }
  return map4d_all_subcells(map.grid);
}

std::uint64_t reachable_cells(const ReachabilityMap4d& map) noexcept {
  return static_cast<std::uint64_t>(
      std::count_if(map.cells.begin(), map.cells.end(), [](std::uint32_t m) { return m != 0; }));
}

}  // namespace reuleaux
