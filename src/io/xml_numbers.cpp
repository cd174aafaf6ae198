// SPDX-License-Identifier: BSD-3-Clause
#include "xml_numbers.hpp"

#include "reuleaux/core/error.hpp"

#include "number_text.hpp"

#include <array>
#include <cmath>
#include <cstring>
#include <string_view>

namespace reuleaux::io {
namespace {

struct NumericAttribute {
  const char* element;
  const char* attribute;
  std::size_t count;  ///< numbers the attribute holds
  bool ranged;        ///< within +-kMaxUrdfValue (geometry, kinematics), else only finite
};

// URDF's numeric attributes (http://wiki.ros.org/urdf/XML).
constexpr std::array<NumericAttribute, 27> kAttributes{{
    {"origin", "xyz", 3, true},
    {"origin", "rpy", 3, true},
    {"axis", "xyz", 3, false},  // any non-zero direction; the model normalises it
    {"limit", "lower", 1, true},
    {"limit", "upper", 1, true},
    {"limit", "effort", 1, false},
    {"limit", "velocity", 1, false},
    {"mimic", "multiplier", 1, true},
    {"mimic", "offset", 1, true},
    {"box", "size", 3, true},
    {"cylinder", "radius", 1, true},
    {"cylinder", "length", 1, true},
    {"sphere", "radius", 1, true},
    {"mesh", "scale", 3, true},
    {"mass", "value", 1, false},
    {"inertia", "ixx", 1, false},
    {"inertia", "ixy", 1, false},
    {"inertia", "ixz", 1, false},
    {"inertia", "iyy", 1, false},
    {"inertia", "iyz", 1, false},
    {"inertia", "izz", 1, false},
    {"dynamics", "damping", 1, false},
    {"dynamics", "friction", 1, false},
    {"safety_controller", "soft_lower_limit", 1, false},
    {"safety_controller", "soft_upper_limit", 1, false},
    {"safety_controller", "k_position", 1, false},
    {"safety_controller", "k_velocity", 1, false},
}};

void check_element(const tinyxml2::XMLElement& e, const std::string& source) {
  for (const NumericAttribute& a : kAttributes) {
    if (std::strcmp(e.Name(), a.element) != 0) {
      continue;
    }
    const char* text = e.Attribute(a.attribute);
    if (text == nullptr) {
      continue;
    }
    const std::string where = source + ": line " + std::to_string(e.GetLineNum()) + ": <" +
                              a.element + " " + a.attribute + "=\"" + text + "\">";
    const auto values = parse_doubles(text);
    // urdfdom reads a missing mesh scale or an empty attribute as its default.
    if (values && values->empty()) {
      continue;
    }
    if (!values || values->size() != a.count) {
      throw Error(where + ": expected " + std::to_string(a.count) +
                  (a.count == 1 ? " number" : " numbers"));
    }
    for (const double v : *values) {
      if (!std::isfinite(v)) {
        throw Error(where + ": " + number_text(v) + " is not a finite number");
      }
      if (a.ranged && !(std::abs(v) <= kMaxUrdfValue)) {
        throw Error(where + ": " + number_text(v) + " is outside +-" + number_text(kMaxUrdfValue) +
                    ", the range supported");
      }
    }
  }
}

void check_tree(const tinyxml2::XMLElement& e, const std::string& source, int depth) {
  check_element(e, source);
  // URDF nests four levels deep (robot/link/collision/geometry/box); deeper XML is not URDF
  // and is not read, so a hostile document cannot exhaust the stack here.
  if (depth > 16) {
    return;
  }
  for (const auto* c = e.FirstChildElement(); c != nullptr; c = c->NextSiblingElement()) {
    check_tree(*c, source, depth + 1);
  }
}

}  // namespace

void check_urdf_numbers(const tinyxml2::XMLElement& robot, const std::string& source) {
  check_tree(robot, source, 0);
}

}  // namespace reuleaux::io
