// SPDX-License-Identifier: BSD-3-Clause
// reuleaux map export: spheres (or poses) of a map as CSV, PLY or JSON.

#include "reuleaux/core/error.hpp"
#include "reuleaux/io/atomic_file.hpp"
#include "reuleaux/io/map_file.hpp"

#include "json.hpp"
#include "map_commands.hpp"
#include "options.hpp"

#include <array>
#include <iomanip>
#include <iostream>
#include <memory>
#include <sstream>

namespace reuleaux::cli {
namespace {

struct ExportArgs {
  std::string file;
  std::string format;
  std::string output;
  bool poses = false;
};

constexpr std::array<const char*, 5> kClass{"red", "yellow", "green", "sky_blue", "blue"};
// The paper's colours for the classes, as 8-bit RGB.
constexpr std::array<std::array<int, 3>, 5> kRgb{
    {{255, 0, 0}, {255, 255, 0}, {0, 255, 0}, {135, 206, 235}, {0, 0, 255}}};

std::string csv(const ReachabilityMap& map, bool poses) {
  std::ostringstream s;
  s << std::setprecision(9);
  if (poses) {
    s << "sphere,sample,x,y,z,qx,qy,qz,qw,solutions,manipulability\n";
    for (const MapPose& p : map.poses) {
      const auto& q = p.orientation;
      s << p.sphere << ',' << p.sample << ',' << p.position.x() << ',' << p.position.y() << ','
        << p.position.z() << ',' << q.x() << ',' << q.y() << ',' << q.z() << ',' << q.w() << ','
        << p.solution_count << ',' << p.manipulability << '\n';
    }
    return s.str();
  }
  s << "x,y,z,d,class,sampled,reachable\n";
  for (const MapSphere& sp : map.spheres) {
    const double d = sp.reachability_index();
    s << sp.centre.x() << ',' << sp.centre.y() << ',' << sp.centre.z() << ',' << d << ','
      << kClass[static_cast<std::size_t>(classify(d))] << ',' << sp.sampled << ',' << sp.reachable
      << '\n';
  }
  return s.str();
}

std::string ply(const ReachabilityMap& map) {
  std::ostringstream s;
  s << std::setprecision(9) << "ply\nformat ascii 1.0\ncomment reuleaux map spheres, colour = "
    << "reachability class\nelement vertex " << map.spheres.size()
    << "\nproperty float x\nproperty float y\nproperty float z\nproperty float d\n"
    << "property uchar red\nproperty uchar green\nproperty uchar blue\nend_header\n";
  for (const MapSphere& sp : map.spheres) {
    const double d = sp.reachability_index();
    const auto& rgb = kRgb[static_cast<std::size_t>(classify(d))];
    s << sp.centre.x() << ' ' << sp.centre.y() << ' ' << sp.centre.z() << ' ' << d << ' ' << rgb[0]
      << ' ' << rgb[1] << ' ' << rgb[2] << '\n';
  }
  return s.str();
}

std::string json(const ReachabilityMap& map, bool poses) {
  const MapMetadata& m = map.metadata;
  Json j;
  j["kind"] = map.kind == MapKind::Reachability ? "reachability" : "inverse_reachability";
  j["resolution_m"] = map.resolution_m;
  j["metadata"] = {
      {"robot", m.robot_name},    {"urdf_sha256", m.urdf_sha256}, {"base_link", m.base_link},
      {"tip_link", m.tip_link},   {"sampling", m.sampling},       {"solver", m.solver},
      {"collision", m.collision}, {"region", m.region},           {"tool_version", m.tool_version}};
  Json spheres = Json::array();
  for (const MapSphere& sp : map.spheres) {
    spheres.push_back({{"centre", {sp.centre.x(), sp.centre.y(), sp.centre.z()}},
                       {"d", sp.reachability_index()},
                       {"sampled", sp.sampled},
                       {"reachable", sp.reachable}});
  }
  j["spheres"] = std::move(spheres);
  if (poses) {
    Json list = Json::array();
    for (const MapPose& p : map.poses) {
      const auto& q = p.orientation;
      list.push_back({{"sphere", p.sphere},
                      {"sample", p.sample},
                      {"position", {p.position.x(), p.position.y(), p.position.z()}},
                      {"orientation_xyzw", {q.x(), q.y(), q.z(), q.w()}},
                      {"solutions", p.solution_count},
                      {"manipulability", p.manipulability}});
    }
    j["poses"] = std::move(list);
  }
  return j.dump(2) + "\n";
}

int run_export(const ExportArgs& args) {
  io::check_output_is_not_input(args.output, {args.file});
  const ReachabilityMap map = io::load_map(args.file);
  std::string text;
  if (args.format == "csv") {
    text = csv(map, args.poses);
  } else if (args.format == "ply") {
    if (args.poses) {
      throw Error("--poses is not available for PLY (it exports sphere centres)");
    }
    text = ply(map);
  } else {
    text = json(map, args.poses);
  }
  io::write_text_file_atomically(args.output, text);
  std::cout << "wrote " << args.output << " ("
            << (args.poses ? map.poses.size() : map.spheres.size())
            << (args.poses ? " poses" : " spheres") << ")\n";
  return kExitOk;
}

}  // namespace

void add_map_export(CLI::App& map, Action& run) {
  auto args = std::make_shared<ExportArgs>();
  CLI::App* sub =
      map.add_subcommand("export", "Export a map's spheres (or poses) as CSV, PLY or JSON");
  sub->add_option("file", args->file, "Map file (HDF5)")->required();
  sub->add_option("--format", args->format, "csv, ply or json")
      ->required()
      ->check(CLI::IsMember({"csv", "ply", "json"}));
  sub->add_option("-o,--output", args->output, "Output file")->required();
  sub->add_flag("--poses", args->poses, "Export the poses instead of the spheres (CSV, JSON)");
  set_house_style(*sub);
  sub->callback([&run, args] { run = [args] { return run_export(*args); }; });
}

}  // namespace reuleaux::cli
