// SPDX-License-Identifier: BSD-3-Clause
// reuleaux map info: counts, D histogram and metadata of a map file.

#include "reuleaux/core/map_lookup.hpp"
#include "reuleaux/io/map_file.hpp"

#include "format.hpp"
#include "json.hpp"
#include "map_commands.hpp"
#include "map_options.hpp"

#include <iomanip>
#include <iostream>
#include <memory>
#include <numbers>
#include <sstream>

namespace reuleaux::cli {
namespace {

struct InfoArgs {
  std::string file;
  bool json = false;
};

Json metadata_json(const MapMetadata& m) {
  return Json{{"robot", m.robot_name},
              {"urdf_sha256", m.urdf_sha256},
              {"base_link", m.base_link},
              {"tip_link", m.tip_link},
              {"joint_names", m.joint_names},
              {"tool_offset", pose_json(m.T_tip_tool)},
              {"sampling", m.sampling},
              {"region", m.region},
              {"solver", m.solver},
              {"collision", m.collision},
              {"tool_version", m.tool_version},
              {"built_by", m.process_layout},
              {"evaluations", [&] {
                 Json list = Json::array();
                 for (const MapEvaluationRecord& r : m.evaluations) {
                   const ConfusionCounts& c = r.counts;
                   list.push_back({{"pose_set", r.pose_set},
                                   {"seed", r.seed},
                                   {"exact", r.exact},
                                   {"poses", c.total()},
                                   {"true_positive", c.true_positive},
                                   {"false_positive", c.false_positive},
                                   {"true_negative", c.true_negative},
                                   {"false_negative", c.false_negative},
                                   {"accuracy", c.accuracy()},
                                   {"precision", c.precision()},
                                   {"recall", c.recall()}});
                 }
                 return list;
               }()}};
}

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
  line("tool", pose_text(m.T_tip_tool));
  line("sampling", m.sampling);
  line("region", m.region);
  line("solver", m.solver);
  line("collision", m.collision);
  line("written by", m.tool_version);
  line("built by", m.process_layout);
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

int capability_info(const std::string& file, bool json) {
  const CapabilityMap cap = io::load_capability_map(file);
  std::size_t cones = 0;
  double angle = 0.0;
  for (const CapabilityShape& s : cap.shapes) {
    if (s.type == CapabilityType::Cone) {
      ++cones;
      angle += s.half_angle_rad;
    }
  }
  const double mean_angle = cones > 0 ? angle / static_cast<double>(cones) : 0.0;
  if (json) {
    Json j;
    j["file"] = file;
    j["kind"] = "capability";
    j["resolution_m"] = cap.resolution_m;
    j["shapes"] = cap.shapes.size();
    j["cones"] = cones;
    j["spheres"] = cap.shapes.size() - cones;
    j["mean_cone_half_angle_rad"] = cones > 0 ? Json(mean_angle) : Json(nullptr);
    j["metadata"] = metadata_json(cap.metadata);
    std::cout << j.dump(2) << '\n';
    return kExitOk;
  }
  std::cout << "file:         " << file
            << "\nkind:         capability map\nresolution:   " << format_number(cap.resolution_m)
            << " m\nshapes:       " << cap.shapes.size() << " (" << count(cones, "cone") << ", "
            << count(cap.shapes.size() - cones, "sphere") << ")\n";
  if (cones > 0) {
    std::cout << "cone angle:   mean half-angle "
              << format_fixed(mean_angle * 180.0 / std::numbers::pi, 1) << " deg\n";
  }
  std::cout << "metadata:\n";
  print_metadata(cap.metadata);
  return kExitOk;
}

Json symmetry_json(const Map4dSymmetry& s) {
  return Json{{"axis_point", {s.axis_point.x(), s.axis_point.y(), s.axis_point.z()}},
              {"axis_sign", s.axis_sign},
              {"joint1_limits_rad", {s.joint1_lower, s.joint1_upper}},
              {"joint1_full_turn", s.joint1_full_turn()},
              {"tool_axis", {s.tool_axis.x(), s.tool_axis.y(), s.tool_axis.z()}},
              {"free_roll", s.free_roll}};
}

int map4d_info(const std::string& file, bool json) {
  const ReachabilityMap4d map = io::load_map4d(file);
  const Map4dGrid& g = map.grid;
  const std::uint64_t reachable = reachable_cells(map);
  const double tilt_deg = 180.0 / g.tilt_cells;
  const double roll_deg = 360.0 / g.roll_cells;
  if (json) {
    Json j;
    j["file"] = file;
    j["kind"] = "reachability_4d";
    j["position_step_m"] = g.position_step_m;
    j["z_range_m"] = {g.z_min_m, g.z_min_m + g.z_cells * g.position_step_m};
    j["planar_radius_m"] = g.planar_radius_m;
    j["cells"] = {{"z", g.z_cells},      {"tilt", g.tilt_cells}, {"x", g.planar_cells},
                  {"y", g.planar_cells}, {"roll", g.roll_cells}, {"joint1_bins", g.joint1_bins}};
    j["tilt_step_deg"] = tilt_deg;
    j["roll_step_deg"] = g.roll_cells > 1 ? Json(roll_deg) : Json(nullptr);
    j["cell_count"] = g.cell_count();
    j["reachable_cells"] = reachable;
    j["split_cells"] = map.split_cells.size();
    j["subcells_per_split_cell"] = map4d_subcells_per_cell(g);
    j["fine_subcells"] = map.fine_subcells.size();
    j["configurations_sampled"] = map.configurations_sampled;
    j["seed"] = map.seed;
    j["symmetry"] = symmetry_json(map.symmetry);
    j["metadata"] = metadata_json(map.metadata);
    std::cout << j.dump(2) << '\n';
    return kExitOk;
  }
  const Map4dSymmetry& s = map.symmetry;
  std::cout << "file:         " << file << "\nkind:         4-D reachability map"
            << "\ncells:        " << g.z_cells << " z x " << g.tilt_cells << " tilt x "
            << g.planar_cells << " x " << g.planar_cells << " planar";
  if (g.roll_cells > 1) {
    std::cout << " x " << g.roll_cells << " roll";
  }
  std::cout << " = " << g.cell_count() << "\nsteps:        " << format_number(g.position_step_m)
            << " m, tilt " << format_number(tilt_deg) << " deg";
  if (g.roll_cells > 1) {
    std::cout << ", roll " << format_number(roll_deg) << " deg";
  }
  std::cout << "\nextent:       z " << format_number(g.z_min_m, 4) << " .. "
            << format_number(g.z_min_m + g.z_cells * g.position_step_m, 4) << " m, planar radius "
            << format_number(g.planar_radius_m, 4) << " m about ("
            << format_number(s.axis_point.x(), 4) << ", " << format_number(s.axis_point.y(), 4)
            << ")\nfirst joint:  "
            << (s.joint1_full_turn()
                    ? std::string("turns fully")
                    : "limited to [" + format_fixed(s.joint1_lower * 180.0 / std::numbers::pi, 1) +
                          ", " + format_fixed(s.joint1_upper * 180.0 / std::numbers::pi, 1) +
                          "] deg, " + std::to_string(g.joint1_bins) + " bins per cell")
            << "\ntool roll:    " << (s.free_roll ? "free" : "sampled")
            << "\nreachable:    " << reachable << " cells ("
            << format_fixed(100.0 * static_cast<double>(reachable) /
                                static_cast<double>(std::max<std::uint64_t>(g.cell_count(), 1)),
                            1)
            << "%), from " << map.configurations_sampled << " configurations (seed " << map.seed
            << ")\nsplit edge:   " << map.split_cells.size() << " cells, "
            << map4d_subcells_per_cell(g) << " sub-cells each, " << map.fine_subcells.size()
            << " of them split finer\nmetadata:\n";
  print_metadata(map.metadata);
  return kExitOk;
}

int run_info(const InfoArgs& args) {
  if (io::is_capability_file(args.file)) {
    return capability_info(args.file, args.json);
  }
  if (io::is_map4d_file(args.file)) {
    return map4d_info(args.file, args.json);
  }
  const ReachabilityMap map = io::load_map(args.file);
  std::uint64_t sampled = 0;
  double mean_d = 0.0;
  for (const MapSphere& s : map.spheres) {
    sampled += s.sampled;
    mean_d += s.reachability_index();
  }
  mean_d /= static_cast<double>(std::max<std::size_t>(map.spheres.size(), 1));
  const std::string solutions =
      map.all_solution_first.empty() ? (map.joint_solutions.cols() > 0 ? "best" : "none") : "all";
  if (args.json) {
    Json j;
    j["file"] = args.file;
    j["kind"] = map.kind == MapKind::Reachability ? "reachability" : "inverse_reachability";
    j["resolution_m"] = map.resolution_m;
    j["spheres"] = map.spheres.size();
    j["voxels_sampled"] = map.metadata.voxels_sampled;
    j["poses"] = map.poses.size();
    j["poses_sampled_on_spheres"] = sampled;
    j["solutions_stored"] = solutions;
    j["mean_d"] = mean_d;
    const std::vector<std::size_t> h = class_histogram(map);
    j["histogram"] = {
        {"red", h[0]}, {"yellow", h[1]}, {"green", h[2]}, {"sky_blue", h[3]}, {"blue", h[4]}};
    j["metadata"] = metadata_json(map.metadata);
    std::cout << j.dump(2) << '\n';
    return kExitOk;
  }
  std::cout << "file:         " << args.file << "\nkind:         "
            << (map.kind == MapKind::Reachability ? "reachability map" : "inverse reachability map")
            << "\nresolution:   " << format_number(map.resolution_m)
            << " m\nspheres:      " << map.spheres.size() << " with reachable poses";
  if (map.metadata.voxels_sampled > 0) {
    std::cout << " (of " << map.metadata.voxels_sampled << " voxels sampled)";
  }
  std::cout << "\nposes:        " << map.poses.size() << " reachable";
  if (map.kind == MapKind::Reachability && sampled > 0) {
    std::cout << " ("
              << format_fixed(
                     100.0 * static_cast<double>(map.poses.size()) / static_cast<double>(sampled),
                     1)
              << "% of the " << sampled << " sampled on these spheres)";
  }
  std::cout << "\nsolutions:    "
            << (solutions == "best" ? "best per pose"
                                    : (solutions == "all" ? "all per pose" : "none stored"))
            << "\nmean D:       " << format_fixed(mean_d, 2)
            << "%\nD histogram (spheres per colour class):\n"
            << histogram_text(map) << "metadata:\n";
  print_metadata(map.metadata);
  return kExitOk;
}

}  // namespace

void add_map_info(CLI::App& map, Action& run) {
  auto args = std::make_shared<InfoArgs>();
  CLI::App* sub = map.add_subcommand("info", "Counts, D histogram and metadata of a map file");
  sub->add_option("file", args->file, "Map file (HDF5)")->required();
  sub->add_flag("--json", args->json, "Print JSON (schema in docs/json.md)");
  set_house_style(*sub);
  sub->callback([&run, args] { run = [args] { return run_info(*args); }; });
}

}  // namespace reuleaux::cli
