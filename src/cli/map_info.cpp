// SPDX-License-Identifier: BSD-3-Clause
// reuleaux map info: counts, D histogram and metadata of a map file.

#include "reuleaux/io/map_file.hpp"

#include "map_commands.hpp"
#include "map_common.hpp"

#include <iomanip>
#include <iostream>
#include <memory>
#include <numbers>
#include <sstream>

namespace reuleaux::cli {
namespace {

void print_metadata(const MapMetadata& m) {
  const auto line = [](const char* key, const std::string& value) {
    std::cout << "  " << std::left << std::setw(14) << key << (value.empty() ? "-" : value) << '\n';
  };
  line("robot", m.robot_name);
  line("urdf sha256", m.urdf_sha256);
  line("chain", m.base_link.empty() ? "" : m.base_link + " -> " + m.tip_link);
  std::string joints;
  for (const std::string& j : m.joint_names) {
    joints += (joints.empty() ? "" : " ") + j;
  }
  line("joints", joints);
  const Vector3 t = m.T_tip_tool.translation();
  const Eigen::Quaterniond q(m.T_tip_tool.linear());
  std::ostringstream tool;
  tool << "xyz " << t.x() << ' ' << t.y() << ' ' << t.z() << ", quaternion xyzw " << q.x() << ' '
       << q.y() << ' ' << q.z() << ' ' << q.w();
  line("tool", tool.str());
  line("sampling", m.sampling);
  line("region", m.region);
  line("solver", m.solver);
  line("collision", m.collision);
  line("written by", m.tool_version);
  for (const MapEvaluationRecord& r : m.evaluations) {
    const ConfusionCounts& c = r.counts;
    const auto rate = [](double value, const Interval& ci) {
      std::ostringstream s;
      s << std::fixed << std::setprecision(3) << value << " [" << ci.lower << ", " << ci.upper
        << ']';
      return s.str();
    };
    std::cout << "evaluation (" << r.pose_set << " poses, " << c.total() << ", seed " << r.seed
              << ", exact " << (r.exact.empty() ? "-" : r.exact) << "; Wilson 95 %):\n";
    line("accuracy", rate(c.accuracy(), c.accuracy_interval()));
    line("precision", rate(c.precision(), c.precision_interval()));
    line("recall", rate(c.recall(), c.recall_interval()));
    line("false pos", rate(c.false_positive_rate(), c.false_positive_rate_interval()));
  }
}

int run_info(const std::string& file) {
  if (io::is_capability_file(file)) {
    const CapabilityMap cap = io::load_capability_map(file);
    std::size_t cones = 0;
    double angle = 0.0;
    for (const CapabilityShape& s : cap.shapes) {
      if (s.type == CapabilityType::Cone) {
        ++cones;
        angle += s.half_angle_rad;
      }
    }
    std::cout << "file:         " << file
              << "\nkind:         capability map\nresolution:   " << cap.resolution_m
              << " m\nshapes:       " << cap.shapes.size() << " (" << cones << " cones, "
              << cap.shapes.size() - cones << " spheres)\n";
    if (cones > 0) {
      std::cout << "cone angle:   mean half-angle "
                << angle / static_cast<double>(cones) * 180.0 / std::numbers::pi << " deg\n";
    }
    std::cout << "metadata:\n";
    print_metadata(cap.metadata);
    return 0;
  }
  const ReachabilityMap map = io::load_map(file);
  std::uint64_t sampled = 0;
  for (const MapSphere& s : map.spheres) {
    sampled += s.sampled;
  }
  double mean_d = 0.0;
  for (const MapSphere& s : map.spheres) {
    mean_d += s.reachability_index();
  }
  mean_d /= static_cast<double>(std::max<std::size_t>(map.spheres.size(), 1));
  std::cout << "file:         " << file << "\nkind:         "
            << (map.kind == MapKind::Reachability ? "reachability map" : "inverse reachability map")
            << "\nresolution:   " << map.resolution_m << " m\nspheres:      " << map.spheres.size()
            << " with reachable poses";
  if (map.metadata.voxels_sampled > 0) {
    std::cout << " (of " << map.metadata.voxels_sampled << " voxels sampled)";
  }
  std::cout << "\nposes:        " << map.poses.size() << " reachable";
  if (map.kind == MapKind::Reachability && sampled > 0) {
    std::cout << " (" << std::fixed << std::setprecision(1)
              << 100.0 * static_cast<double>(map.poses.size()) / static_cast<double>(sampled)
              << "% of the " << sampled << " sampled on these spheres)" << std::defaultfloat
              << std::setprecision(6);
  }
  std::cout << "\nsolutions:    "
            << (map.all_solution_first.empty()
                    ? (map.joint_solutions.cols() > 0 ? "best per pose" : "none stored")
                    : "all per pose")
            << "\nmean D:       " << mean_d << "%\nD histogram (spheres per colour class):\n"
            << histogram_text(map) << "metadata:\n";
  print_metadata(map.metadata);
  return 0;
}

}  // namespace

void add_map_info(CLI::App& map, Action& run) {
  auto file = std::make_shared<std::string>();
  CLI::App* sub = map.add_subcommand("info", "Counts, D histogram and metadata of a map file");
  sub->add_option("file", *file, "Map file (HDF5)")->required();
  sub->callback([&run, file] { run = [file] { return run_info(*file); }; });
}

}  // namespace reuleaux::cli
