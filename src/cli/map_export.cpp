// SPDX-License-Identifier: BSD-3-Clause
// reuleaux map export: spheres (or poses) of a map as CSV, PLY or JSON.

#include "reuleaux/core/error.hpp"
#include "reuleaux/io/map_file.hpp"

#include "map_commands.hpp"
#include "map_common.hpp"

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

std::string json_string(const std::string& s) {
  std::ostringstream out;
  out << '"';
  for (const char c : s) {
    if (c == '"' || c == '\\') {
      out << '\\' << c;
    } else if (static_cast<unsigned char>(c) < 0x20) {
      out << "\\u" << std::hex << std::setw(4) << std::setfill('0') << static_cast<int>(c)
          << std::dec << std::setfill(' ');
    } else {
      out << c;
    }
  }
  out << '"';
  return out.str();
}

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
  std::ostringstream s;
  s << std::setprecision(9);
  const MapMetadata& m = map.metadata;
  s << "{\n  \"kind\": "
    << json_string(map.kind == MapKind::Reachability ? "reachability" : "inverse_reachability")
    << ",\n  \"resolution\": " << map.resolution_m
    << ",\n  \"metadata\": {\"robot\": " << json_string(m.robot_name)
    << ", \"urdf_sha256\": " << json_string(m.urdf_sha256)
    << ", \"base_link\": " << json_string(m.base_link)
    << ", \"tip_link\": " << json_string(m.tip_link)
    << ", \"sampling\": " << json_string(m.sampling) << ", \"solver\": " << json_string(m.solver)
    << ", \"collision\": " << json_string(m.collision) << ", \"region\": " << json_string(m.region)
    << ", \"tool_version\": " << json_string(m.tool_version) << "},\n  \"spheres\": [";
  for (std::size_t i = 0; i < map.spheres.size(); ++i) {
    const MapSphere& sp = map.spheres[i];
    s << (i == 0 ? "\n" : ",\n") << "    {\"centre\": [" << sp.centre.x() << ", " << sp.centre.y()
      << ", " << sp.centre.z() << "], \"d\": " << sp.reachability_index()
      << ", \"sampled\": " << sp.sampled << ", \"reachable\": " << sp.reachable << '}';
  }
  s << "\n  ]";
  if (poses) {
    s << ",\n  \"poses\": [";
    for (std::size_t i = 0; i < map.poses.size(); ++i) {
      const MapPose& p = map.poses[i];
      const auto& q = p.orientation;
      s << (i == 0 ? "\n" : ",\n") << "    {\"sphere\": " << p.sphere
        << ", \"sample\": " << p.sample << ", \"position\": [" << p.position.x() << ", "
        << p.position.y() << ", " << p.position.z() << "], \"quaternion_xyzw\": [" << q.x() << ", "
        << q.y() << ", " << q.z() << ", " << q.w() << "], \"solutions\": " << p.solution_count
        << ", \"manipulability\": " << p.manipulability << '}';
    }
    s << "\n  ]";
  }
  s << "\n}\n";
  return s.str();
}

int run_export(const ExportArgs& args) {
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
  write_text_file(args.output, text);
  std::cout << "wrote " << args.output << " ("
            << (args.poses ? map.poses.size() : map.spheres.size())
            << (args.poses ? " poses" : " spheres") << ")\n";
  return 0;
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
  sub->callback([&run, args] { run = [args] { return run_export(*args); }; });
}

}  // namespace reuleaux::cli
