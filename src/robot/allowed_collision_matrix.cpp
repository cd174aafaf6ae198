// SPDX-License-Identifier: BSD-3-Clause
#include "reuleaux/robot/allowed_collision_matrix.hpp"

#include "reuleaux/core/error.hpp"

#include <algorithm>
#include <cassert>
#include <set>
#include <utility>

namespace reuleaux {
namespace {

std::pair<std::size_t, std::size_t> ordered(std::size_t a, std::size_t b) noexcept {
  return a < b ? std::make_pair(a, b) : std::make_pair(b, a);
}

auto lower_bound_of(std::vector<AcmEntry>& v, std::pair<std::size_t, std::size_t> key) {
  return std::lower_bound(v.begin(), v.end(), key, [](const AcmEntry& e, const auto& k) {
    return std::make_pair(e.link1, e.link2) < k;
  });
}

std::size_t srdf_link(const SemanticModel& srdf, const RobotModel& model, const std::string& name) {
  const auto l = model.find_link(name);
  if (!l) {
    throw Error(srdf.source + ": collision entry names unknown link '" + name + "' (robot '" +
                model.name() + "')");
  }
  return *l;
}

}  // namespace

const AcmEntry* find_entry(const AllowedCollisionMatrix& acm, std::size_t a,
                           std::size_t b) noexcept {
  const auto key = ordered(a, b);
  const auto it = std::lower_bound(
      acm.disabled.begin(), acm.disabled.end(), key,
      [](const AcmEntry& e, const auto& k) { return std::make_pair(e.link1, e.link2) < k; });
  if (it != acm.disabled.end() && it->link1 == key.first && it->link2 == key.second) {
    return &*it;
  }
  return nullptr;
}

bool is_disabled(const AllowedCollisionMatrix& acm, std::size_t a, std::size_t b) noexcept {
  return a == b || find_entry(acm, a, b) != nullptr;
}

void disable(AllowedCollisionMatrix& acm, std::size_t a, std::size_t b, const std::string& reason) {
  assert(a < acm.link_count && b < acm.link_count && a != b);
  const auto key = ordered(a, b);
  const auto it = lower_bound_of(acm.disabled, key);
  if (it != acm.disabled.end() && it->link1 == key.first && it->link2 == key.second) {
    return;
  }
  acm.disabled.insert(it, AcmEntry{key.first, key.second, reason});
}

void enable(AllowedCollisionMatrix& acm, std::size_t a, std::size_t b) {
  const auto key = ordered(a, b);
  const auto it = lower_bound_of(acm.disabled, key);
  if (it != acm.disabled.end() && it->link1 == key.first && it->link2 == key.second) {
    acm.disabled.erase(it);
  }
}

std::vector<std::size_t> rigid_link_groups(const RobotModel& model) {
  const auto& links = model.links();
  std::vector<std::size_t> group(links.size());
  for (std::size_t l = 0; l < links.size(); ++l) {
    std::size_t top = l;
    while (links[top].parent_joint &&
           model.joints()[*links[top].parent_joint].type == JointType::Fixed) {
      top = model.joints()[*links[top].parent_joint].parent_link;
    }
    group[l] = top;
  }
  return group;
}

AllowedCollisionMatrix adjacent_links_matrix(const RobotModel& model) {
  const auto& links = model.links();
  const std::size_t n = links.size();
  AllowedCollisionMatrix acm;
  acm.link_count = n;
  const std::vector<std::size_t> group = rigid_link_groups(model);

  std::vector<bool> group_has_geometry(n, false);
  for (std::size_t l = 0; l < n; ++l) {
    if (!links[l].collision.empty()) {
      group_has_geometry[group[l]] = true;
    }
  }
  // Graph of rigid groups, one edge per moving joint.
  std::vector<std::set<std::size_t>> neighbours(n);
  for (const Joint& j : model.joints()) {
    const std::size_t a = group[j.parent_link];
    const std::size_t b = group[j.child_link];
    if (a != b) {
      neighbours[a].insert(b);
      neighbours[b].insert(a);
    }
  }
  // For each group with geometry, the groups with geometry reached through groups without.
  std::vector<std::set<std::size_t>> adjacent(n);
  for (std::size_t g = 0; g < n; ++g) {
    if (group[g] != g || !group_has_geometry[g]) {
      continue;
    }
    std::set<std::size_t> seen{g};
    std::vector<std::size_t> stack(neighbours[g].begin(), neighbours[g].end());
    while (!stack.empty()) {
      const std::size_t h = stack.back();
      stack.pop_back();
      if (!seen.insert(h).second) {
        continue;
      }
      if (group_has_geometry[h]) {
        adjacent[g].insert(h);
      } else {
        stack.insert(stack.end(), neighbours[h].begin(), neighbours[h].end());
      }
    }
  }
  for (std::size_t a = 0; a < n; ++a) {
    if (links[a].collision.empty()) {
      continue;
    }
    for (std::size_t b = a + 1; b < n; ++b) {
      if (links[b].collision.empty()) {
        continue;
      }
      if (group[a] == group[b] || adjacent[group[a]].contains(group[b])) {
        disable(acm, a, b, "Adjacent");
      }
    }
  }
  return acm;
}

void apply_srdf(AllowedCollisionMatrix& acm, const SemanticModel& srdf, const RobotModel& model) {
  assert(acm.link_count == model.links().size());
  for (const std::string& name : srdf.disabled_default_links) {
    const std::size_t l = srdf_link(srdf, model, name);
    for (std::size_t other = 0; other < model.links().size(); ++other) {
      if (other != l) {
        disable(acm, l, other, "Default (SRDF)");
      }
    }
  }
  for (const LinkPair& p : srdf.enabled_collisions) {
    const std::size_t a = srdf_link(srdf, model, p.link1);
    const std::size_t b = srdf_link(srdf, model, p.link2);
    if (a != b) {
      enable(acm, a, b);
    }
  }
  for (const LinkPair& p : srdf.disabled_collisions) {
    const std::size_t a = srdf_link(srdf, model, p.link1);
    const std::size_t b = srdf_link(srdf, model, p.link2);
    if (a != b) {
      enable(acm, a, b);  // the SRDF's reason replaces an earlier one
      disable(acm, a, b, p.reason.empty() ? "SRDF" : p.reason);
    }
  }
}

}  // namespace reuleaux
