// SPDX-License-Identifier: BSD-3-Clause
#include "reuleaux/pipeline/map4d.hpp"

#include "reuleaux/core/error.hpp"
#include "reuleaux/io/map_file.hpp"
#include "reuleaux/pipeline/map_build.hpp"
#include "reuleaux/robot/map4d_symmetry.hpp"

#include <cmath>
#include <numbers>
#include <sstream>
#include <variant>

namespace reuleaux::pipeline {
namespace {

double degrees(double rad) { return rad * 180.0 / std::numbers::pi; }

}  // namespace

Map4dSymmetry arm_map4d_symmetry(const Arm& arm) {
  auto symmetry = map4d_symmetry(arm.chain());
  if (auto* reason = std::get_if<std::string>(&symmetry)) {
    throw Error("a 4-D map needs a first joint turning about the base's z axis; the chain " +
                arm.chain().base_link() + " -> " + arm.chain().tip_link() + " of " +
                arm.robot().urdf_path.string() + " has none: " + *reason + " (use --type 6d)");
  }
  return std::get<Map4dSymmetry>(symmetry);
}

std::vector<std::string> map4d_notes(const Arm& arm, const Map4dSymmetry& symmetry) {
  std::vector<std::string> notes;
  const KinematicChain& chain = arm.chain();
  const std::string& last = chain.joint_names().back();
  std::ostringstream roll;
  roll << "4-D map: ";
  if (symmetry.free_roll) {
    roll << "the roll about the tool axis is free (" << last << " turns fully about it)";
  } else {
    roll << "the roll about the tool axis is a fifth dimension (" << last
         << " does not turn fully about a line through the tool)";
  }
  notes.push_back(roll.str());
  std::ostringstream first;
  first << "4-D map: first joint " << chain.joint_names().front() << ' ';
  if (symmetry.joint1_full_turn()) {
    first << "turns fully";
  } else {
    first << "limited to [" << degrees(symmetry.joint1_lower) << ", "
          << degrees(symmetry.joint1_upper) << "] deg: each cell keeps its first-joint angles";
  }
  notes.push_back(first.str());
  if (const SelfCollisionChecker* self = arm.self_collision()) {
    const std::vector<LinkAnchor>& anchors = chain.link_anchors();
    const auto& links = arm.robot().model.links();
    std::size_t across = 0;
    std::string example;
    for (const auto& [a, b] : self->tested_pairs()) {
      if ((anchors[a].anchor < 0) != (anchors[b].anchor < 0)) {
        if (across++ == 0) {
          example = links[a].name + " - " + links[b].name;
        }
      }
    }
    if (across > 0) {
      std::ostringstream s;
      s << "4-D map: " << across << " collision pair" << (across == 1 ? "" : "s") << " (" << example
        << (across > 1 ? ", ..." : "")
        << ") between links fixed to the base and links the first joint moves are checked at "
           "the first-joint angle of each cell's first configuration";
      notes.push_back(s.str());
    }
  }
  return notes;
}

Map4dBuildResult build_map4d(const Arm& arm, Map4dBuildOptions options,
                             const std::filesystem::path& output, int refine) {
  const Map4dSymmetry symmetry = arm_map4d_symmetry(arm);
  if (!output.empty()) {
    io::check_writable(output);
  }
  options.validator = arm.self_collision();
  if (refine > 0 || (refine < 0 && arm.solver().closed_form())) {
    options.solver = &arm.solver();
  }
  Map4dBuildResult result = reuleaux::build_map4d(arm.chain(), symmetry, options);
  if (!result.complete) {
    return result;
  }
  MapMetadata& m = result.map.metadata;
  m = map_metadata(arm);
  m.sampling = "fk:configurations=" + std::to_string(result.map.configurations_sampled) +
               ",seed=" + std::to_string(options.seed);
  if (options.solver != nullptr) {
    m.sampling += ",refined=" + std::to_string(result.refined);
    if (options.split_edges) {
      m.sampling += ",split=" + std::to_string(result.split);
      if (options.split_contested) {
        m.sampling += ",fine=" + std::to_string(result.fine);
        if (options.probe_contested) {
          m.sampling += ",probed=" + std::to_string(result.probed);
        }
      }
    }
  }
  m.solver = options.solver != nullptr
                 ? "forward kinematics, edges by IK " + std::string(arm.solver().name())
                 : "forward kinematics";
  std::ostringstream region;
  const Map4dGrid& g = result.map.grid;
  region << "4d:step=" << g.position_step_m << ",tilt_cells=" << g.tilt_cells
         << ",roll_cells=" << g.roll_cells << ",joint1_bins=" << g.joint1_bins;
  m.region = region.str();
  m.voxels_sampled = g.cell_count();
  if (!output.empty()) {
    io::save_map4d(result.map, output);
  }
  return result;
}

void map4d_box(const ReachabilityMap4d& map, Vector3& lo, Vector3& hi) {
  const Map4dGrid& g = map.grid;
  const Vector3& axis = map.symmetry.axis_point;
  lo = Vector3(axis.x() - g.planar_radius_m, axis.y() - g.planar_radius_m, g.z_min_m);
  hi = Vector3(axis.x() + g.planar_radius_m, axis.y() + g.planar_radius_m,
               g.z_min_m + g.z_cells * g.position_step_m);
}

EvaluationResult evaluate_accuracy(const Arm& arm, const ReachabilityMap4d& map,
                                   MapEvaluationOptions options) {
  options.validator = arm.self_collision();
  Vector3 lo;
  Vector3 hi;
  map4d_box(map, lo, hi);
  return evaluate_predictor([&](const Pose& T) { return query_map4d(map, T).reachable; }, lo, hi,
                            arm.chain(), arm.solver(), options);
}

}  // namespace reuleaux::pipeline
