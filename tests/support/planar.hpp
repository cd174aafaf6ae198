// SPDX-License-Identifier: BSD-3-Clause
#pragma once

// Planar serial arms built in code: revolute joints about z, links along x. Closed-form oracles.

#include "reuleaux/robot/robot_model.hpp"

#include <vector>

namespace reuleaux::test {

/// base_link -> link1 -> ... -> tip, joint i at x = lengths[i-1] of the previous link,
/// limits +-pi. The tip sits lengths.back() beyond the last joint.
RobotModel planar_arm(const std::vector<double>& lengths);

}  // namespace reuleaux::test
