// SPDX-License-Identifier: BSD-3-Clause
#include "bindings.hpp"

#include <cmath>
#include <cstring>
#include <sstream>

namespace reuleaux::python {
namespace {

std::string shape_text(const py::array& a) {
  std::ostringstream s;
  s << '(';
  for (py::ssize_t i = 0; i < a.ndim(); ++i) {
    s << (i > 0 ? ", " : "") << a.shape(i);
  }
  s << (a.ndim() == 1 ? ",)" : ")");
  return s.str();
}

/// `value` as a C-contiguous float64 array; refuses anything but booleans and real numbers.
RealArray real_array(const py::handle& value, const std::string& name) {
  py::array a;
  try {
    a = py::array(py::module_::import("numpy").attr("asarray")(value));
  } catch (py::error_already_set& e) {
    throw ArrayError(name + ": not an array of numbers (" + std::string(e.what()) + ")");
  }
  const char kind = a.dtype().kind();
  if (kind != 'b' && kind != 'i' && kind != 'u' && kind != 'f') {
    throw ArrayError(name + ": expected real numbers, got an array of dtype " +
                     py::str(a.dtype()).cast<std::string>());
  }
  RealArray out = RealArray::ensure(a);
  if (!out) {
    throw ArrayError(name + ": cannot be read as float64 numbers");
  }
  return out;
}

}  // namespace

JointBatch joint_batch(const py::handle& value, std::size_t dof, const std::string& name) {
  const auto a = real_array(value, name);
  const auto n = static_cast<py::ssize_t>(dof);
  JointBatch batch;
  if (a.ndim() == 1 && a.shape(0) == n) {
    batch.single = true;
    batch.count = 1;
  } else if (a.ndim() == 2 && a.shape(1) == n) {
    batch.count = static_cast<std::size_t>(a.shape(0));
  } else {
    throw ArrayError(name + ": expected shape (" + std::to_string(dof) + ",) or (N, " +
                     std::to_string(dof) + ") for a chain of " + std::to_string(dof) +
                     " joints, got " + shape_text(a));
  }
  batch.array = a;
  return batch;
}

PoseBatch pose_batch(const py::handle& value, const std::string& name) {
  const auto a = real_array(value, name);
  PoseBatch batch;
  std::size_t count = 0;
  if (a.ndim() == 2 && a.shape(0) == 4 && a.shape(1) == 4) {
    batch.single = true;
    count = 1;
  } else if (a.ndim() == 3 && a.shape(1) == 4 && a.shape(2) == 4) {
    count = static_cast<std::size_t>(a.shape(0));
  } else {
    throw ArrayError(name +
                     ": expected a homogeneous transform of shape (4, 4) or (N, 4, 4), got " +
                     shape_text(a));
  }
  batch.poses.resize(count);
  const double* data = a.data();
  for (std::size_t i = 0; i < count; ++i) {
    const Eigen::Map<const Eigen::Matrix<double, 4, 4, Eigen::RowMajor>> M(data + 16 * i);
    const std::string which = batch.single ? name : name + "[" + std::to_string(i) + "]";
    if (!M.allFinite()) {
      throw ArrayError(which + ": has a non-finite value");
    }
    const Eigen::Matrix3d R = M.topLeftCorner<3, 3>();
    const double orthonormal =
        (R.transpose() * R - Eigen::Matrix3d::Identity()).cwiseAbs().maxCoeff();
    const double last_row = (M.row(3) - Eigen::RowVector4d(0, 0, 0, 1)).cwiseAbs().maxCoeff();
    if (orthonormal > 1e-6 || R.determinant() < 0.0 || last_row > 1e-12) {
      throw ArrayError(which +
                       ": not a rigid transform (the rotation must be orthonormal with "
                       "determinant 1 and the last row 0 0 0 1)");
    }
    Pose& T = batch.poses[i];
    T.matrix() = M;
  }
  return batch;
}

Pose single_pose(const py::handle& value, const std::string& name) {
  const auto a = real_array(value, name);
  if (a.ndim() != 2) {
    throw ArrayError(name + ": expected one transform of shape (4, 4), got shape " + shape_text(a));
  }
  return pose_batch(a, name).poses.front();
}

py::array_t<double> pose_array(const Pose& T) {
  py::array_t<double> out({4, 4});
  Eigen::Map<Eigen::Matrix<double, 4, 4, Eigen::RowMajor>>(out.mutable_data()) = T.matrix();
  return out;
}

py::array_t<double> to_array(const std::vector<double>& values,
                             const std::vector<py::ssize_t>& shape) {
  py::array_t<double> out(shape);
  if (!values.empty()) {
    std::memcpy(out.mutable_data(), values.data(), values.size() * sizeof(double));
  }
  return out;
}

std::optional<Pose> tool_offset(const py::handle& value) {
  if (value.is_none()) {
    return std::nullopt;
  }
  const auto a = real_array(value, "tool");
  if (a.ndim() == 1 && a.shape(0) == 6) {
    const double* v = a.data();
    for (int i = 0; i < 6; ++i) {
      if (!std::isfinite(v[i])) {
        throw ArrayError("tool: has a non-finite value");
      }
    }
    return pipeline::pose_from_xyz_rpy(v[0], v[1], v[2], v[3], v[4], v[5]);
  }
  if (a.ndim() == 2 && a.shape(0) == 4 && a.shape(1) == 4) {
    return single_pose(a, "tool");
  }
  throw ArrayError(
      "tool: expected x y z roll pitch yaw (6 numbers, m and rad) or a (4, 4) transform, got "
      "shape " +
      shape_text(a));
}

}  // namespace reuleaux::python
