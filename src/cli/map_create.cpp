// SPDX-License-Identifier: BSD-3-Clause
// reuleaux map create: build a reachability map from a URDF.

#include "reuleaux/io/map_file.hpp"

#include "map_commands.hpp"
#include "map_common.hpp"

#include <iostream>
#include <memory>

namespace reuleaux::cli {
namespace {

struct CreateArgs {
  MapBuildArgs build;
  std::string output;
};

int run_create(const CreateArgs& args) {
  RobotSetup setup = load_robot_setup(args.build.robot);
  const std::optional<ReachabilityMap> map = build_map(args.build, setup, args.output);
  if (!map) {
    return 130;  // interrupted; the checkpoint is on disk
  }
  io::save_map(*map, args.output);
  std::error_code ec;
  std::filesystem::remove(checkpoint_path(args.output), ec);
  std::cout << "wrote " << args.output << ": " << map->spheres.size() << " spheres, "
            << map->poses.size() << " poses\n"
            << histogram_text(*map);
  return 0;
}

}  // namespace

void add_map_create(CLI::App& map, Action& run) {
  auto args = std::make_shared<CreateArgs>();
  CLI::App* sub = map.add_subcommand("create", "Build a reachability map of a robot's chain");
  add_map_build_options(*sub, args->build);
  sub->add_option("-o,--output", args->output,
                  "Output file (HDF5), e.g. robot_r0.08_reachability.h5")
      ->required();
  sub->callback([&run, args] { run = [args] { return run_create(*args); }; });
}

}  // namespace reuleaux::cli
