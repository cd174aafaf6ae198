// SPDX-License-Identifier: BSD-3-Clause
// Reachability maps: building (GIL released, Ctrl-C cancels), files, derived maps, queries,
// accuracy, and the map's data as numpy arrays.

#include "reuleaux/core/capability_map.hpp"
#include "reuleaux/core/error.hpp"
#include "reuleaux/core/inverse_reachability.hpp"
#include "reuleaux/io/map_file.hpp"
#include "reuleaux/pipeline/map_analysis.hpp"
#include "reuleaux/pipeline/map_build.hpp"
#include "reuleaux/pipeline/map_query.hpp"

#include "bindings.hpp"
#include <pybind11/stl.h>
#include <pybind11/stl/filesystem.h>

#include <atomic>
#include <cstdint>
#include <optional>

namespace reuleaux::python {
namespace {

struct PyCapabilityMap {
  std::shared_ptr<const CapabilityMap> map;
};

/// Byte offset of a member within its struct, measured on an instance.
template <typename S, typename M>
py::ssize_t offset_of(M S::*member) {
  const S s{};
  return reinterpret_cast<const char*>(&(s.*member)) - reinterpret_cast<const char*>(&s);
}

/// A read-only (count, columns...) view of member `member` of each element of `items`, or an
/// empty array when there is none. `Scalar` is the member's element type.
template <typename Scalar, typename S, typename M>
py::array member_view(const std::vector<S>& items, M S::*member, std::vector<py::ssize_t> columns,
                      const py::handle& owner) {
  std::vector<py::ssize_t> shape{static_cast<py::ssize_t>(items.size())};
  shape.insert(shape.end(), columns.begin(), columns.end());
  if (items.empty()) {
    return py::array(py::dtype::of<Scalar>(), shape);
  }
  std::vector<py::ssize_t> strides{static_cast<py::ssize_t>(sizeof(S))};
  for (std::size_t i = 0; i < columns.size(); ++i) {
    strides.push_back(static_cast<py::ssize_t>(sizeof(Scalar)));
  }
  const auto* base = reinterpret_cast<const char*>(items.data()) + offset_of(member);
  return read_only_view(reinterpret_cast<const Scalar*>(base), shape, strides, owner);
}

/// A read-only (cols, rows) view of a column-major matrix: row r of the view is column r.
py::object columns_view(const Eigen::MatrixXd& m, const py::handle& owner) {
  if (m.size() == 0) {
    return py::none();
  }
  const auto d = static_cast<py::ssize_t>(sizeof(double));
  return read_only_view(m.data(), {m.cols(), m.rows()}, {m.rows() * d, d}, owner);
}

py::dict counts_dict(const ConfusionCounts& c) {
  py::dict d;
  d["true_positive"] = c.true_positive;
  d["false_positive"] = c.false_positive;
  d["true_negative"] = c.true_negative;
  d["false_negative"] = c.false_negative;
  d["accuracy"] = c.accuracy();
  d["precision"] = c.precision();
  d["recall"] = c.recall();
  d["false_positive_rate"] = c.false_positive_rate();
  const auto pair = [](const Interval& i) { return py::make_tuple(i.lower, i.upper); };
  d["accuracy_ci95"] = pair(c.accuracy_interval());
  d["precision_ci95"] = pair(c.precision_interval());
  d["recall_ci95"] = pair(c.recall_interval());
  d["false_positive_rate_ci95"] = pair(c.false_positive_rate_interval());
  return d;
}

py::dict metadata_dict(const MapMetadata& m) {
  py::dict d;
  d["robot_name"] = m.robot_name;
  d["urdf_sha256"] = m.urdf_sha256;
  d["base_link"] = m.base_link;
  d["tip_link"] = m.tip_link;
  d["tool"] = pose_array(m.T_tip_tool);
  d["joint_names"] = m.joint_names;
  d["sampling"] = m.sampling;
  d["solver"] = m.solver;
  d["collision"] = m.collision;
  d["tool_version"] = m.tool_version;
  d["region"] = m.region;
  d["voxels_sampled"] = m.voxels_sampled;
  py::list evaluations;
  for (const MapEvaluationRecord& r : m.evaluations) {
    py::dict e = counts_dict(r.counts);
    e["pose_set"] = r.pose_set;
    e["poses"] = r.counts.total();
    e["seed"] = r.seed;
    e["exact"] = r.exact;
    evaluations.append(e);
  }
  d["evaluations"] = evaluations;
  return d;
}

/// The chain's arm, or one like it with the collision model that map building needs (the
/// robot-body voxel filter) and the requested self-collision setting.
std::shared_ptr<const pipeline::Arm> build_arm(const PyChain& c, const py::object& collision) {
  pipeline::ArmOptions options = c.arm->options();
  if (!collision.is_none()) {
    options.self_collision = collision.cast<bool>();
  }
  const bool same_collision = options.self_collision == (c.arm->self_collision() != nullptr);
  if (same_collision && (c.arm->collision_model() != nullptr || options.body_filter_model)) {
    return c.arm;
  }
  options.body_filter_model = true;  // the robot-body voxel filter needs it...
  options.convex_pieces = false;     // ...but not the checkers' convex pieces
  py::gil_scoped_release release;
  return std::make_shared<const pipeline::Arm>(c.arm->robot_ptr(), options);
}

/// The request of build_map and estimate_map (the layout and work options they share).
pipeline::MapBuildRequest map_request(double resolution, double radius, bool ball,
                                      const std::string& lattice, const std::string& samples,
                                      std::size_t threads, bool all_solutions, std::size_t chunk,
                                      double max_memory_gib) {
  if (lattice != "centred" && lattice != "reuleaux") {
    throw ArrayError("lattice: expected 'centred' or 'reuleaux', got '" + lattice + "'");
  }
  if (!(max_memory_gib > 0.0)) {
    throw ArrayError("max_memory_gib must be > 0, got " + std::to_string(max_memory_gib));
  }
  pipeline::MapBuildRequest request;
  request.resolution_m = resolution;
  request.radius_m = radius;
  request.shape = ball ? RegionShape::Ball : RegionShape::Cube;
  request.reuleaux_lattice = lattice == "reuleaux";
  request.sampling = samples;
  request.chunk_voxels = chunk;
  request.max_memory_bytes =
      static_cast<std::uint64_t>(max_memory_gib * static_cast<double>(std::uint64_t{1} << 30U));
  request.threads = threads;
  request.store_all_solutions = all_solutions;
  return request;
}

py::dict estimate_map(const PyChain& chain, double resolution, double radius, bool ball,
                      const std::string& lattice, const std::string& samples,
                      const py::object& collision, std::size_t threads, bool all_solutions,
                      std::size_t chunk, double max_memory_gib) {
  const pipeline::MapBuildRequest request = map_request(
      resolution, radius, ball, lattice, samples, threads, all_solutions, chunk, max_memory_gib);
  const auto arm = build_arm(chain, collision);
  pipeline::MapBuildPlanSummary s;
  {
    const py::gil_scoped_release release;
    s = pipeline::estimate_map_build(*arm, request);
  }
  py::dict d;
  d["voxels"] = s.voxels;
  d["excluded_voxels"] = s.excluded_voxels;
  d["poses_per_voxel"] = s.poses_per_voxel;
  d["poses"] = s.poses;
  d["seconds"] = s.estimated_seconds;
  d["timed_poses"] = s.timed_poses;
  d["threads"] = s.processes.threads.empty() ? std::size_t{0} : s.processes.threads.front();
  d["memory_bytes"] = s.estimated_bytes;
  d["region"] = s.region;
  d["radius_m"] = s.radius_m;
  d["reach_m"] = s.reach_m > 0.0 ? py::object(py::float_(s.reach_m)) : py::object(py::none());
  return d;
}

PyMap build_map(const PyChain& chain, double resolution, double radius, bool ball,
                const std::string& lattice, const std::string& samples, const py::object& collision,
                std::size_t threads, bool all_solutions,
                const std::optional<std::filesystem::path>& output, bool resume, std::size_t chunk,
                double max_memory_gib, std::size_t evaluate, const py::object& progress) {
  pipeline::MapBuildRequest request = map_request(resolution, radius, ball, lattice, samples,
                                                  threads, all_solutions, chunk, max_memory_gib);
  request.output = output.value_or(std::filesystem::path{});
  request.resume = resume;
  request.evaluate_poses = evaluate;
  const auto arm = build_arm(chain, collision);

  // Progress and Ctrl-C: the build calls on_progress from this thread, which then takes the
  // GIL back to run Python's signal handlers and the callback; an exception from either stops
  // the build through the cancel flag and is raised once the build has returned.
  std::atomic<bool> cancel{false};
  std::optional<py::error_already_set> failure;
  pipeline::MapBuildHooks hooks;
  hooks.cancel = &cancel;
  hooks.on_progress = [&](const BuildProgress& p) {
    const py::gil_scoped_acquire gil;
    if (failure) {
      return;
    }
    try {
      if (PyErr_CheckSignals() != 0) {
        throw py::error_already_set();
      }
      if (!progress.is_none()) {
        progress(p);
      }
    } catch (py::error_already_set& e) {
      failure.emplace(std::move(e));
      cancel = true;
    }
  };
  pipeline::MapBuildResult result;
  {
    const py::gil_scoped_release release;
    result = pipeline::build_reachability_map(*arm, request, hooks);
  }
  if (failure) {
    throw *failure;
  }
  if (result.status == BuildStatus::Cancelled) {
    // Cancelled without a Python exception: a signal arrived after the last progress call.
    PyErr_SetNone(PyExc_KeyboardInterrupt);
    throw py::error_already_set();
  }
  return PyMap{std::make_shared<const ReachabilityMap>(std::move(*result.map))};
}

py::dict query(const PyMap& m, const py::object& poses) {
  const PoseBatch batch = pose_batch(poses, "T");
  const std::size_t n = batch.poses.size();
  py::array_t<bool> reachable(static_cast<py::ssize_t>(n));
  py::array_t<std::int64_t> sphere(static_cast<py::ssize_t>(n));
  py::array_t<std::int64_t> sample(static_cast<py::ssize_t>(n));
  py::array_t<std::int64_t> pose(static_cast<py::ssize_t>(n));
  py::array_t<double> d(static_cast<py::ssize_t>(n));
  py::array_t<double> distance(static_cast<py::ssize_t>(n));
  py::array_t<double> angle(static_cast<py::ssize_t>(n));
  {
    py::gil_scoped_release release;
    const pipeline::MapQuery q(m.map);
    for (std::size_t i = 0; i < n; ++i) {
      const MapEstimate e = q.estimate(batch.poses[i]);
      reachable.mutable_data()[i] = e.predicted_reachable;
      sphere.mutable_data()[i] = e.sphere ? static_cast<std::int64_t>(*e.sphere) : -1;
      sample.mutable_data()[i] =
          e.nearest_sample ? static_cast<std::int64_t>(*e.nearest_sample) : -1;
      pose.mutable_data()[i] = e.nearest_pose ? static_cast<std::int64_t>(*e.nearest_pose) : -1;
      d.mutable_data()[i] = e.reachability_index;
      distance.mutable_data()[i] = e.nearest_distance_m;
      angle.mutable_data()[i] = e.nearest_angle_rad;
    }
  }
  py::dict out;
  const auto put = [&](const char* key, const py::array& a) {
    if (batch.single) {
      out[key] = a.attr("__getitem__")(0);
    } else {
      out[key] = a;
    }
  };
  put("reachable", reachable);
  put("sphere", sphere);
  put("d", d);
  put("nearest_sample", sample);
  put("nearest_pose", pose);
  put("distance_m", distance);
  put("angle_rad", angle);
  return out;
}

py::dict evaluate(const PyMap& m, const PyChain& chain, std::size_t samples, std::size_t fk_samples,
                  std::uint64_t seed, std::size_t threads) {
  MapEvaluationOptions options = pipeline::evaluation_options(samples, seed, threads);
  options.fk_samples = fk_samples;
  EvaluationResult r;
  {
    py::gil_scoped_release release;
    r = pipeline::evaluate_accuracy(*chain.arm, *m.map, options);
  }
  py::dict out;
  out["uniform"] = counts_dict(r.uniform);
  out["forward_kinematics"] = counts_dict(r.forward_kinematics);
  out["fk_drawn"] = r.fk_drawn;
  out["box_min"] = py::make_tuple(r.box_min.x(), r.box_min.y(), r.box_min.z());
  out["box_max"] = py::make_tuple(r.box_max.x(), r.box_max.y(), r.box_max.z());
  return out;
}

const PyMap& map_of(const py::object& self) { return self.cast<const PyMap&>(); }

}  // namespace

void register_maps(py::module_& m) {
  py::class_<BuildProgress>(m, "BuildProgress", "Where a map build is (passed to progress).")
      .def_readonly("chunks_done", &BuildProgress::chunks_done)
      .def_readonly("chunks_total", &BuildProgress::chunks_total)
      .def_readonly("voxels_done", &BuildProgress::voxels_done)
      .def_readonly("voxels_total", &BuildProgress::voxels_total)
      .def_readonly("poses_done", &BuildProgress::poses_done, "poses of the chunks done")
      .def_readonly("poses_total", &BuildProgress::poses_total, "poses of the whole build")
      .def_readonly("poses", &BuildProgress::poses_this_run, "poses evaluated in this run")
      .def_readonly("elapsed_s", &BuildProgress::elapsed_s, "seconds since the build started")
      .def("__repr__", [](const BuildProgress& p) {
        return "<reuleaux.BuildProgress " + std::to_string(p.voxels_done) + " of " +
               std::to_string(p.voxels_total) + " voxels>";
      });

  py::class_<PyCapabilityMap>(m, "CapabilityMap",
                              "Per voxel of a reachability map, the cone (axis, half-angle) or "
                              "sphere of directions from which its centre is reachable.")
      .def_static(
          "load",
          [](const std::filesystem::path& path) {
            py::gil_scoped_release release;
            return PyCapabilityMap{
                std::make_shared<const CapabilityMap>(io::load_capability_map(path))};
          },
          py::arg("path"), "Reads a capability map (this project's files or the original tool's).")
      .def(
          "save",
          [](const PyCapabilityMap& c, const std::filesystem::path& path) {
            py::gil_scoped_release release;
            io::save_capability_map(*c.map, path);
          },
          py::arg("path"), "Writes the map (HDF5, atomically).")
      .def_property_readonly("resolution",
                             [](const PyCapabilityMap& c) { return c.map->resolution_m; })
      .def_property_readonly(
          "centres",
          [](const py::object& self) {
            const auto& c = self.cast<const PyCapabilityMap&>();
            return member_view<double>(c.map->shapes, &CapabilityShape::centre, {3}, self);
          },
          "(S, 3): voxel centres (m, the chain's base frame)")
      .def_property_readonly(
          "axes",
          [](const py::object& self) {
            const auto& c = self.cast<const PyCapabilityMap&>();
            return member_view<double>(c.map->shapes, &CapabilityShape::axis, {3}, self);
          },
          "(S, 3): unit cone axes (approach directions); +z for spheres")
      .def_property_readonly(
          "half_angles",
          [](const py::object& self) {
            const auto& c = self.cast<const PyCapabilityMap&>();
            return member_view<double>(c.map->shapes, &CapabilityShape::half_angle_rad, {}, self);
          },
          "(S,): cone opening half-angles (rad); pi for spheres")
      .def_property_readonly(
          "d",
          [](const py::object& self) {
            const auto& c = self.cast<const PyCapabilityMap&>();
            return member_view<double>(c.map->shapes, &CapabilityShape::reachability_index, {},
                                       self);
          },
          "(S,): reachability index D of each voxel (percent)")
      .def_property_readonly(
          "is_cone",
          [](const PyCapabilityMap& c) {
            py::array_t<bool> out(static_cast<py::ssize_t>(c.map->shapes.size()));
            for (std::size_t i = 0; i < c.map->shapes.size(); ++i) {
              out.mutable_data()[i] = c.map->shapes[i].type == CapabilityType::Cone;
            }
            return out;
          },
          "(S,) bool: True for a cone, False for a sphere");

  py::class_<PyMap>(m, "Map",
                    "A reachability map (tool poses in the chain's base frame) or an inverse "
                    "reachability map (the chain's base in the tool frame): spheres of radius = "
                    "resolution on a voxel lattice, each with its reachable poses. Immutable; the "
                    "array properties are read-only views of the map's memory where its layout "
                    "allows (centres, positions, orientations, joint_solutions, ...).")
      .def_static(
          "load",
          [](const std::filesystem::path& path) {
            py::gil_scoped_release release;
            return PyMap{std::make_shared<const ReachabilityMap>(io::load_map(path))};
          },
          py::arg("path"),
          "Reads a map file: this project's (all data) or the original Reuleaux tool's "
          "(/Spheres and /Poses only). Raises reuleaux.Error naming the file when it is missing, "
          "not HDF5 or not a map.")
      .def(
          "save",
          [](const PyMap& p, const std::filesystem::path& path) {
            py::gil_scoped_release release;
            io::save_map(*p.map, path);
          },
          py::arg("path"),
          "Writes the map (HDF5, the original tool's layout plus this project's data), "
          "atomically: the file only appears when complete.")
      .def(
          "inverse",
          [](const PyMap& p) {
            py::gil_scoped_release release;
            return PyMap{std::make_shared<const ReachabilityMap>(invert_map(*p.map))};
          },
          "The inverse reachability map (every pose inverted: the chain's base in the tool "
          "frame), binned at the same resolution. Inverting an inverse map gives a forward map.")
      .def(
          "capability",
          [](const PyMap& p, double sphere_fraction) {
            CapabilityOptions options;
            options.sphere_fraction = sphere_fraction;
            py::gil_scoped_release release;
            return PyCapabilityMap{std::make_shared<const CapabilityMap>(
                pipeline::capability_of(*p.map, options, "the map"))};
          },
          py::arg("sphere_fraction") = 0.9,
          "The capability map: a cone or, when at least sphere_fraction of the directions are "
          "reachable, a sphere per voxel.")
      .def("evaluate", &evaluate, py::arg("chain"), py::kw_only(), py::arg("samples") = 100000,
           py::arg("fk_samples") = 100000, py::arg("seed") = 1, py::arg("threads") = 0,
           "The map's answers compared with exact IK (the chain's solver and self-collision "
           "check) on random poses: 'uniform' (positions uniform in the map's box, uniform "
           "orientations) and 'forward_kinematics' (tool poses of random configurations). Each "
           "gives the confusion counts (positive = reachable), rates and Wilson 95 % intervals. "
           "Deterministic for a seed, whatever the thread count.")
      .def("query", &query, py::arg("T"),
           "What the map says about tool poses, by its nearest sample.\n\n"
           "T: (4, 4) or (N, 4, 4) poses T_base_tool in the map's frame (m).\nReturns a dict of "
           "(N,) arrays (scalars for one pose): 'reachable' (bool prediction), 'sphere' (index "
           "of the nearest sample's sphere, -1 for none), 'd' (its reachability index, percent), "
           "'nearest_sample', 'nearest_pose' (index into positions, -1 for none), 'distance_m' "
           "and 'angle_rad' (to the nearest sample).")
      .def_property_readonly("kind",
                             [](const PyMap& p) {
                               return p.map->kind == MapKind::Reachability ? "reachability"
                                                                           : "inverse_reachability";
                             })
      .def_property_readonly(
          "resolution", [](const PyMap& p) { return p.map->resolution_m; },
          "voxel edge = sphere radius (m)")
      .def_property_readonly(
          "metadata", [](const PyMap& p) { return metadata_dict(p.map->metadata); },
          "what produced the map: robot, chain, sampling, solver, collision")
      .def_property_readonly(
          "centres",
          [](const py::object& self) {
            return member_view<double>(map_of(self).map->spheres, &MapSphere::centre, {3}, self);
          },
          "(S, 3) float64: sphere centres (m, the map's frame); a view")
      .def_property_readonly(
          "sampled",
          [](const py::object& self) {
            return member_view<std::uint32_t>(map_of(self).map->spheres, &MapSphere::sampled, {},
                                              self);
          },
          "(S,) uint32: N, poses sampled per sphere; a view")
      .def_property_readonly(
          "reachable",
          [](const py::object& self) {
            return member_view<std::uint32_t>(map_of(self).map->spheres, &MapSphere::reachable, {},
                                              self);
          },
          "(S,) uint32: R, poses found reachable per sphere; a view")
      .def_property_readonly(
          "first_pose",
          [](const py::object& self) {
            return member_view<std::uint64_t>(map_of(self).map->spheres, &MapSphere::first_pose, {},
                                              self);
          },
          "(S,) uint64: sphere s holds poses first_pose[s] to first_pose[s] + pose_count[s]")
      .def_property_readonly(
          "pose_count",
          [](const py::object& self) {
            return member_view<std::uint32_t>(map_of(self).map->spheres, &MapSphere::pose_count, {},
                                              self);
          },
          "(S,) uint32: poses stored per sphere; a view")
      .def_property_readonly(
          "d",
          [](const PyMap& p) {
            py::array_t<double> out(static_cast<py::ssize_t>(p.map->spheres.size()));
            for (std::size_t i = 0; i < p.map->spheres.size(); ++i) {
              out.mutable_data()[i] = p.map->spheres[i].reachability_index();
            }
            return out;
          },
          "(S,) float64: reachability index D = 100 R / N of each sphere (percent)")
      .def_property_readonly(
          "positions",
          [](const py::object& self) {
            return member_view<double>(map_of(self).map->poses, &MapPose::position, {3}, self);
          },
          "(P, 3) float64: reachable pose positions (m); a view")
      .def_property_readonly(
          "orientations",
          [](const py::object& self) {
            return member_view<double>(map_of(self).map->poses, &MapPose::orientation, {4}, self);
          },
          "(P, 4) float64: reachable pose orientations, unit quaternions x y z w; a view")
      .def_property_readonly(
          "pose_sphere",
          [](const py::object& self) {
            return member_view<std::uint32_t>(map_of(self).map->poses, &MapPose::sphere, {}, self);
          },
          "(P,) uint32: the sphere of each pose; a view")
      .def_property_readonly(
          "pose_sample",
          [](const py::object& self) {
            return member_view<std::uint32_t>(map_of(self).map->poses, &MapPose::sample, {}, self);
          },
          "(P,) uint32: the index of each pose among its sphere's samples; a view")
      .def_property_readonly(
          "solution_count",
          [](const py::object& self) {
            return member_view<std::uint16_t>(map_of(self).map->poses, &MapPose::solution_count, {},
                                              self);
          },
          "(P,) uint16: valid IK solutions of each pose; a view")
      .def_property_readonly(
          "manipulability",
          [](const py::object& self) {
            return member_view<float>(map_of(self).map->poses, &MapPose::manipulability, {}, self);
          },
          "(P,) float32: manipulability of each pose's stored solution; a view")
      .def_property_readonly(
          "joint_solutions",
          [](const py::object& self) {
            return columns_view(map_of(self).map->joint_solutions, self);
          },
          "(P, dof) float64: the valid solution of highest manipulability of each pose (rad or "
          "m), or None when the file has none; a view")
      .def_property_readonly(
          "all_solutions",
          [](const py::object& self) {
            return columns_view(map_of(self).map->all_solutions, self);
          },
          "(M, dof) float64: every valid solution of every pose (build_map(all_solutions=True)), "
          "or None; pose p's are rows all_solution_first[p] to all_solution_first[p + 1]")
      .def_property_readonly("all_solution_first",
                             [](const PyMap& p) {
                               const auto& f = p.map->all_solution_first;
                               py::array_t<std::uint64_t> out(static_cast<py::ssize_t>(f.size()));
                               std::copy(f.begin(), f.end(), out.mutable_data());
                               return out;
                             })
      .def(
          "poses",
          [](const PyMap& p) {
            const auto& poses = p.map->poses;
            py::array_t<double> out({poses.size(), std::size_t{4}, std::size_t{4}});
            for (std::size_t i = 0; i < poses.size(); ++i) {
              Eigen::Map<Eigen::Matrix<double, 4, 4, Eigen::RowMajor>>(
                  out.mutable_data() + 16 * i) = poses[i].pose().matrix();
            }
            return out;
          },
          "(P, 4, 4) float64: the reachable poses as homogeneous transforms (a copy)")
      .def("__repr__", [](const PyMap& p) {
        return std::string("<reuleaux.Map ") +
               (p.map->kind == MapKind::Reachability ? "reachability" : "inverse reachability") +
               ", resolution " + std::to_string(p.map->resolution_m) + " m, " +
               std::to_string(p.map->spheres.size()) + " spheres, " +
               std::to_string(p.map->poses.size()) + " poses>";
      });

  m.def("build_map", &build_map, py::arg("chain"), py::kw_only(), py::arg("resolution") = 0.08,
        py::arg("radius") = 0.0, py::arg("ball") = false, py::arg("lattice") = "centred",
        py::arg("samples") = "reuleaux50", py::arg("collision") = py::none(),
        py::arg("threads") = 0, py::arg("all_solutions") = false, py::arg("output") = py::none(),
        py::arg("resume") = false, py::arg("chunk") = 32, py::arg("max_memory_gib") = 8.0,
        py::arg("evaluate") = 0, py::arg("progress") = py::none(),
        "Builds the reachability map of a chain, as `reuleaux map create` does, without holding "
        "the GIL.\n\n"
        "resolution: voxel edge = sphere radius (m). radius: half-width of the cube (or radius "
        "of the ball) around the chain's base (m); 0: the tool's reach (sampled, with a safety "
        "margin) plus one voxel. lattice: "
        "'centred' (centres at multiples of the resolution) or 'reuleaux' (the original tool's). "
        "samples: 'reuleaux50' or 'fibonacci:N[,rotations=K]'. collision: check self-collision "
        "(None: as the chain). threads: 0 for all cores; the map is the same for any count. "
        "output: also write the map there (HDF5); an interrupted build then leaves a checkpoint "
        "that resume=True continues. evaluate: N > 0 evaluates the new map against exact IK on "
        "N uniform and N fk poses and records it in metadata['evaluations'] (and the file). "
        "progress: called with a BuildProgress now and then.\n"
        "Ctrl-C (or an exception raised by progress) stops the build and raises "
        "KeyboardInterrupt (or that exception); no output file is written then.");
  m.def("estimate_map", &estimate_map, py::arg("chain"), py::kw_only(),
        py::arg("resolution") = 0.08, py::arg("radius") = 0.0, py::arg("ball") = false,
        py::arg("lattice") = "centred", py::arg("samples") = "reuleaux50",
        py::arg("collision") = py::none(), py::arg("threads") = 0, py::arg("all_solutions") = false,
        py::arg("chunk") = 32, py::arg("max_memory_gib") = 8.0,
        "What build_map with these options would do, said without building (as the `work:` "
        "line of `reuleaux map create`): a dict of voxels, poses_per_voxel, poses (voxels x "
        "poses_per_voxel), seconds (from a timed sample of timed_poses poses spread over the "
        "plan, on `threads` threads), memory_bytes (an upper bound), region, radius_m and "
        "reach_m (the tool's reach the radius came from, None when radius was given). Raises "
        "as build_map does on invalid options.");
}

}  // namespace reuleaux::python
