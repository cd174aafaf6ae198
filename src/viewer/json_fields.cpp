// SPDX-License-Identifier: BSD-3-Clause
#include "viewer/json_fields.hpp"

#include "reuleaux/core/error.hpp"

#include <cmath>

namespace reuleaux::viewer {

using nlohmann::json;

const json& json_field(const json& obj, const char* key, bool (json::*is_kind)() const noexcept,
                       const std::string& where) {
  const auto it = obj.find(key);
  if (it == obj.end() || !((*it).*is_kind)()) {
    throw Error(where + ": missing or malformed '" + key + "'");
  }
  return *it;
}

Eigen::VectorXd json_numbers(const json& array, std::size_t expected, const std::string& where) {
  if (!array.is_array() || array.size() != expected) {
    throw Error(where + ": expected " + std::to_string(expected) + " numbers, got " +
                array.dump().substr(0, 80));
  }
  Eigen::VectorXd out(static_cast<Eigen::Index>(expected));
  for (std::size_t i = 0; i < expected; ++i) {
    if (!array[i].is_number() || !std::isfinite(array[i].get<double>())) {
      throw Error(where + ": value " + array[i].dump() + " is not a finite number");
    }
    out[static_cast<Eigen::Index>(i)] = array[i].get<double>();
  }
  return out;
}

Pose json_pose(const json& obj, const std::string& where) {
  if (!obj.is_object()) {
    throw Error(where + ": expected a pose {position, orientation_xyzw}, got " +
                obj.dump().substr(0, 80));
  }
  const Eigen::VectorXd p =
      json_numbers(json_field(obj, "position", &json::is_array, where), 3, where + " position");
  const Eigen::VectorXd q = json_numbers(
      json_field(obj, "orientation_xyzw", &json::is_array, where), 4, where + " orientation_xyzw");
  if (std::abs(q.norm() - 1.0) > 1e-3) {
    throw Error(where + ": orientation_xyzw is not a unit quaternion (norm " +
                std::to_string(q.norm()) + ")");
  }
  Pose T = Pose::Identity();
  T.linear() = Eigen::Quaterniond(q[3], q[0], q[1], q[2]).normalized().toRotationMatrix();
  T.translation() = p;
  return T;
}

json vector_json(const Eigen::Ref<const Eigen::VectorXd>& v) {
  json out = json::array();
  for (Eigen::Index i = 0; i < v.size(); ++i) {
    out.push_back(v[i]);
  }
  return out;
}

json pose_json(const Pose& T) {
  const Eigen::Quaterniond q(T.linear());
  return {{"position", vector_json(T.translation())},
          {"orientation_xyzw", vector_json(q.coeffs())}};
}

}  // namespace reuleaux::viewer
