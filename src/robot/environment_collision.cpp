// SPDX-License-Identifier: BSD-3-Clause
#include "reuleaux/robot/environment_collision.hpp"

#include "reuleaux/core/error.hpp"
#include "reuleaux/robot/kinematics.hpp"

#include "collision_detail.hpp"

#include <algorithm>
#include <cassert>

namespace reuleaux {
namespace {

struct EnvironmentWorkspace final : ValidityWorkspace {
  explicit EnvironmentWorkspace(const KinematicChain& chain, std::size_t objects)
      : kinematics(chain),
        T_base_link(chain.link_anchors().size(), Pose::Identity()),
        T_base_object(objects, Pose::Identity()) {}
  KinematicsWorkspace kinematics;
  std::vector<Pose> T_base_link;
  std::vector<Pose> T_base_object;  ///< the frame each object is given in
  detail::NarrowPhase narrow_phase;
};

EnvironmentWorkspace& own(ValidityWorkspace& ws) {
  assert(dynamic_cast<EnvironmentWorkspace*>(&ws) != nullptr);
  return static_cast<EnvironmentWorkspace&>(ws);
}

struct CombinedWorkspace final : ValidityWorkspace {
  std::unique_ptr<ValidityWorkspace> self;
  std::unique_ptr<ValidityWorkspace> environment;
};

void check_size(const Scene& scene, const SceneObject& object) {
  const Geometry& g = object.geometry;
  const auto bad = [&](const std::string& what, double value) {
    throw Error(scene.source + ": object '" + object.name + "': " + what + " must be > 0, got " +
                std::to_string(value));
  };
  switch (g.type) {
    case ShapeType::Box:
      for (int i = 0; i < 3; ++i) {
        if (!(g.size[i] > 0.0)) {
          bad("box size", g.size[i]);
        }
      }
      break;
    case ShapeType::Cylinder:
      if (!(g.size.x() > 0.0)) {
        bad("cylinder radius", g.size.x());
      }
      if (!(g.size.y() > 0.0)) {
        bad("cylinder length", g.size.y());
      }
      break;
    case ShapeType::Sphere:
      if (!(g.size.x() > 0.0)) {
        bad("sphere radius", g.size.x());
      }
      break;
    case ShapeType::Mesh:
      if (object.mesh >= scene.meshes.size()) {
        throw Error(scene.source + ": object '" + object.name + "': mesh '" + g.mesh_uri +
                    "' was not loaded");
      }
      break;
  }
}

}  // namespace

struct EnvironmentChecker::Data {
  std::vector<detail::CollisionBody> objects;
  /// Per object: true when given in the world frame (then T_frame is T_world_frame = identity),
  /// false when carried by the base (then T_base_frame is constant).
  std::vector<bool> in_world;
  std::vector<Pose> T_base_frame;
  std::vector<std::size_t> robot_links;  ///< links with geometry
};

EnvironmentChecker::EnvironmentChecker(const CollisionModel& model, const KinematicChain& chain,
                                       const Scene& scene, const EnvironmentOptions& options)
    : model_(model), chain_(chain), options_(options), data_(std::make_unique<Data>()) {
  const auto& anchors = chain.link_anchors();
  if (anchors.size() != model.link_count()) {
    throw Error(model.source() + ": the chain '" + chain.base_link() + "' -> '" + chain.tip_link() +
                "' belongs to another robot (" + chain.source() + ")");
  }
  for (std::size_t l = 0; l < model.link_count(); ++l) {
    if (model.has_geometry(l)) {
      data_->robot_links.push_back(l);
    }
  }
  for (const SceneObject& object : scene.objects) {
    check_size(scene, object);
    detail::CollisionBody body;
    const TriangleMesh* mesh =
        object.geometry.type == ShapeType::Mesh ? &scene.meshes[object.mesh] : nullptr;
    body.parts.push_back(detail::make_part(object.geometry, mesh, object.mesh, {}));
    detail::finish_body(body);
    data_->objects.push_back(std::move(body));
    if (object.frame == kWorldFrame) {
      data_->in_world.push_back(true);
      data_->T_base_frame.push_back(Pose::Identity());
      continue;
    }
    data_->in_world.push_back(false);
    if (object.frame.empty() || object.frame == chain.base_link()) {
      data_->T_base_frame.push_back(Pose::Identity());
      continue;
    }
    std::size_t link = model.link_count();
    for (std::size_t l = 0; l < model.link_count(); ++l) {
      if (model.link_name(l) == object.frame) {
        link = l;
      }
    }
    if (link == model.link_count()) {
      throw Error(scene.source + ": object '" + object.name + "': frame '" + object.frame +
                  "' is neither '" + kWorldFrame + "' nor a link of the robot (" + model.source() +
                  ")");
    }
    if (anchors[link].anchor >= 0) {
      throw Error(scene.source + ": object '" + object.name + "': frame '" + object.frame +
                  "' moves with the chain '" + chain.base_link() + "' -> '" + chain.tip_link() +
                  "'; scene objects must be fixed to the world or to the base");
    }
    data_->T_base_frame.push_back(anchors[link].T_anchor_link);
  }
}

EnvironmentChecker::~EnvironmentChecker() = default;

std::unique_ptr<ValidityWorkspace> EnvironmentChecker::make_workspace() const {
  return std::make_unique<EnvironmentWorkspace>(chain_, data_->objects.size());
}

bool EnvironmentChecker::is_valid(const Eigen::Ref<const JointVector>& q,
                                  ValidityWorkspace& ws) const {
  return !in_collision(q, options_.T_world_base, ws);
}

namespace {

void place(const KinematicChain& chain, const Eigen::Ref<const JointVector>& q,
           const Pose& T_world_base, const std::vector<bool>& in_world,
           const std::vector<Pose>& T_base_frame, EnvironmentWorkspace& w) {
  forward_kinematics(chain, q, w.kinematics);
  link_poses(chain, w.kinematics, w.T_base_link);
  const Pose T_base_world = T_world_base.inverse();
  for (std::size_t o = 0; o < in_world.size(); ++o) {
    w.T_base_object[o] = in_world[o] ? T_base_world : T_base_frame[o];
  }
}

}  // namespace

bool EnvironmentChecker::in_collision(const Eigen::Ref<const JointVector>& q,
                                      const Pose& T_world_base, ValidityWorkspace& ws) const {
  EnvironmentWorkspace& w = own(ws);
  place(chain_, q, T_world_base, data_->in_world, data_->T_base_frame, w);
  const detail::CollisionModelData& d = model_.data();
  const detail::PairTest test =
      detail::pair_test(options_.mesh_test, options_.use_bounding_volumes);
  for (std::size_t o = 0; o < data_->objects.size(); ++o) {
    for (const std::size_t l : data_->robot_links) {
      if (detail::bodies_collide(d.links[l], w.T_base_link[l], data_->objects[o],
                                 w.T_base_object[o], test, w.narrow_phase)) {
        return true;
      }
    }
  }
  return false;
}

Clearance EnvironmentChecker::clearance(const Eigen::Ref<const JointVector>& q,
                                        const Pose& T_world_base, ValidityWorkspace& ws) const {
  EnvironmentWorkspace& w = own(ws);
  place(chain_, q, T_world_base, data_->in_world, data_->T_base_frame, w);
  const detail::CollisionModelData& d = model_.data();
  Clearance best;
  for (std::size_t o = 0; o < data_->objects.size(); ++o) {
    const detail::CollisionBody& object = data_->objects[o];
    for (const std::size_t l : data_->robot_links) {
      const detail::CollisionBody& link = d.links[l];
      for (const detail::CollisionPart& pl : link.parts) {
        const Pose T_pl = w.T_base_link[l] * pl.T_owner_part;
        for (const detail::CollisionPart& po : object.parts) {
          const Pose T_po = w.T_base_object[o] * po.T_owner_part;
          // Bounding spheres give a lower bound: skip pairs that cannot beat the best so far.
          const double lower = (T_pl * pl.sphere_centre - T_po * po.sphere_centre).norm() -
                               pl.sphere_radius - po.sphere_radius;
          if (lower >= best.distance_m) {
            continue;
          }
          const double dist = detail::parts_distance(
              pl, T_pl, po, T_po, options_.mesh_test == MeshTest::ConvexPieces, w.narrow_phase);
          if (dist < best.distance_m) {
            best = {dist, l, o};
          }
        }
      }
    }
  }
  return best;
}

CollisionChecker::CollisionChecker(const CollisionModel& model, const KinematicChain& chain,
                                   const AllowedCollisionMatrix& acm, const Scene& scene,
                                   const SelfCollisionOptions& self_options,
                                   const EnvironmentOptions& environment_options)
    : self_(model, chain, acm, self_options),
      environment_(model, chain, scene, environment_options) {}

std::unique_ptr<ValidityWorkspace> CollisionChecker::make_workspace() const {
  auto ws = std::make_unique<CombinedWorkspace>();
  ws->self = self_.make_workspace();
  ws->environment = environment_.make_workspace();
  return ws;
}

bool CollisionChecker::is_valid(const Eigen::Ref<const JointVector>& q,
                                ValidityWorkspace& ws) const {
  assert(dynamic_cast<CombinedWorkspace*>(&ws) != nullptr);
  auto& w = static_cast<CombinedWorkspace&>(ws);
  return self_.is_valid(q, *w.self) && environment_.is_valid(q, *w.environment);
}

bool CollisionChecker::is_valid_at(const Eigen::Ref<const JointVector>& q, const Pose& T_world_base,
                                   ValidityWorkspace& ws) const {
  assert(dynamic_cast<CombinedWorkspace*>(&ws) != nullptr);
  auto& w = static_cast<CombinedWorkspace&>(ws);
  return self_.is_valid(q, *w.self) && !environment_.in_collision(q, T_world_base, *w.environment);
}

}  // namespace reuleaux
