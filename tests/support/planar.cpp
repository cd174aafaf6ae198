// SPDX-License-Identifier: BSD-3-Clause
#include "support/planar.hpp"

#include <numbers>
#include <string>

namespace reuleaux::test {

RobotModel planar_arm(const std::vector<double>& lengths) {
  std::vector<Link> links;
  std::vector<Joint> joints;
  links.push_back(Link{"base_link", {}, {}, {}, {}});
  for (std::size_t i = 0; i < lengths.size(); ++i) {
    links.push_back(Link{"link" + std::to_string(i + 1), {}, {}, {}, {}});
    Joint j;
    j.name = "joint" + std::to_string(i + 1);
    j.type = JointType::Revolute;
    j.parent_link = i;
    j.child_link = i + 1;
    j.T_parent_joint.translation() = Vector3(i == 0 ? 0.0 : lengths[i - 1], 0.0, 0.0);
    j.axis = Vector3::UnitZ();
    j.limits = {true, -std::numbers::pi, std::numbers::pi, 1.0, 1.0};
    joints.push_back(j);
  }
  links.push_back(Link{"tip", {}, {}, {}, {}});
  Joint tip;
  tip.name = "tip_joint";
  tip.type = JointType::Fixed;
  tip.parent_link = lengths.size();
  tip.child_link = lengths.size() + 1;
  tip.T_parent_joint.translation() = Vector3(lengths.back(), 0.0, 0.0);
  joints.push_back(tip);
  return RobotModel("planar", std::move(links), std::move(joints), "planar_arm()");
}

}  // namespace reuleaux::test
