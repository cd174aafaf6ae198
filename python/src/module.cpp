// SPDX-License-Identifier: BSD-3-Clause
// The reuleaux Python module: errors, small helpers, and the parts registered from the other
// files of this folder.

#include "reuleaux/core/error.hpp"
#include "reuleaux/pipeline/robot.hpp"

#include "bindings.hpp"
#include <pybind11/stl.h>

#include <cmath>

namespace reuleaux::python {
namespace {

void register_errors(py::module_& m) {
  const py::object error = py::reinterpret_steal<py::object>(PyErr_NewExceptionWithDoc(
      "reuleaux.Error",
      "Invalid input, configuration or file; the message names the file, the item and the "
      "value.",
      PyExc_RuntimeError, nullptr));
  m.attr("Error") = error;
  const py::tuple array_bases = py::make_tuple(error, py::handle(PyExc_ValueError));
  m.attr("ArrayError") = py::reinterpret_steal<py::object>(PyErr_NewExceptionWithDoc(
      "reuleaux.ArrayError",
      "An argument of the wrong shape, dtype or value (a reuleaux.Error and a ValueError).",
      array_bases.ptr(), nullptr));
  // The translator finds the classes on the module, so that nothing is kept in static storage.
  py::register_exception_translator([](std::exception_ptr p) {
    if (!p) {
      return;
    }
    try {
      std::rethrow_exception(p);
    } catch (const ArrayError& e) {
      const py::object cls = py::module_::import("reuleaux._reuleaux").attr("ArrayError");
      PyErr_SetString(cls.ptr(), e.what());
    } catch (const Error& e) {
      const py::object cls = py::module_::import("reuleaux._reuleaux").attr("Error");
      PyErr_SetString(cls.ptr(), e.what());
    }
  });
}

}  // namespace
}  // namespace reuleaux::python

PYBIND11_MODULE(_reuleaux, m) {
  using namespace reuleaux::python;
  m.doc() = "Reachability maps, inverse reachability maps and base placement of robot arms.";
  m.attr("__version__") = REULEAUX_PYTHON_VERSION;
  register_errors(m);
  m.def(
      "pose",
      [](const py::object& position, const py::object& orientation) {
        const JointBatch p = joint_batch(position, 3, "position");
        const JointBatch q = joint_batch(orientation, 4, "orientation");
        if (!p.single || !q.single) {
          throw ArrayError("pose: expected one position (3,) and one quaternion (4,)");
        }
        const double* v = q.values();
        const Eigen::Quaterniond quat(v[3], v[0], v[1], v[2]);
        if (!std::isfinite(quat.norm()) || std::abs(quat.norm() - 1.0) > 1e-3) {
          throw ArrayError("orientation: quaternion x y z w must have norm 1 (within 1e-3), got " +
                           std::to_string(quat.norm()));
        }
        reuleaux::Pose T = reuleaux::Pose::Identity();
        T.linear() = quat.normalized().toRotationMatrix();
        T.translation() = reuleaux::Vector3(p.values()[0], p.values()[1], p.values()[2]);
        if (!T.matrix().allFinite()) {
          throw ArrayError("position: has a non-finite value");
        }
        return pose_array(T);
      },
      py::arg("position"), py::arg("orientation") = std::vector<double>{0.0, 0.0, 0.0, 1.0},
      "A (4, 4) homogeneous transform from a position (m) and a unit quaternion x y z w.");
  m.def(
      "pose_rpy",
      [](double x, double y, double z, double roll, double pitch, double yaw) {
        return pose_array(reuleaux::pipeline::pose_from_xyz_rpy(x, y, z, roll, pitch, yaw));
      },
      py::arg("x"), py::arg("y"), py::arg("z"), py::arg("roll") = 0.0, py::arg("pitch") = 0.0,
      py::arg("yaw") = 0.0,
      "A (4, 4) homogeneous transform from x y z (m) and roll pitch yaw (rad, fixed axes: "
      "R = Rz(yaw) Ry(pitch) Rx(roll)), as the tool offsets and task files use.");
  register_robot(m);
  register_maps(m);
  register_placement(m);
}
