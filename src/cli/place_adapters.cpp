// SPDX-License-Identifier: BSD-3-Clause
// Connection points of `reuleaux place` to the map file reader and the collision checkers.
// In this build neither is present: the map reader reports that it is missing, self-collision
// is not checked (a note says so) and a scene file is refused. Each body is one call once those
// parts are there (io::load_map, the self-collision StateValidator wrapped in
// StatePlacementValidator, and the scene checker, which implements PlacementValidator).

#include "place_adapters.hpp"

#include "reuleaux/core/error.hpp"

#include <filesystem>

namespace reuleaux::cli {

ReachabilityMap load_inverse_map(const std::string& path) {
  std::error_code ec;
  if (!std::filesystem::is_regular_file(path, ec)) {
    throw Error(path + ": inverse reachability map file does not exist");
  }
  throw Error(path +
              ": reading map files needs the HDF5 map reader, which is not part of this "
              "build");
}

PlacementValidators make_placement_validators(const LoadedRobot& /*robot*/,
                                              const KinematicChain& /*chain*/,
                                              const std::string& scene_file) {
  PlacementValidators out;
  if (!scene_file.empty()) {
    throw Error(scene_file + ": scene collision checking is not part of this build");
  }
  out.notes.emplace_back(
      "self-collision is not checked: the collision checker is not part of "
      "this build");
  return out;
}

}  // namespace reuleaux::cli
