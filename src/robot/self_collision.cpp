// SPDX-License-Identifier: BSD-3-Clause
#include "reuleaux/robot/self_collision.hpp"

#include "reuleaux/core/error.hpp"
#include "reuleaux/robot/kinematics.hpp"

#include "collision_detail.hpp"

#include <cassert>

namespace reuleaux {
namespace {

struct SelfCollisionWorkspace final : ValidityWorkspace {
  explicit SelfCollisionWorkspace(const KinematicChain& chain)
      : kinematics(chain), T_base_link(chain.link_anchors().size(), Pose::Identity()) {}
  KinematicsWorkspace kinematics;
  std::vector<Pose> T_base_link;
  /// Pairs left to the exact test, with the range of their Unsure part pairs in `parts`.
  struct Unsure {
    std::size_t pair = 0;
    std::size_t begin = 0;
    std::size_t end = 0;
  };
  std::vector<Unsure> unsure;
  std::vector<std::pair<std::size_t, std::size_t>> parts;
  detail::NarrowPhase narrow_phase;
};

SelfCollisionWorkspace& own(ValidityWorkspace& ws) {
  assert(dynamic_cast<SelfCollisionWorkspace*>(&ws) != nullptr);
  return static_cast<SelfCollisionWorkspace&>(ws);
}

}  // namespace

SelfCollisionChecker::SelfCollisionChecker(const CollisionModel& model, const KinematicChain& chain,
                                           const AllowedCollisionMatrix& acm,
                                           const SelfCollisionOptions& options)
    : model_(model), chain_(chain), options_(options) {
  const std::size_t n = model.link_count();
  if (acm.link_count != n) {
    throw Error(model.source() + ": the allowed-collision matrix is for a robot with " +
                std::to_string(acm.link_count) + " links, this one has " + std::to_string(n));
  }
  if (chain.link_anchors().size() != n) {
    throw Error(model.source() + ": the chain '" + chain.base_link() + "' -> '" + chain.tip_link() +
                "' belongs to another robot (" + chain.source() + ")");
  }
  const auto& anchors = chain.link_anchors();
  for (std::size_t a = 0; a < n; ++a) {
    if (!model.has_geometry(a)) {
      continue;
    }
    for (std::size_t b = a + 1; b < n; ++b) {
      if (!model.has_geometry(b) || is_disabled(acm, a, b)) {
        continue;
      }
      if (options.skip_rigid_pairs && anchors[a].anchor == anchors[b].anchor) {
        continue;
      }
      pairs_.emplace_back(a, b);
    }
  }
}

std::unique_ptr<ValidityWorkspace> SelfCollisionChecker::make_workspace() const {
  return std::make_unique<SelfCollisionWorkspace>(chain_);
}

const KinematicsWorkspace* SelfCollisionChecker::checked_kinematics(
    const ValidityWorkspace& ws) const noexcept {
  return &static_cast<const SelfCollisionWorkspace&>(ws).kinematics;
}

bool SelfCollisionChecker::is_valid(const Eigen::Ref<const JointVector>& q,
                                    ValidityWorkspace& ws) const {
  return !in_collision(q, ws);
}

bool SelfCollisionChecker::in_collision(const Eigen::Ref<const JointVector>& q,
                                        ValidityWorkspace& ws) const {
  SelfCollisionWorkspace& w = own(ws);
  forward_kinematics(chain_, q, w.kinematics);
  link_poses(chain_, w.kinematics, w.T_base_link);
  const detail::CollisionModelData& d = model_.data();
  const detail::PairTest test =
      detail::pair_test(options_.mesh_test, options_.use_bounding_volumes);
  // Cheap tests on every pair first, so that a certain contact anywhere spares the exact
  // (triangle-level) tests of the pairs that only might touch.
  // The screen lists the part pairs it left open; only those get the exact test.
  w.unsure.clear();
  w.parts.clear();
  for (std::size_t k = 0; k < pairs_.size(); ++k) {
    const auto& [a, b] = pairs_[k];
    const std::size_t begin = w.parts.size();
    switch (detail::screen_bodies(d.links[a], w.T_base_link[a], d.links[b], w.T_base_link[b], test,
                                  w.narrow_phase, &w.parts)) {
      case detail::Contact::Certain:
        return true;
      case detail::Contact::Unsure:
        w.unsure.push_back({k, begin, w.parts.size()});
        break;
      case detail::Contact::Apart:
        w.parts.resize(begin);
        break;
    }
  }
  const std::span<const std::pair<std::size_t, std::size_t>> parts(w.parts);
  for (const SelfCollisionWorkspace::Unsure& u : w.unsure) {
    const auto& [a, b] = pairs_[u.pair];
    if (detail::part_pairs_collide(d.links[a], w.T_base_link[a], d.links[b], w.T_base_link[b],
                                   parts.subspan(u.begin, u.end - u.begin), w.narrow_phase)) {
      return true;
    }
  }
  return false;
}

std::vector<LinkIndexPair> SelfCollisionChecker::colliding_pairs(
    const Eigen::Ref<const JointVector>& q, ValidityWorkspace& ws) const {
  SelfCollisionWorkspace& w = own(ws);
  forward_kinematics(chain_, q, w.kinematics);
  link_poses(chain_, w.kinematics, w.T_base_link);
  const detail::CollisionModelData& d = model_.data();
  const detail::PairTest test =
      detail::pair_test(options_.mesh_test, options_.use_bounding_volumes);
  std::vector<LinkIndexPair> out;
  for (const auto& [a, b] : pairs_) {
    if (detail::bodies_collide(d.links[a], w.T_base_link[a], d.links[b], w.T_base_link[b], test,
                               w.narrow_phase)) {
      out.emplace_back(a, b);
    }
  }
  return out;
}

}  // namespace reuleaux
