// SPDX-License-Identifier: BSD-3-Clause
#pragma once

/// @file
/// The numeric attributes of a URDF document, checked before urdfdom reads them (urdfdom drops
/// an element whose number it cannot read, or takes NaN and infinity as they are).

#include <tinyxml2.h>

#include <string>

namespace reuleaux::io {

/// The largest magnitude accepted for a URDF length, angle or scale: beyond it the kinematics
/// and the collision library lose all precision.
inline constexpr double kMaxUrdfValue = 1e6;

/// Checks every numeric attribute URDF defines (origin xyz/rpy, axis xyz, limit, mimic,
/// geometry sizes, mesh scale, mass and inertia, dynamics, safety and calibration values) in
/// `robot` and below: each must hold as many numbers as it should, all finite and within
/// +-kMaxUrdfValue. Throws reuleaux::Error naming `source`, the line, the element, the attribute
/// and its text.
void check_urdf_numbers(const tinyxml2::XMLElement& robot, const std::string& source);

}  // namespace reuleaux::io
