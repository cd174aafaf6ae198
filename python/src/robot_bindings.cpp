// SPDX-License-Identifier: BSD-3-Clause
// Robots, chains, forward and inverse kinematics, self-collision and scenes.

#include "reuleaux/core/error.hpp"
#include "reuleaux/io/scene_loader.hpp"
#include "reuleaux/io/urdf_loader.hpp"
#include "reuleaux/pipeline/acm_cache.hpp"
#include "reuleaux/robot/environment_collision.hpp"
#include "reuleaux/robot/kinematics.hpp"
#include "reuleaux/robot/scene.hpp"

#include "bindings.hpp"
#include <pybind11/stl.h>
#include <pybind11/stl/filesystem.h>

#include <cstdint>
#include <cstdlib>
#include <map>
#include <optional>

namespace reuleaux::python {
namespace {

/// One pose's IK solutions, as Python sees them.
struct PyIkResult {
  py::array_t<double> solutions;  ///< (k, dof)
  std::string status;
};

/// The IK solutions of many poses, stored together: pose i's solutions are rows
/// [offsets[i], offsets[i + 1]) of `solutions`.
struct PyIkBatch {
  std::size_t dof = 0;
  std::vector<double> solutions;
  std::vector<std::uint64_t> offsets{0};
  std::vector<IkStatus> status;
};

constexpr const char* kStatusDoc =
    "'solved' (at least one solution within the limits), 'no solution' (a closed-form solver "
    "proved there is none), 'out of reach' (plainly beyond the chain's reach) or 'not converged' "
    "(a numeric search found none; the pose may still be reachable)";

pipeline::ArmOptions arm_options(const std::string& ik, bool collision,
                                 std::optional<std::size_t> max_solutions) {
  pipeline::ArmOptions options;
  options.ik = ik;
  options.self_collision = collision;
  // As the command line: without an SRDF or matrix file, the automatic matrix, cached.
  options.automatic_acm = true;
  options.acm_cache_dir = pipeline::default_cache_dir();
  if (max_solutions) {
    if (*max_solutions == 0) {
      throw ArrayError("max_solutions must be >= 1, got 0");
    }
    options.ik_options.numeric.max_solutions = *max_solutions;
  }
  return options;
}

PyChain make_chain(const pipeline::RobotRequest& request, const std::string& ik, bool collision,
                   std::optional<std::size_t> max_solutions) {
  const pipeline::ArmOptions options = arm_options(ik, collision, max_solutions);
  py::gil_scoped_release release;
  return PyChain{pipeline::make_arm(request, options)};
}

PyRobot from_urdf(const std::filesystem::path& urdf,
                  const std::optional<std::filesystem::path>& srdf,
                  const std::vector<std::filesystem::path>& package_paths,
                  const std::map<std::string, double>& joints,
                  const std::optional<std::filesystem::path>& acm,
                  const std::optional<std::string>& group, const std::optional<std::string>& base,
                  const std::optional<std::string>& tip, const py::object& tool) {
  pipeline::RobotRequest r;
  r.urdf = urdf;
  r.srdf = srdf.value_or(std::filesystem::path{});
  r.group = group.value_or("");
  r.base_link = base.value_or("");
  r.tip_link = tip.value_or("");
  r.acm_file = acm.value_or(std::filesystem::path{});
  r.T_tip_tool = tool_offset(tool);
  r.package_paths = package_paths;
  if (const char* env = std::getenv("ROS_PACKAGE_PATH")) {
    for (auto& p : io::split_path_list(env)) {
      r.package_paths.push_back(std::move(p));
    }
  }
  for (const auto& [name, value] : joints) {
    r.fixed_joints.emplace_back(name, value);
  }
  std::shared_ptr<const pipeline::Robot> robot;
  {
    py::gil_scoped_release release;
    robot = pipeline::load_robot(r);
  }
  return PyRobot{std::move(r), std::move(robot)};
}

py::array_t<double> vector_array(const JointVector& v) {
  py::array_t<double> out(v.size());
  std::copy(v.data(), v.data() + v.size(), out.mutable_data());
  return out;
}

py::object fk(const PyChain& c, const py::object& q) {
  const KinematicChain& chain = c.arm->chain();
  const std::size_t dof = chain.dof();
  const JointBatch batch = joint_batch(q, dof, "q");
  py::array_t<double> out =
      batch.single ? py::array_t<double>({4, 4})
                   : py::array_t<double>({batch.count, std::size_t{4}, std::size_t{4}});
  double* data = out.mutable_data();
  {
    py::gil_scoped_release release;
    KinematicsWorkspace ws(chain);
    for (std::size_t i = 0; i < batch.count; ++i) {
      const Eigen::Map<const JointVector> qi(batch.values() + i * dof,
                                             static_cast<Eigen::Index>(dof));
      Eigen::Map<Eigen::Matrix<double, 4, 4, Eigen::RowMajor>>(data + 16 * i) =
          forward_kinematics(chain, qi, ws).matrix();
    }
  }
  return out;
}

py::object jacobian_of(const PyChain& c, const py::object& q) {
  const KinematicChain& chain = c.arm->chain();
  const std::size_t dof = chain.dof();
  const JointBatch batch = joint_batch(q, dof, "q");
  py::array_t<double> out = batch.single ? py::array_t<double>({std::size_t{6}, dof})
                                         : py::array_t<double>({batch.count, std::size_t{6}, dof});
  double* data = out.mutable_data();
  {
    py::gil_scoped_release release;
    KinematicsWorkspace ws(chain);
    Jacobian J(6, static_cast<Eigen::Index>(dof));
    for (std::size_t i = 0; i < batch.count; ++i) {
      const Eigen::Map<const JointVector> qi(batch.values() + i * dof,
                                             static_cast<Eigen::Index>(dof));
      static_cast<void>(forward_kinematics(chain, qi, ws));
      jacobian(chain, ws, J);
      Eigen::Map<Eigen::Matrix<double, 6, Eigen::Dynamic, Eigen::RowMajor>>(
          data + 6 * dof * i, 6, static_cast<Eigen::Index>(dof)) = J;
    }
  }
  return out;
}

/// Solves every pose of `poses` into `out`.
void solve_all(const pipeline::Arm& arm, const std::vector<Pose>& poses, PyIkBatch& out) {
  const IkSolver& solver = arm.solver();
  const std::size_t dof = arm.chain().dof();
  out.dof = dof;
  out.status.reserve(poses.size());
  out.offsets.reserve(poses.size() + 1);
  const std::unique_ptr<IkWorkspace> ws = solver.make_workspace();
  IkResult result;
  for (const Pose& T : poses) {
    solver.solve(T, *ws, result);
    for (std::size_t k = 0; k < result.count; ++k) {
      const auto q = result.solution(k);
      out.solutions.insert(out.solutions.end(), q.data(), q.data() + dof);
    }
    out.status.push_back(result.status);
    out.offsets.push_back(out.solutions.size() / std::max<std::size_t>(dof, 1));
  }
}

PyIkResult batch_item(const PyIkBatch& b, std::size_t i) {
  const std::size_t first = b.offsets[i];
  const std::size_t count = b.offsets[i + 1] - first;
  const auto begin = b.solutions.begin() + static_cast<std::ptrdiff_t>(first * b.dof);
  std::vector<double> values(begin, begin + static_cast<std::ptrdiff_t>(count * b.dof));
  return PyIkResult{
      to_array(values, {static_cast<py::ssize_t>(count), static_cast<py::ssize_t>(b.dof)}),
      std::string(to_string(b.status[i]))};
}

PyIkBatch ik_batch(const PyChain& c, const py::object& poses) {
  PoseBatch batch = pose_batch(poses, "T");
  PyIkBatch out;
  py::gil_scoped_release release;
  solve_all(*c.arm, batch.poses, out);
  return out;
}

py::object in_collision(const PyChain& c, const py::object& q) {
  const SelfCollisionChecker* checker = c.arm->self_collision();
  if (checker == nullptr) {
    throw Error("this chain has no self-collision check (it was made with collision=False)");
  }
  const std::size_t dof = c.arm->chain().dof();
  const JointBatch batch = joint_batch(q, dof, "q");
  py::array_t<bool> out(static_cast<py::ssize_t>(batch.count));
  bool* data = out.mutable_data();
  {
    py::gil_scoped_release release;
    const std::unique_ptr<ValidityWorkspace> ws = checker->make_workspace();
    for (std::size_t i = 0; i < batch.count; ++i) {
      const Eigen::Map<const JointVector> qi(batch.values() + i * dof,
                                             static_cast<Eigen::Index>(dof));
      data[i] = checker->in_collision(qi, *ws);
    }
  }
  if (batch.single) {
    return py::bool_(data[0]);
  }
  return out;
}

py::object scene_collision(const PyChain& c, const Scene& scene, const py::object& q,
                           const py::object& base) {
  const CollisionModel* model = c.arm->collision_model();
  if (model == nullptr) {
    throw Error("this chain has no collision model (it was made with collision=False)");
  }
  const Pose T_world_base = base.is_none() ? Pose::Identity() : single_pose(base, "base");
  const std::size_t dof = c.arm->chain().dof();
  const JointBatch batch = joint_batch(q, dof, "q");
  py::array_t<bool> out(static_cast<py::ssize_t>(batch.count));
  bool* data = out.mutable_data();
  {
    py::gil_scoped_release release;
    const EnvironmentChecker checker(*model, c.arm->chain(), scene);
    const std::unique_ptr<ValidityWorkspace> ws = checker.make_workspace();
    for (std::size_t i = 0; i < batch.count; ++i) {
      const Eigen::Map<const JointVector> qi(batch.values() + i * dof,
                                             static_cast<Eigen::Index>(dof));
      data[i] = checker.in_collision(qi, T_world_base, *ws);
    }
  }
  if (batch.single) {
    return py::bool_(data[0]);
  }
  return out;
}

std::vector<std::string> link_names(const RobotModel& model) {
  std::vector<std::string> names;
  for (const auto& link : model.links()) {
    names.push_back(link.name);
  }
  return names;
}

}  // namespace

void register_robot(py::module_& m) {
  py::class_<PyIkResult>(m, "IkResult", "The inverse kinematics solutions of one tool pose.")
      .def_readonly("solutions", &PyIkResult::solutions,
                    "(k, dof) float64: every solution within the joint limits (rad or m, ordered "
                    "as the chain's joint_names); k = 0 when there is none")
      .def_readonly("status", &PyIkResult::status, kStatusDoc)
      .def("__len__",
           [](const PyIkResult& r) { return static_cast<std::size_t>(r.solutions.shape(0)); })
      .def("__repr__", [](const PyIkResult& r) {
        return "<reuleaux.IkResult " + r.status + ", " + std::to_string(r.solutions.shape(0)) +
               " solutions>";
      });

  py::class_<PyIkBatch>(
      m, "IkBatch",
      "The IK solutions of N tool poses, stored together. batch[i] is pose i's IkResult; "
      "solutions[offsets[i]:offsets[i + 1]] are its solutions.")
      .def("__len__", [](const PyIkBatch& b) { return b.status.size(); })
      .def(
          "__getitem__",
          [](const PyIkBatch& b, std::ptrdiff_t i) {
            const auto n = static_cast<std::ptrdiff_t>(b.status.size());
            if (i < -n || i >= n) {
              throw py::index_error("IkBatch index " + std::to_string(i) + " out of range for " +
                                    std::to_string(n) + " poses");
            }
            return batch_item(b, static_cast<std::size_t>(i < 0 ? i + n : i));
          },
          py::arg("i"))
      .def_property_readonly(
          "solutions",
          [](const py::object& self) {
            const auto& b = self.cast<const PyIkBatch&>();
            const auto rows = static_cast<py::ssize_t>(b.offsets.back());
            const auto dof = static_cast<py::ssize_t>(b.dof);
            return read_only_view(b.solutions.data(), {rows, dof},
                                  {dof * static_cast<py::ssize_t>(sizeof(double)),
                                   static_cast<py::ssize_t>(sizeof(double))},
                                  self);
          },
          "(M, dof) float64: the solutions of every pose, pose by pose (a view)")
      .def_property_readonly(
          "offsets",
          [](const py::object& self) {
            const auto& b = self.cast<const PyIkBatch&>();
            return read_only_view(b.offsets.data(), {static_cast<py::ssize_t>(b.offsets.size())},
                                  {static_cast<py::ssize_t>(sizeof(std::uint64_t))}, self);
          },
          "(N + 1,) uint64: pose i's solutions are rows offsets[i] to offsets[i + 1]")
      .def_property_readonly(
          "counts",
          [](const PyIkBatch& b) {
            py::array_t<std::uint64_t> out(static_cast<py::ssize_t>(b.status.size()));
            for (std::size_t i = 0; i < b.status.size(); ++i) {
              out.mutable_data()[i] = b.offsets[i + 1] - b.offsets[i];
            }
            return out;
          },
          "(N,) uint64: the number of solutions of each pose")
      .def_property_readonly(
          "status",
          [](const PyIkBatch& b) {
            std::vector<std::string> s;
            s.reserve(b.status.size());
            for (const IkStatus st : b.status) {
              s.emplace_back(to_string(st));
            }
            return s;
          },
          "list of str, one per pose: see IkResult.status");

  py::class_<PyChain>(m, "Chain",
                      "A serial chain of a robot (base link to tip link, plus a tool offset) with "
                      "its IK solver and, unless made with collision=False, its self-collision "
                      "check. Joint values are in rad (revolute) or m (prismatic), ordered as "
                      "joint_names; poses are 4 x 4 homogeneous transforms T_base_tool of the "
                      "tool in the chain's base-link frame, in m. Immutable; safe to share "
                      "between threads.")
      .def_property_readonly(
          "dof", [](const PyChain& c) { return c.arm->chain().dof(); }, "number of moving joints")
      .def_property_readonly("joint_names",
                             [](const PyChain& c) { return c.arm->chain().joint_names(); })
      .def_property_readonly("base_link",
                             [](const PyChain& c) { return c.arm->chain().base_link(); })
      .def_property_readonly("tip_link", [](const PyChain& c) { return c.arm->chain().tip_link(); })
      .def_property_readonly(
          "tool", [](const PyChain& c) { return pose_array(c.arm->chain().tool_offset()); },
          "(4, 4): the tool offset T_tip_tool after the tip link (m)")
      .def_property_readonly(
          "lower", [](const PyChain& c) { return vector_array(c.arm->chain().lower_limits()); },
          "(dof,): lower joint limits (rad or m)")
      .def_property_readonly(
          "upper", [](const PyChain& c) { return vector_array(c.arm->chain().upper_limits()); },
          "(dof,): upper joint limits (rad or m)")
      .def_property_readonly(
          "reach", [](const PyChain& c) { return c.arm->chain().reach_radius(); },
          "an upper bound of the tool's distance from the base frame's origin (m)")
      .def_property_readonly(
          "solver", [](const PyChain& c) { return std::string(c.arm->solver().name()); },
          "the IK solver in use: 'ur', 'opw', 'shoulder', 'numeric' or 'ikfast'")
      .def_property_readonly(
          "collision", [](const PyChain& c) { return c.arm->collision(); },
          "'self' when IK solutions are checked for self-collision, else 'none'")
      .def_property_readonly("robot_name",
                             [](const PyChain& c) { return c.arm->chain().robot_name(); })
      .def("fk", &fk, py::arg("q"),
           "Forward kinematics: the tool pose T_base_tool in the chain's base frame.\n\n"
           "q: (dof,) or (N, dof) joint values in rad (revolute) or m (prismatic), ordered as "
           "joint_names.\nReturns (4, 4) or (N, 4, 4) float64 homogeneous transforms, "
           "translations in m.")
      .def("jacobian", &jacobian_of, py::arg("q"),
           "The geometric Jacobian of the tool point in the chain's base frame.\n\n"
           "q: (dof,) or (N, dof) joint values (rad or m).\nReturns (6, dof) or (N, 6, dof): rows "
           "0-2 the linear velocity (m/s), rows 3-5 the angular velocity (rad/s) per unit joint "
           "velocity.")
      .def(
          "ik",
          [](const PyChain& c, const py::object& T) {
            const Pose pose = single_pose(T, "T");
            PyIkBatch out;
            {
              py::gil_scoped_release release;
              solve_all(*c.arm, {pose}, out);
            }
            return batch_item(out, 0);
          },
          py::arg("T"),
          "Inverse kinematics of one tool pose: every solution within the joint limits that the "
          "chain's solver finds (all of them for the closed-form solvers).\n\n"
          "T: (4, 4) T_base_tool, the tool in the chain's base frame (m).\nReturns an IkResult "
          "(.solutions (k, dof), .status). An unreachable pose is a result with no solution, not "
          "an error. Solutions are not checked for collision (see in_collision).")
      .def("ik_batch", &ik_batch, py::arg("T"),
           "Inverse kinematics of many tool poses, without holding the GIL.\n\n"
           "T: (N, 4, 4) poses T_base_tool (m).\nReturns an IkBatch: batch[i] is the IkResult of "
           "pose i; batch.solutions, batch.offsets and batch.counts hold them all as arrays.")
      .def("in_collision", &in_collision, py::arg("q"),
           "Self-collision of configurations: True where two links that may not touch (the "
           "allowed-collision matrix: adjacent links, the SRDF's pairs or the acm file) collide."
           "\n\nq: (dof,) or (N, dof) joint values (rad or m).\nReturns a bool, or an (N,) bool "
           "array. Raises reuleaux.Error for a chain made with collision=False.")
      .def("scene_collision", &scene_collision, py::arg("scene"), py::arg("q"),
           py::arg("base") = py::none(),
           "Collision with a scene: True where a link of the robot touches one of its objects."
           "\n\nscene: a Scene (objects in frame 'world', a link of the robot, or the chain's "
           "base frame when they name none). q: (dof,) or (N, dof) joint values (rad or m). "
           "base: (4, 4) T_world_base, the chain's base in the world frame (default identity).\n"
           "Returns a bool, or an (N,) bool array. Raises reuleaux.Error for a chain made with "
           "collision=False.")
      .def("__repr__", [](const PyChain& c) {
        const KinematicChain& ch = c.arm->chain();
        return "<reuleaux.Chain " + ch.robot_name() + ": " + ch.base_link() + " -> " +
               ch.tip_link() + ", " + std::to_string(ch.dof()) + " DOF, IK " +
               std::string(c.arm->solver().name()) + ", collision " + c.arm->collision() + ">";
      });

  py::class_<PyRobot>(m, "Robot",
                      "A robot description (URDF, optionally SRDF) and its default chain.")
      .def_static("from_urdf", &from_urdf, py::arg("urdf"), py::kw_only(),
                  py::arg("srdf") = py::none(),
                  py::arg("package_paths") = std::vector<std::filesystem::path>{},
                  py::arg("joints") = std::map<std::string, double>{}, py::arg("acm") = py::none(),
                  py::arg("group") = py::none(), py::arg("base") = py::none(),
                  py::arg("tip") = py::none(), py::arg("tool") = py::none(),
                  "Loads a robot as the command line does.\n\n"
                  "urdf: the robot description file. srdf: its semantic description (planning "
                  "groups, collision pairs). package_paths: folders where package:// mesh URIs "
                  "are looked up (ROS_PACKAGE_PATH is appended). joints: positions of joints "
                  "outside the chain, {name: value} in rad or m (e.g. a torso height). acm: an "
                  "allowed-collision matrix file from `reuleaux collision analyse`.\n"
                  "group, base, tip, tool choose the default chain (see chain()): without them, "
                  "the SRDF's only serial group, else the root link to the robot's tool frame.\n"
                  "Raises reuleaux.Error naming the file, item and value on bad input.")
      .def_property_readonly("name", [](const PyRobot& r) { return r.robot->model.name(); })
      .def_property_readonly("links", [](const PyRobot& r) { return link_names(r.robot->model); })
      .def_property_readonly(
          "root_link",
          [](const PyRobot& r) { return r.robot->model.links()[r.robot->model.root_link()].name; })
      .def_property_readonly(
          "groups",
          [](const PyRobot& r) {
            std::vector<std::string> names;
            if (r.robot->srdf) {
              for (const auto& g : r.robot->srdf->groups) {
                names.push_back(g.name);
              }
            }
            return names;
          },
          "the SRDF's planning groups (empty without an SRDF)")
      .def_property_readonly(
          "warnings", [](const PyRobot& r) { return r.robot->warnings; },
          "harmless problems found while loading")
      .def(
          "chain",
          [](const PyRobot& r, const std::optional<std::string>& base,
             const std::optional<std::string>& tip, const py::object& tool, const std::string& ik,
             bool collision, std::optional<std::size_t> max_solutions) {
            pipeline::RobotRequest request = r.request;
            if (base || tip) {
              request.group.clear();
              request.base_link = base.value_or("");
              request.tip_link = tip.value_or("");
            }
            if (!tool.is_none()) {
              request.T_tip_tool = tool_offset(tool);
            }
            return make_chain(request, ik, collision, max_solutions);
          },
          py::arg("base") = py::none(), py::arg("tip") = py::none(), py::kw_only(),
          py::arg("tool") = py::none(), py::arg("ik") = "auto", py::arg("collision") = true,
          py::arg("max_solutions") = py::none(),
          "A chain from link `base` to link `tip` (default: the robot's default chain; a "
          "missing base is the root link, a missing tip the robot's tool frame).\n\n"
          "tool: tool offset after the tip, x y z roll pitch yaw (m, rad, fixed axes X, Y, Z) or "
          "a (4, 4) transform. ik: 'auto' (the closed-form UR or OPW solver when the chain has "
          "that structure, else numeric), 'ur', 'opw', 'shoulder[:N]', 'numeric' or "
          "'ikfast:LIBRARY'. "
          "collision: check self-collision (False: none). max_solutions: the distinct solutions "
          "a numeric search looks for before it stops (default 1, as map building uses).")
      .def(
          "group",
          [](const PyRobot& r, const std::string& name, const py::object& tool,
             const std::string& ik, bool collision, std::optional<std::size_t> max_solutions) {
            pipeline::RobotRequest request = r.request;
            request.group = name;
            request.base_link.clear();
            request.tip_link.clear();
            if (!tool.is_none()) {
              request.T_tip_tool = tool_offset(tool);
            }
            return make_chain(request, ik, collision, max_solutions);
          },
          py::arg("name"), py::kw_only(), py::arg("tool") = py::none(), py::arg("ik") = "auto",
          py::arg("collision") = true, py::arg("max_solutions") = py::none(),
          "The chain of the SRDF planning group `name` (other arguments as chain()).")
      .def("__repr__", [](const PyRobot& r) {
        return "<reuleaux.Robot " + r.robot->model.name() + " from " + r.robot->urdf_path.string() +
               ">";
      });

  py::class_<Scene, std::shared_ptr<Scene>>(
      m, "Scene", "Obstacles the robot must not touch (boxes, cylinders, spheres, meshes).")
      .def_static(
          "load",
          [](const std::filesystem::path& path, const PyRobot* robot) {
            return std::make_shared<Scene>(
                io::load_scene(path, robot != nullptr ? &robot->robot->model : nullptr));
          },
          py::arg("path"), py::arg("robot") = nullptr,
          "Reads a scene file (YAML, docs/input-files.md). With `robot`, objects may be given in "
          "the frame of one of its links. Raises reuleaux.Error naming the file and the object.")
      .def_readonly("source", &Scene::source)
      .def_property_readonly("objects",
                             [](const Scene& s) {
                               std::vector<std::string> names;
                               for (const SceneObject& o : s.objects) {
                                 names.push_back(o.name);
                               }
                               return names;
                             })
      .def("__len__", [](const Scene& s) { return s.objects.size(); });
}

}  // namespace reuleaux::python
