// SPDX-License-Identifier: BSD-3-Clause
#pragma once

// Pieces shared by the `reuleaux map ...` subcommands: robot + solver + validity setup, the map
// build with progress, checkpoints and clean interruption, and small output helpers.

#include "reuleaux/core/reachability_map.hpp"
#include "reuleaux/robot/ik.hpp"
#include "reuleaux/robot/kinematic_chain.hpp"
#include "reuleaux/robot/state_validity.hpp"

#include "robot_args.hpp"
#include <CLI/CLI.hpp>

#include <filesystem>
#include <functional>
#include <memory>
#include <optional>
#include <string>

namespace reuleaux::cli {

inline constexpr const char* kToolVersion = "reuleaux 0.1.0";

/// Options of a map build (`map create`, `map capability ROBOT.urdf`).
struct MapBuildArgs {
  RobotArgs robot;
  double resolution_m = 0.08;
  double radius_m = 0.0;
  bool ball = false;
  std::string grid = "centred";
  std::string ik = "auto";
  std::string samples = "reuleaux50";
  std::size_t threads = 0;
  bool no_collision = false;
  bool resume = false;
  bool all_solutions = false;
  double max_memory_gib = 8.0;
  double checkpoint_interval_s = 30.0;
  std::size_t chunk_voxels = 32;
};

/// Adds ROBOT.urdf, the chain options and the build options to `app`.
void add_map_build_options(CLI::App& app, MapBuildArgs& args);

/// Adds --ik and --no-collision (for commands that solve poses without building).
void add_solver_options(CLI::App& app, std::string& ik, bool& no_collision);

/// A loaded robot, its chain, IK solver and validity check. Held by pointer so that the solver's
/// and validator's references into the model and chain stay valid.
struct RobotSetup {
  std::unique_ptr<LoadedRobot> robot;
  std::unique_ptr<KinematicChain> chain;
  std::unique_ptr<IkSolver> solver;
  std::unique_ptr<StateValidator> validator;  ///< null when collisions are not checked
  std::string solver_spec;
  std::string collision;  ///< "self" or "none"
  std::string urdf_sha256;
};

/// Loads the robot and its chain (no solver yet).
[[nodiscard]] RobotSetup load_robot_setup(const RobotArgs& args);

/// Makes the solver (`ik` as for make_ik_solver) and, unless `no_collision`, the self-collision
/// validator of a loaded setup.
void add_solver(RobotSetup& setup, const std::string& ik, bool no_collision);

/// Loads the robot and makes its solver (`ik` as for make_ik_solver) and, unless `no_collision`,
/// its self-collision validator. Warnings go to stderr.
[[nodiscard]] RobotSetup setup_robot(const RobotArgs& args, const std::string& ik,
                                     bool no_collision);

/// The self-collision validator for a chain, or null when this build has no collision checker.
[[nodiscard]] std::unique_ptr<StateValidator> make_collision_validator(const LoadedRobot& robot,
                                                                       const KinematicChain& chain);

/// Voxel filter removing voxels inside the robot's own body, or empty when not available.
[[nodiscard]] std::function<bool(const Vector3&)> make_body_voxel_filter(
    const LoadedRobot& robot, const KinematicChain& chain);

/// Builds the map described by `args`, checkpointing next to `output` (`output`.checkpoint).
/// Validates the plan and the output before making the solver when `setup` has none yet.
/// Returns nothing when interrupted by SIGINT/SIGTERM (a checkpoint has then been written).
[[nodiscard]] std::optional<ReachabilityMap> build_map(const MapBuildArgs& args, RobotSetup& setup,
                                                       const std::filesystem::path& output);

/// The checkpoint file of an output file.
[[nodiscard]] std::filesystem::path checkpoint_path(const std::filesystem::path& output);

/// Writes text to `path` atomically (partial file + rename). Throws reuleaux::Error.
void write_text_file(const std::filesystem::path& path, const std::string& text);

/// "Red 12 (3.1%) Yellow ..." lines of the D histogram of a map.
[[nodiscard]] std::string histogram_text(const ReachabilityMap& map);

/// Loads the chain for a map: the user's options, defaulting base/tip/tool to the map's metadata.
[[nodiscard]] RobotSetup setup_robot_for_map(RobotArgs args, const ReachabilityMap& map,
                                             const std::string& ik, bool no_collision);

}  // namespace reuleaux::cli
