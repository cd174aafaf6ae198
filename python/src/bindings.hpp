// SPDX-License-Identifier: BSD-3-Clause
#pragma once

// What the parts of the Python module share: the objects Python holds (a robot, a chain, a
// map), the numpy conversions with their checks, and the registration of each part.

#include "reuleaux/core/reachability_map.hpp"
#include "reuleaux/core/types.hpp"
#include "reuleaux/pipeline/arm.hpp"
#include "reuleaux/pipeline/robot.hpp"

#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>

#include <cstddef>
#include <memory>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

namespace reuleaux::python {

namespace py = pybind11;

/// A bad argument shape, dtype or value, raised in Python as reuleaux.ArrayError (a subclass of
/// reuleaux.Error and ValueError).
class ArrayError : public std::invalid_argument {
 public:
  using std::invalid_argument::invalid_argument;
};

/// A robot description as loaded, with the request it was loaded from, so that other chains of
/// the same robot can be chosen.
struct PyRobot {
  pipeline::RobotRequest request;
  std::shared_ptr<const pipeline::Robot> robot;
};

/// A chain of a robot with its IK solver and (optionally) its self-collision check.
struct PyChain {
  std::shared_ptr<const pipeline::Arm> arm;
};

/// A reachability or inverse reachability map, shared by the arrays that view it.
struct PyMap {
  std::shared_ptr<const ReachabilityMap> map;
};

/// A C-contiguous float64 array (converted from other real dtypes when needed).
using RealArray = py::array_t<double, py::array::c_style | py::array::forcecast>;

/// Joint vectors of a chain of `dof` joints: one (dof,) or many (N, dof), read in place. The
/// array is kept, so the values can be read with the GIL released.
struct JointBatch {
  RealArray array;
  std::size_t count = 0;
  bool single = false;  ///< the argument was one vector

  /// Row-major values, dof per configuration.
  [[nodiscard]] const double* values() const { return array.data(); }
};

/// Poses: one (4, 4) or many (N, 4, 4).
struct PoseBatch {
  std::vector<Pose> poses;
  bool single = false;
};

/// Reads joint vectors from any array-like of real numbers (bool, int, float). `name` names the
/// argument in messages. Throws ArrayError on another dtype or shape.
[[nodiscard]] JointBatch joint_batch(const py::handle& value, std::size_t dof,
                                     const std::string& name);

/// Reads homogeneous transforms, each checked finite and rigid (orthonormal rotation, last row
/// 0 0 0 1, to 1e-6). Throws ArrayError naming the argument and the index of a bad pose.
[[nodiscard]] PoseBatch pose_batch(const py::handle& value, const std::string& name);

/// One pose (4, 4) from `value`.
[[nodiscard]] Pose single_pose(const py::handle& value, const std::string& name);

/// A (4, 4) float64 array of T.
[[nodiscard]] py::array_t<double> pose_array(const Pose& T);

/// A read-only array of the given shape and strides (bytes) over memory owned by `owner`.
template <typename T>
[[nodiscard]] py::array read_only_view(const T* data, std::vector<py::ssize_t> shape,
                                       std::vector<py::ssize_t> strides, const py::handle& owner) {
  py::array a(py::dtype::of<T>(), std::move(shape), std::move(strides), data, owner);
  a.attr("setflags")(py::arg("write") = false);
  return a;
}

/// A float64 array of `shape` filled from row-major `values`.
[[nodiscard]] py::array_t<double> to_array(const std::vector<double>& values,
                                           const std::vector<py::ssize_t>& shape);

/// A tool offset from None, a (4, 4) transform or x y z roll pitch yaw (m, rad).
[[nodiscard]] std::optional<Pose> tool_offset(const py::handle& value);

void register_robot(py::module_& m);
void register_maps(py::module_& m);
void register_placement(py::module_& m);

}  // namespace reuleaux::python
