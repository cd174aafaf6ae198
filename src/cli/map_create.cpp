// SPDX-License-Identifier: BSD-3-Clause
// reuleaux map create: build a reachability map from a URDF.

#include "map_commands.hpp"
#include "map_options.hpp"
#include "ranks.hpp"

#include <iostream>
#include <memory>

namespace reuleaux::cli {
namespace {

struct CreateArgs {
  MapBuildArgs build;
  std::string output;
};

int report(const CreateArgs& args, const std::optional<ReachabilityMap>& map) {
  if (!map) {
    return kExitInterrupted;  // the checkpoint is on disk
  }
  std::cout << "wrote " << args.output << ": " << map->spheres.size() << " spheres, "
            << map->poses.size() << " poses\n"
            << histogram_text(*map);
  return kExitOk;
}

int run_create(const CreateArgs& args) {
  if (!shares_work()) {
    return report(args, build_map(args.build, args.output));
  }
  // Launched by mpirun or srun (possibly as a single process): every rank takes a share.
  return run_on_ranks([&](pipeline::WorkDistributor& distributor) {
    const std::optional<ReachabilityMap> map =
        build_map(args.build, args.output, true, &distributor);
    return distributor.is_root() ? report(args, map) : kExitOk;
  });
}

}  // namespace

void add_map_create(CLI::App& map, Action& run) {
  auto args = std::make_shared<CreateArgs>();
  CLI::App* sub = map.add_subcommand("create", "Build a reachability map of a robot's chain");
  add_map_build_options(*sub, args->build);
  sub->add_option("-o,--output", args->output,
                  "Output file (HDF5), e.g. robot_r0.08_reachability.h5")
      ->required();
  set_house_style(*sub);
  sub->callback([&run, args] { run = [args] { return run_create(*args); }; });
}

}  // namespace reuleaux::cli
