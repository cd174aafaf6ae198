// SPDX-License-Identifier: BSD-3-Clause
#include "json.hpp"

#include "format.hpp"

namespace reuleaux::cli {

Json pose_json(const Pose& T) {
  const Eigen::Quaterniond q(T.linear());
  const Vector3 p = T.translation();
  return Json{{"position", {p.x(), p.y(), p.z()}},
              {"orientation_xyzw", {q.x(), q.y(), q.z(), q.w()}}};
}

Json vector_json(const Eigen::Ref<const Eigen::VectorXd>& v) {
  Json a = Json::array();
  for (Eigen::Index i = 0; i < v.size(); ++i) {
    a.push_back(v[i]);
  }
  return a;
}

std::string pose_text(const Pose& T) {
  const Eigen::Quaterniond q(T.linear());
  const Vector3 p = T.translation();
  return "xyz " + format_number(p.x()) + " " + format_number(p.y()) + " " + format_number(p.z()) +
         " m, quaternion xyzw " + format_number(q.x()) + " " + format_number(q.y()) + " " +
         format_number(q.z()) + " " + format_number(q.w());
}

}  // namespace reuleaux::cli
