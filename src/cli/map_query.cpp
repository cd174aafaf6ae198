// SPDX-License-Identifier: BSD-3-Clause
// reuleaux map query: the map's estimate for one pose, and the exact IK answer.

#include "reuleaux/pipeline/map_query.hpp"

#include "reuleaux/core/map4d.hpp"
#include "reuleaux/core/parallel.hpp"
#include "reuleaux/core/tool_freedom.hpp"
#include "reuleaux/io/map_file.hpp"

#include "batch.hpp"
#include "format.hpp"
#include "json.hpp"
#include "map_commands.hpp"
#include "map_options.hpp"
#include "option_checks.hpp"

#include <iostream>
#include <memory>
#include <numbers>
#include <optional>

namespace reuleaux::cli {
namespace {

struct QueryArgs {
  std::string file;
  std::vector<double> pose;  ///< x y z qx qy qz qw
  BatchArgs batch;           ///< --poses instead of --pose
  RobotArgs robot;           ///< optional: for the exact answer
  SolverArgs solver;
  bool json = false;
};

constexpr double kDeg = 180.0 / std::numbers::pi;

Json estimate_json(const ReachabilityMap& map, const MapEstimate& e) {
  Json j;
  j["predicted_reachable"] = e.predicted_reachable;
  if (!e.sphere) {
    j["sphere"] = nullptr;
    return j;
  }
  const MapSphere& s = map.spheres[*e.sphere];
  j["sphere"] = *e.sphere;
  j["centre"] = {s.centre.x(), s.centre.y(), s.centre.z()};
  j["d"] = e.reachability_index;
  j["sampled"] = s.sampled;
  j["reachable_samples"] = s.reachable;
  j["nearest_sample"] = e.nearest_sample ? Json(*e.nearest_sample) : Json(nullptr);
  j["nearest_sample_angle_rad"] = e.nearest_angle_rad;
  if (e.nearest_pose) {
    const MapPose& p = map.poses[*e.nearest_pose];
    Pose T = Pose::Identity();
    T.linear() = p.orientation.toRotationMatrix();
    T.translation() = p.position;
    j["nearest_pose"] = pose_json(T);
    j["nearest_pose"]["angle_rad"] = e.nearest_pose_angle_rad;
    j["nearest_pose"]["solutions"] = p.solution_count;
  } else {
    j["nearest_pose"] = nullptr;
  }
  return j;
}

void print_estimate(const ReachabilityMap& map, const MapEstimate& e) {
  std::cout << "map estimate:\n";
  if (!e.sphere) {
    std::cout << "  voxel:        none of the map's spheres (no reachable pose sampled there)\n"
              << "  prediction:   unreachable\n";
    return;
  }
  const MapSphere& s = map.spheres[*e.sphere];
  std::cout << "  voxel:        sphere " << *e.sphere << " at " << format_number(s.centre.x())
            << ' ' << format_number(s.centre.y()) << ' ' << format_number(s.centre.z())
            << "\n  D:            " << format_number(e.reachability_index, 4) << "% ("
            << s.reachable << " of " << s.sampled << ")\n";
  if (e.nearest_sample) {
    std::cout << "  nearest sample: " << *e.nearest_sample << ", "
              << format_fixed(e.nearest_angle_rad * kDeg, 1) << " deg away, "
              << (e.predicted_reachable ? "reachable" : "unreachable") << '\n';
  }
  if (e.nearest_pose) {
    const MapPose& p = map.poses[*e.nearest_pose];
    Pose T = Pose::Identity();
    T.linear() = p.orientation.toRotationMatrix();
    T.translation() = p.position;
    std::cout << "  nearest reachable pose: " << pose_text(T) << " ("
              << format_fixed(e.nearest_pose_angle_rad * kDeg, 1) << " deg away, "
              << count(p.solution_count, "solution") << ")\n";
  }
  std::cout << "  prediction:   " << (e.predicted_reachable ? "reachable" : "unreachable") << '\n';
}

Json optional_number(bool has, double v) { return has ? Json(v) : Json(nullptr); }

Json answer4d_json(const Map4dAnswer& a) {
  const Map4dCoordinates& c = a.coordinates;
  return Json{{"type", "4d"},
              {"reachable", a.reachable},
              {"cell", a.cell ? Json(*a.cell) : Json(nullptr)},
              {"joint1_mask", a.mask},
              {"subcell", a.split ? Json(a.subcell) : Json(nullptr)},
              {"fine_subcell", a.fine ? Json(a.fine_subcell) : Json(nullptr)},
              {"z", c.z},
              {"tilt_rad", c.tilt},
              {"x_canonical", c.x},
              {"y_canonical", c.y},
              {"roll_rad", c.roll},
              {"azimuth_rad", c.azimuth}};
}

void print_answer4d(const ReachabilityMap4d& map, const Map4dAnswer& a) {
  const Map4dCoordinates& c = a.coordinates;
  std::cout << "map (4-D):\n  " << (a.reachable ? "reachable" : "unreachable")
            << "\n  canonical: z " << format_number(c.z, 4) << " m, tilt "
            << format_fixed(c.tilt * kDeg, 1) << " deg, x* " << format_number(c.x, 4) << " m, y* "
            << format_number(c.y, 4) << " m";
  if (!map.symmetry.free_roll) {
    std::cout << ", roll " << format_fixed(c.roll * kDeg, 1) << " deg";
  }
  std::cout << " (turned " << format_fixed(c.azimuth * kDeg, 1)
            << " deg about the first joint)\n  ";
  if (!a.cell) {
    std::cout << "outside the map's cells\n";
  } else if (a.mask == 0) {
    std::cout << "cell " << *a.cell << ": no configuration reached it\n";
  } else if (a.split) {
    std::cout << "cell " << *a.cell << ": on the edge of the reachable set, split; sub-cell "
              << a.subcell;
    if (a.fine) {
      std::cout << ", split finer; finer sub-cell " << a.fine_subcell;
    }
    std::cout << (a.reachable ? " reached" : " not reached") << '\n';
  } else {
    std::cout << "cell " << *a.cell << ": reached"
              << (a.reachable ? "" : ", but not within the first joint's limits") << '\n';
  }
}

/// The map's answers, for a 6-D or a 4-D map file.
class AnyMapQuery {
 public:
  explicit AnyMapQuery(const std::string& file) {
    if (io::is_map4d_file(file)) {
      map4d_ = std::make_shared<const ReachabilityMap4d>(io::load_map4d(file));
    } else {
      map6d_.emplace(std::make_shared<const ReachabilityMap>(io::load_map(file)));
    }
  }
  [[nodiscard]] const MapMetadata& metadata() const {
    return map4d_ ? map4d_->metadata : map6d_->map().metadata;
  }
  [[nodiscard]] std::vector<std::string> columns() const {
    if (map4d_) {
      return {"reachable", "cell", "tilt_deg", "joint1_mask", "subcell", "fine_subcell"};
    }
    return {"reachable", "d", "sphere", "nearest_sample_angle_rad"};
  }
  /// The answer's columns (as columns()); `reachable` is set.
  [[nodiscard]] std::vector<Json> row(const Pose& T, bool& reachable) const {
    if (map4d_) {
      const Map4dAnswer a = query_map4d(*map4d_, T);
      reachable = a.reachable;
      return {Json(a.reachable),
              a.cell ? Json(*a.cell) : Json(nullptr),
              Json(a.coordinates.tilt * kDeg),
              Json(a.mask),
              a.split ? Json(a.subcell) : Json(nullptr),
              a.fine ? Json(a.fine_subcell) : Json(nullptr)};
    }
    const MapEstimate e = map6d_->estimate(T);
    reachable = e.predicted_reachable;
    return {Json(e.predicted_reachable),
            optional_number(e.sphere.has_value(), e.reachability_index),
            e.sphere ? Json(*e.sphere) : Json(nullptr),
            optional_number(e.nearest_sample.has_value(), e.nearest_angle_rad)};
  }
  [[nodiscard]] const ReachabilityMap4d* map4d() const noexcept { return map4d_.get(); }
  [[nodiscard]] const pipeline::MapQuery* map6d() const noexcept {
    return map6d_ ? &*map6d_ : nullptr;
  }

