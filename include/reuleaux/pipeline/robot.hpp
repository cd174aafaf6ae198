// SPDX-License-Identifier: BSD-3-Clause
#pragma once

/// @file
/// Loading a robot and choosing its arm chain, as every front end (command line, Python, viewer
/// server) does: the URDF (and SRDF), the chain from an SRDF group or from base/tip links (with
/// defaults), the tool offset, the positions of joints outside the chain and the
/// allowed-collision matrix file.

#include "reuleaux/core/types.hpp"
#include "reuleaux/robot/kinematic_chain.hpp"
#include "reuleaux/robot/robot_model.hpp"
#include "reuleaux/robot/semantic_model.hpp"

#include <filesystem>
#include <memory>
#include <optional>
#include <string>
#include <utility>
#include <vector>

namespace reuleaux::pipeline {

/// How the robot and its chain are chosen.
struct RobotRequest {
  std::filesystem::path urdf;  ///< robot description (required)
  std::filesystem::path srdf;  ///< semantic description; empty: none
  /// SRDF planning group naming the chain. Empty: the SRDF's only serial group when it has
  /// exactly one (and no base or tip link is given), else base_link / tip_link.
  std::string group;
  std::string base_link;  ///< empty: the group's base, else the root link
  std::string tip_link;  ///< empty: the group's tip, else the default tool frame (default_tip_link)
  std::optional<Pose> T_tip_tool;  ///< tool offset after the tip; nullopt: none (or the group's)
  /// Folders searched for package:// URIs, in order (the caller appends ROS_PACKAGE_PATH).
  std::vector<std::filesystem::path> package_paths;
  /// Positions of joints outside the chain (rad or m), e.g. a torso height.
  std::vector<std::pair<std::string, double>> fixed_joints;
  /// Allowed-collision matrix written by `reuleaux collision analyse`; empty: adjacent links and
  /// the SRDF's pairs.
  std::filesystem::path acm_file;
};

/// A loaded robot with its chosen chain. Immutable once loaded; shared by everything built on it.
struct Robot {
  RobotModel model;
  std::optional<SemanticModel> srdf;
  ChainOptions chain_options;  ///< the chosen chain
  /// How the chain was chosen, for people: "--base/--tip", "SRDF group 'arm'", ...
  std::string chain_origin;
  std::string urdf_sha256;  ///< of the robot description file
  std::filesystem::path urdf_path;
  std::filesystem::path acm_file;     ///< as requested
  std::vector<std::string> warnings;  ///< harmless problems found while loading
};

/// Loads the URDF (and SRDF) and resolves the chain (which is checked by building it once).
/// Throws reuleaux::Error naming the file, item and value on bad input: an unknown group lists
/// the groups there are.
[[nodiscard]] std::shared_ptr<const Robot> load_robot(const RobotRequest& request);

/// The tool offset x y z (m) and roll pitch yaw (rad, fixed axes X then Y then Z) as a pose.
[[nodiscard]] Pose pose_from_xyz_rpy(double x, double y, double z, double roll, double pitch,
                                     double yaw);

}  // namespace reuleaux::pipeline
