// SPDX-License-Identifier: BSD-3-Clause
// Connection points of `reuleaux place` to the map file reader and the collision checkers.

#include "place_adapters.hpp"

#include "reuleaux/core/error.hpp"
#include "reuleaux/core/inverse_reachability.hpp"
#include "reuleaux/io/map_file.hpp"
#include "reuleaux/io/scene_loader.hpp"
#include "reuleaux/robot/environment_collision.hpp"
#include "reuleaux/robot/self_collision.hpp"

#include <filesystem>
#include <iostream>

namespace reuleaux::cli {

ReachabilityMap load_inverse_map(const std::string& path) {
  std::error_code ec;
  if (!std::filesystem::is_regular_file(path, ec)) {
    throw Error(path + ": inverse reachability map file does not exist");
  }
  ReachabilityMap map = io::load_map(path);
  if (map.kind == MapKind::Reachability) {
    // A forward map serves as well: invert it here (what `reuleaux map inverse` writes).
    std::cerr << "note: " << path << " is a reachability map; using its inverse\n";
    map = invert_map(map);
  }
  if (map.poses.empty()) {
    throw Error(path + ": the map holds no reachable pose");
  }
  return map;
}

namespace {

/// The robot against a scene, with the placed frame at T_world_placed: the chain base then stands
/// at T_world_placed * T_placed_chainbase. Self-collision is checked separately.
class ScenePlacementValidator final : public PlacementValidator {
 public:
  ScenePlacementValidator(std::unique_ptr<EnvironmentChecker> checker,
                          const Pose& T_placed_chainbase)
      : checker_(std::move(checker)), T_placed_chainbase_(T_placed_chainbase) {}

  [[nodiscard]] std::unique_ptr<ValidityWorkspace> make_workspace() const override {
    return checker_->make_workspace();
  }
  [[nodiscard]] bool is_valid(const Pose& T_world_placed, const Eigen::Ref<const JointVector>& q,
                              ValidityWorkspace& ws) const override {
    return !checker_->in_collision(q, T_world_placed * T_placed_chainbase_, ws);
  }

 private:
  std::unique_ptr<EnvironmentChecker> checker_;
  Pose T_placed_chainbase_;
};

}  // namespace

PlacementValidators make_placement_validators(const LoadedRobot& robot, const KinematicChain& chain,
                                              const Pose& T_placed_chainbase,
                                              const std::string& scene_file,
                                              const std::string& acm_file, bool check_self) {
  PlacementValidators out;
  if (!check_self && scene_file.empty()) {
    out.notes.emplace_back("self-collision is not checked (--no-collision)");
    return out;
  }
  out.collision = make_collision_setup(robot, acm_file);
  if (check_self) {
    auto self =
        std::make_unique<SelfCollisionChecker>(*out.collision.model, chain, out.collision.acm);
    out.owned.push_back(std::make_unique<StatePlacementValidator>(*self));
    out.states.push_back(std::move(self));
  } else {
    out.notes.emplace_back("self-collision is not checked (--no-collision)");
  }
  if (!scene_file.empty()) {
    const Scene scene = io::load_scene(scene_file, &robot.model);
    out.owned.push_back(std::make_unique<ScenePlacementValidator>(
        std::make_unique<EnvironmentChecker>(*out.collision.model, chain, scene),
        T_placed_chainbase));
  }
  return out;
}

}  // namespace reuleaux::cli