 private:
  std::shared_ptr<const ReachabilityMap4d> map4d_;
  std::optional<pipeline::MapQuery> map6d_;
};

// Every pose of --poses: the map's estimate and, with a robot, the exact answer; in input order.
int run_query_batch(const QueryArgs& args) {
  const PoseBatch input = read_pose_batch(args.batch.poses);
  const AnyMapQuery query(args.file);
  std::shared_ptr<const pipeline::Arm> arm;
  if (!args.robot.urdf.empty()) {
    std::vector<std::string> notes;
    arm = pipeline::make_arm_for_map(robot_request(args.robot), query.metadata(),
                                     arm_options(args.solver), notes);
    print_arm_notes(*arm);
    print_warnings(notes);
  }
  AnswerTable table;
  table.columns = {"index", "name"};
  const std::vector<std::string> map_columns = query.columns();
  table.columns.insert(table.columns.end(), map_columns.begin(), map_columns.end());
  if (arm) {
    table.columns.insert(table.columns.end(), {"exact_reachable", "solutions", "status"});
  }
  table.rows.resize(input.poses.size());
  std::vector<unsigned char> reachable(input.poses.size(), 0);
  // A pose whose tool may turn or tilt (free_axis, cone) is reachable when any allowed
  // orientation is: the map's columns are those of the first orientation it says reachable
  // (else of the pose as given), the exact solutions those of all orientations.
  const auto orientations = [&](std::size_t i) {
    if (input.freedom.empty() || !input.freedom[i].any()) {
      return std::vector<Pose>{input.poses[i]};
    }
    return tool_alternatives(input.poses[i], input.freedom[i], kDefaultFreedomStepRad);
  };
  parallel_for(input.poses.size(), ParallelOptions{.threads = args.batch.threads, .chunk = 16},
               [&](std::size_t /*worker*/, std::size_t i) {
                 const std::vector<Pose> alts = orientations(i);
                 bool predicted = false;
                 std::vector<Json> answer = query.row(alts.front(), predicted);
                 for (std::size_t a = 1; a < alts.size() && !predicted; ++a) {
                   bool yes = false;
                   std::vector<Json> other = query.row(alts[a], yes);
                   if (yes) {
                     answer = std::move(other);
                     predicted = true;
                   }
                 }
                 std::vector<Json>& row = table.rows[i];
                 row = {Json(i), Json(input.names[i])};
                 row.insert(row.end(), answer.begin(), answer.end());
                 reachable[i] = predicted ? 1 : 0;
                 if (arm) {
                   // The status that says most: solved, else not converged, else none.
                   const auto rank = [](IkStatus st) {
                     return st == IkStatus::Solved         ? 0
                            : st == IkStatus::NotConverged ? 1
                            : st == IkStatus::NoSolution   ? 2
                                                           : 3;
                   };
                   std::size_t solutions = 0;
                   IkStatus status = IkStatus::OutOfReach;
                   for (const Pose& T : alts) {
                     const pipeline::ExactAnswer exact = pipeline::solve_exact(*arm, T);
                     solutions += exact.solutions;
                     if (rank(exact.status) < rank(status)) {
                       status = exact.status;
                     }
                   }
                   row.insert(row.end(), {Json(solutions > 0), Json(solutions),
                                          Json(std::string(to_string(status)))});
                   reachable[i] = solutions > 0 ? 1 : 0;
                 }
               });
  write_answers(table, args.batch.output);
  std::size_t yes = 0;
  for (const unsigned char r : reachable) {
    yes += r;
  }
  if (!args.batch.output.empty()) {
    std::cout << "wrote " << args.batch.output << ": " << count(input.poses.size(), "pose") << ", "
              << yes << " reachable (" << (arm ? "exact IK" : "the map's estimate") << ")\n";
  }
  return kExitOk;
}

int run_query(const QueryArgs& args) {
  if (start_batch(args.batch, args.pose, "map query", {args.file, args.robot.urdf})) {
    return run_query_batch(args);
  }
  const Pose T = pose_option(args.pose, "--pose");
  const AnyMapQuery query(args.file);
  Json j;
  bool reachable = false;
  if (const ReachabilityMap4d* map4d = query.map4d()) {
    const Map4dAnswer a = query_map4d(*map4d, T);
    reachable = a.reachable;
    if (args.json) {
      j["map"] = answer4d_json(a);
    } else {
      print_answer4d(*map4d, a);
    }
  } else {
    const ReachabilityMap& map = query.map6d()->map();
    const MapEstimate e = query.map6d()->estimate(T);
    reachable = e.predicted_reachable;
    if (args.json) {
      j["map"] = estimate_json(map, e);
    } else {
      print_estimate(map, e);
    }
  }
  if (args.json) {
    j["file"] = args.file;
    j["pose"] = pose_json(T);
  }
  if (!args.robot.urdf.empty()) {
    std::vector<std::string> notes;
    const auto arm = pipeline::make_arm_for_map(robot_request(args.robot), query.metadata(),
                                                arm_options(args.solver), notes);
    print_arm_notes(*arm);
    print_warnings(notes);
    const pipeline::ExactAnswer exact = pipeline::solve_exact(*arm, T);
    reachable = exact.solutions > 0;
    if (args.json) {
      j["exact"] = {{"solver", std::string(arm->solver().name())},
                    {"collision", arm->collision()},
                    {"reachable", reachable},
                    {"solutions", exact.solutions},
                    {"status", std::string(to_string(exact.status))}};
      if (reachable) {
        j["exact"]["best_solution"] = vector_json(exact.best);
        j["exact"]["best_manipulability"] = exact.best_manipulability;
      }
    } else {
      std::cout << "exact (IK " << arm->solver().name() << ", collision " << arm->collision()
                << "):\n  " << (reachable ? "reachable" : "unreachable") << ", "
                << count(exact.solutions, "valid solution")
                << " (solver: " << to_string(exact.status) << ")\n";
      if (reachable) {
        std::cout << "  best solution (manipulability "
                  << format_number(exact.best_manipulability, 4) << "):";
        for (Eigen::Index i = 0; i < exact.best.size(); ++i) {
          std::cout << ' ' << format_number(exact.best[i], 5);
        }
        std::cout << '\n';
      }
    }
  } else if (args.json) {
    j["exact"] = nullptr;
  }
  if (args.json) {
    j["reachable"] = reachable;
    std::cout << j.dump(2) << '\n';
  }
  return reachable ? kExitOk : kExitNoAnswer;
}

}  // namespace

void add_map_query(CLI::App& map, Action& run) {
  auto args = std::make_shared<QueryArgs>();
  CLI::App* sub = map.add_subcommand(
      "query",
      "The map's estimate for a tool pose, and the exact IK answer with --robot (exit 2: not "
      "reachable, by the exact answer when there is one)");
  sub->add_option("file", args->file, "Map file (HDF5)")->required();
  CLI::Option* pose =
      sub->add_option("--pose", args->pose, "Tool pose in the base frame: x y z qx qy qz qw (m)")
          ->expected(7);
  add_batch_options(*sub, args->batch, pose);
  add_robot_options(*sub, args->robot, RobotPositional::NotAllowed, false);
  add_solver_options(*sub, args->solver);
  sub->add_flag("--json", args->json, "Print JSON (schema in docs/json.md)");
  set_house_style(*sub);
  sub->callback([&run, args] { run = [args] { return run_query(*args); }; });
}

}  // namespace reuleaux::cli
