// SPDX-License-Identifier: BSD-3-Clause
// reuleaux map query: the map's estimate for one pose, and the exact IK answer.

#include "reuleaux/analysis/reachability_builder.hpp"
#include "reuleaux/core/map_lookup.hpp"
#include "reuleaux/io/map_file.hpp"

#include "map_commands.hpp"
#include "map_common.hpp"

#include <iostream>
#include <memory>
#include <numbers>
#include <optional>

namespace reuleaux::cli {
namespace {

struct QueryArgs {
  std::string file;
  std::vector<double> pose;  ///< x y z qx qy qz qw
  RobotArgs robot;           ///< robot.urdf from --robot
  std::string ik = "auto";
  bool no_collision = false;
};

int run_query(const QueryArgs& args) {
  const ReachabilityMap map = io::load_map(args.file);
  const auto& v = args.pose;
  const Eigen::Quaterniond q = Eigen::Quaterniond(v[6], v[3], v[4], v[5]).normalized();
  Pose T = Pose::Identity();
  T.linear() = q.toRotationMatrix();
  T.translation() = Vector3(v[0], v[1], v[2]);
  const MapLookup lookup(map);
  std::optional<SphereOffsets> offsets;
  if (!map.metadata.sampling.empty()) {
    offsets.emplace(sphere_offsets(parse_sampling(map.metadata.sampling)));
  }
  const MapEstimate e = estimate_pose(map, lookup, offsets ? &*offsets : nullptr, T);
  constexpr double kDeg = 180.0 / std::numbers::pi;
  std::cout << "map estimate:\n";
  if (!e.sphere) {
    std::cout << "  voxel:        none of the map's spheres (no reachable pose sampled there)\n"
              << "  prediction:   unreachable\n";
  } else {
    const MapSphere& s = map.spheres[*e.sphere];
    std::cout << "  voxel:        sphere " << *e.sphere << " at " << s.centre.transpose()
              << "\n  D:            " << e.reachability_index << "% (" << s.reachable << " of "
              << s.sampled << ")\n";
    if (e.nearest_sample) {
      std::cout << "  nearest sample: " << *e.nearest_sample << ", " << e.nearest_angle_rad * kDeg
                << " deg away, " << (e.predicted_reachable ? "reachable" : "unreachable") << '\n';
    }
    if (e.nearest_pose) {
      const MapPose& p = map.poses[*e.nearest_pose];
      std::cout << "  nearest reachable pose: " << p.position.transpose() << " | quaternion xyzw "
                << p.orientation.coeffs().transpose() << " (" << e.nearest_pose_angle_rad * kDeg
                << " deg away, " << p.solution_count << " solutions)\n";
    }
    std::cout << "  prediction:   " << (e.predicted_reachable ? "reachable" : "unreachable")
              << '\n';
  }
  if (args.robot.urdf.empty()) {
    return 0;
  }
  const RobotSetup setup = setup_robot_for_map(args.robot, map, args.ik, args.no_collision);
  PoseEvaluator evaluator(*setup.chain, *setup.solver, setup.validator.get());
  const std::size_t n = evaluator.evaluate(T);
  std::cout << "exact (IK " << setup.solver->name() << ", collision " << setup.collision << "):\n  "
            << (n > 0 ? "reachable" : "unreachable") << ", " << n
            << " valid solutions (solver: " << to_string(evaluator.status()) << ")\n";
  if (n > 0) {
    std::cout << "  best solution (manipulability " << evaluator.best_manipulability()
              << "): " << evaluator.valid_solution(evaluator.best_index()).transpose() << '\n';
  }
  return 0;
}

}  // namespace

void add_map_query(CLI::App& map, Action& run) {
  auto args = std::make_shared<QueryArgs>();
  CLI::App* sub = map.add_subcommand(
      "query", "The map's estimate for a tool pose (and the exact IK answer with --robot)");
  sub->add_option("file", args->file, "Map file (HDF5)")->required();
  sub->add_option("--pose", args->pose, "Tool pose in the base frame: x y z qx qy qz qw (m)")
      ->expected(7)
      ->required();
  sub->add_option("--robot", args->robot.urdf, "Robot description (URDF) for the exact answer");
  add_chain_options(*sub, args->robot);
  add_solver_options(*sub, args->ik, args->no_collision);
  sub->callback([&run, args] { run = [args] { return run_query(*args); }; });
}

}  // namespace reuleaux::cli
