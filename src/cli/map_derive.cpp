// SPDX-License-Identifier: BSD-3-Clause
// reuleaux map inverse / map capability: maps derived from a reachability map.

#include "reuleaux/core/capability_map.hpp"
#include "reuleaux/core/inverse_reachability.hpp"
#include "reuleaux/io/map_file.hpp"
#include "reuleaux/pipeline/map_analysis.hpp"

#include "map_commands.hpp"
#include "map_options.hpp"

#include <fstream>
#include <iostream>
#include <memory>

namespace reuleaux::cli {
namespace {

struct InverseArgs {
  std::string input;
  std::string output;
};

int run_inverse(const InverseArgs& args) {
  io::check_output_is_not_input(args.output, {args.input});
  const ReachabilityMap forward = io::load_map(args.input);
  if (forward.kind != MapKind::Reachability) {
    std::cerr << "warning: " << args.input
              << " is an inverse map; inverting it gives a reachability map\n";
  }
  io::check_writable(args.output);
  const ReachabilityMap inverse = invert_map(forward);
  io::save_map(inverse, args.output);
  std::cout << "wrote " << args.output << ": " << inverse.spheres.size() << " spheres, "
            << inverse.poses.size() << " poses\n";
  return kExitOk;
}

struct CapabilityArgs {
  MapBuildArgs build;
  std::string output;
  double sphere_fraction = 0.9;
};

/// True when the input is an HDF5 file (a map) rather than a robot description.
bool is_hdf5(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  char magic[8] = {};
  in.read(magic, sizeof magic);
  return in.gcount() == 8 && std::string(magic, 8) == "\x89HDF\r\n\x1a\n";
}

int run_capability(const CapabilityArgs& args) {
  const std::string& input = args.build.robot.urdf;
  io::check_output_is_not_input(args.output, {input, args.build.robot.srdf});
  io::check_writable(args.output);
  std::optional<ReachabilityMap> map;
  // A .h5 file is a map even when it is not HDF5, so that the message says so (not "malformed
  // XML" from reading it as a robot description).
  const std::string ext = std::filesystem::path(input).extension().string();
  if (is_hdf5(input) || ext == ".h5" || ext == ".hdf5") {
    map = io::load_map(input);
  } else {
    map = build_map(args.build, args.output, false);
    if (!map) {
      return kExitInterrupted;
    }
  }
  CapabilityOptions options;
  options.sphere_fraction = args.sphere_fraction;
  const CapabilityMap cap = pipeline::capability_of(*map, options, input);
  io::save_capability_map(cap, args.output);
  std::size_t cones = 0;
  for (const CapabilityShape& s : cap.shapes) {
    cones += s.type == CapabilityType::Cone ? 1U : 0U;
  }
  std::cout << "wrote " << args.output << ": " << cap.shapes.size() << " shapes (" << cones
            << " cones, " << cap.shapes.size() - cones << " spheres)\n";
  return kExitOk;
}

}  // namespace

void add_map_inverse(CLI::App& map, Action& run) {
  auto args = std::make_shared<InverseArgs>();
  CLI::App* sub = map.add_subcommand("inverse", "Invert a reachability map (paper section IV)");
  sub->add_option("map", args->input, "Reachability map (HDF5)")->required();
  sub->add_option("-o,--output", args->output, "Output file (HDF5)")->required();
  set_house_style(*sub);
  sub->callback([&run, args] { run = [args] { return run_inverse(*args); }; });
}

void add_map_capability(CLI::App& map, Action& run) {
  auto args = std::make_shared<CapabilityArgs>();
  CLI::App* sub = map.add_subcommand(
      "capability",
      "Capability map (cone or sphere per voxel) from a map file, or from ROBOT.urdf by building "
      "its map first");
  add_map_build_options(*sub, args->build);
  sub->add_option("-o,--output", args->output, "Output file (HDF5)")->required();
  sub->add_option("--sphere-fraction", args->sphere_fraction,
                  "Reachable fraction of directions at which a voxel becomes a sphere");
  set_house_style(*sub);
  sub->callback([&run, args] { run = [args] { return run_capability(*args); }; });
}

}  // namespace reuleaux::cli
