// SPDX-License-Identifier: BSD-3-Clause
#include "viewer/view_content.hpp"

#include "reuleaux/core/error.hpp"
#include "reuleaux/core/union_map.hpp"
#include "reuleaux/io/map_file.hpp"
#include "reuleaux/io/scene_loader.hpp"
#include "reuleaux/io/task_file.hpp"

#include "viewer/collada_images.hpp"
#include "viewer/json_fields.hpp"
#include "viewer/map_encoding.hpp"
#include "viewer/urdf_rewrite.hpp"
#include <nlohmann/json.hpp>

#include <algorithm>
#include <cmath>
#include <limits>
#include <map>
#include <utility>

namespace reuleaux::viewer {

namespace {

using nlohmann::json;
namespace fs = std::filesystem;

constexpr std::size_t kMaxMeshBytes = std::size_t{256} << 20;
constexpr std::size_t kMaxTextBytes = std::size_t{256} << 20;
constexpr std::size_t kMaxImageBytes = std::size_t{64} << 20;

/// Adds a mesh file under `prefix` + index + extension, each distinct file once. With
/// `textures` (the robot's visual meshes), the images a COLLADA mesh names are served too (under
/// `prefix` + "texture/"), and a COLLADA file that is not valid XML is left out with a warning
/// (nothing else on the server reads these meshes); without (the scene's meshes, already read by
/// the scene loader), the images are removed (the viewer draws such meshes in one colour).
class MeshServer {
 public:
  MeshServer(ResourceTable& table, std::string prefix, bool textures)
      : table_(table), prefix_(std::move(prefix)), textures_(textures) {}

  /// The mesh's URL, or nothing when it is left out.
  std::optional<std::string> add(const std::string& path, const std::string& what) {
    const auto known = url_of_path_.find(path);
    if (known != url_of_path_.end()) {
      return known->second;
    }
    const std::string ext = lower_extension(fs::path(path));
    const std::string url = prefix_ + std::to_string(url_of_path_.size()) + ext;
    Resource r{content_type_for(ext), read_file_bytes(path, what, kMaxMeshBytes)};
    if (ext == ".dae") {
      std::vector<std::string> ignored;
      const std::string mesh = what + " '" + fs::path(path).filename().string() + "'";
      try {
        r.body = rewrite_collada_images(
            r.body, path, mesh,
            [this](const fs::path& file, std::string& why) { return add_image(file, why); },
            textures_ ? warnings_ : ignored);
      } catch (const Error& e) {
        if (!textures_) {
          throw;
        }
        warnings_.push_back(std::string(e.what()) + "; the mesh is not drawn");
        return std::nullopt;
      }
    }
    table_[url] = std::move(r);
    url_of_path_.emplace(path, url);
    return url;
  }

  /// What could not be served, a line each.
  [[nodiscard]] const std::vector<std::string>& warnings() const { return warnings_; }

 private:
  std::optional<std::string> add_image(const fs::path& file, std::string& why) {
    if (!textures_) {
      why = "scene obstacles are drawn in one colour";
      return std::nullopt;
    }
    const auto known = url_of_image_.find(file.string());
    if (known != url_of_image_.end()) {
      return known->second;
    }
    if (auto problem = image_file_problem(file, kMaxImageBytes)) {
      why = std::move(*problem);
      return std::nullopt;
    }
    const std::string ext = lower_extension(file);
    const std::string url = prefix_ + "texture/" + std::to_string(url_of_image_.size()) + ext;
    table_[url] = Resource{content_type_for(ext), read_file_bytes(file, "texture", kMaxImageBytes)};
    url_of_image_.emplace(file.string(), url);
    return url;
  }

  ResourceTable& table_;
  std::string prefix_;
  bool textures_;
  std::map<std::string, std::string> url_of_path_;
  std::map<std::string, std::string> url_of_image_;
  std::vector<std::string> warnings_;
};

json robot_json(const ViewRobot& robot, ResourceTable& table) {
  const RobotModel& model = robot.model;
  const KinematicChain chain(model, robot.chain);
  MeshServer meshes(table, "/robot/mesh/", true);
  std::map<std::string, std::string, std::less<>> url_of_uri;
  for (const Link& link : model.links()) {
    for (const auto* parts : {&link.visual, &link.collision}) {
      for (const Geometry& g : *parts) {
        if (g.type == ShapeType::Mesh && !g.mesh_path.empty()) {
          // A mesh left out has no URL: the URDF the browser receives drops its <visual>.
          if (auto url =
                  meshes.add(g.mesh_path, model.source() + ": link '" + link.name + "' mesh")) {
            url_of_uri[g.mesh_uri] = *url;
          }
        }
      }
    }
  }
  const std::string xml = read_file_bytes(robot.urdf_file, "robot", kMaxTextBytes);
  table["/robot/robot.urdf"] =
      Resource{"application/xml", rewrite_urdf_meshes(xml, robot.urdf_file.string(), url_of_uri)};

  json initial = json::object();
  for (const auto& [name, q] : robot.chain.fixed_joint_positions) {
    initial[name] = q;
  }
  return {{"name", model.name()},
          {"urdf", "/robot/robot.urdf"},
          {"file", robot.urdf_file.filename().string()},
          {"root_link", model.links()[model.root_link()].name},
          {"base_link", chain.base_link()},
          {"tip_link", chain.tip_link()},
          {"chain_joints", chain.joint_names()},
          {"T_root_chainbase", pose_json(chain.T_root_base())},
          {"initial_joints", initial},
          {"warnings", meshes.warnings()}};
}

json metadata_json(const MapMetadata& m) {
  return {{"robot_name", m.robot_name}, {"urdf_sha256", m.urdf_sha256},
          {"base_link", m.base_link},   {"tip_link", m.tip_link},
          {"sampling", m.sampling},     {"solver", m.solver},
          {"collision", m.collision},   {"tool_version", m.tool_version},
          {"region", m.region},         {"voxels_sampled", m.voxels_sampled}};
}

template <typename Range, typename IndexOf>
std::pair<double, double> d_range(const Range& items, IndexOf index_of) {
  double lo = std::numeric_limits<double>::infinity();
  double hi = -lo;
  for (const auto& item : items) {
    lo = std::min(lo, index_of(item));
    hi = std::max(hi, index_of(item));
  }
  return items.empty() ? std::pair{0.0, 0.0} : std::pair{lo, hi};
}

/// The union map of an inverse map with the tasks, every occupied voxel kept.
json union_json(const json& irm_entry, const ReachabilityMap& irm, const std::vector<Pose>& tasks,
                const Pose& T_armbase_base, std::size_t id, ResourceTable& table) {
  UnionMapOptions options;
  options.keep_voxels = std::numeric_limits<std::size_t>::max();
  options.T_armbase_base = T_armbase_base;
  const UnionMap map = build_union_map(tasks, irm, options);
  const std::string url = "/api/map/" + std::to_string(id);
  table[url] = Resource{"application/octet-stream", encode_union(map)};
  const auto [lo, hi] = d_range(map.voxels, [](const UnionVoxel& v) { return v.place_base_index; });
  return {{"id", id},
          {"url", url},
          {"file", irm_entry["file"].get<std::string>() + " + tasks"},
          {"kind", "union"},
          {"count", map.voxels.size()},
          {"floats_per_item", kSphereFloats},
          {"resolution_m", map.resolution_m},
          {"d_min", lo},
          {"d_max", hi},
          {"candidates", map.candidate_count},
          {"metadata", irm_entry["metadata"]}};
}

json map_json(const fs::path& file, std::size_t id, ResourceTable& table,
              std::vector<ReachabilityMap>* inverse_maps) {
  const std::string url = "/api/map/" + std::to_string(id);
  json out{{"id", id}, {"url", url}, {"file", file.filename().string()}};
  if (io::is_capability_file(file)) {
    const CapabilityMap map = io::load_capability_map(file);
    const auto [lo, hi] =
        d_range(map.shapes, [](const CapabilityShape& s) { return s.reachability_index; });
    out.update({{"kind", "capability"},
                {"count", map.shapes.size()},
                {"floats_per_item", kCapabilityFloats},
                {"resolution_m", map.resolution_m},
                {"d_min", lo},
                {"d_max", hi},
                {"metadata", metadata_json(map.metadata)}});
    table[url] = Resource{"application/octet-stream", encode_capability(map)};
    return out;
  }
  const ReachabilityMap map = io::load_map(file);
  const auto [lo, hi] =
      d_range(map.spheres, [](const MapSphere& s) { return s.reachability_index(); });
  out.update({{"kind", map.kind == MapKind::Reachability ? "reachability" : "inverse_reachability"},
              {"count", map.spheres.size()},
              {"floats_per_item", kSphereFloats},
              {"resolution_m", map.resolution_m},
              {"d_min", lo},
              {"d_max", hi},
              {"metadata", metadata_json(map.metadata)}});
  table[url] = Resource{"application/octet-stream", encode_spheres(map)};
  if (map.kind == MapKind::InverseReachability && inverse_maps != nullptr) {
    inverse_maps->push_back(map);
  }
  return out;
}

json tasks_json(const io::TaskSet& tasks) {
  json out = json::array();
  for (std::size_t i = 0; i < tasks.T_world_task.size(); ++i) {
    json t = pose_json(tasks.T_world_task[i]);
    t["name"] = i < tasks.names.size() ? tasks.names[i] : "task" + std::to_string(i);
    out.push_back(std::move(t));
  }
  return out;
}

std::string_view shape_name(ShapeType type) {
  switch (type) {
    case ShapeType::Box:
      return "box";
    case ShapeType::Cylinder:
      return "cylinder";
    case ShapeType::Sphere:
      return "sphere";
    case ShapeType::Mesh:
      return "mesh";
  }
  return "box";
}

json scene_json(const fs::path& file, const RobotModel* model, ResourceTable& table) {
  const Scene scene = io::load_scene(file, model);
  MeshServer meshes(table, "/scene/mesh/", false);
  json objects = json::array();
  for (const SceneObject& o : scene.objects) {
    const Geometry& g = o.geometry;
    json obj{{"name", o.name},
             {"type", shape_name(g.type)},
             {"size", vector_json(g.size)},
             {"frame", o.frame},
             {"pose", pose_json(g.T_link_geometry)}};
    if (g.type == ShapeType::Mesh) {
      obj["mesh"] = *meshes.add(g.mesh_path, scene.source + ": object '" + o.name + "' mesh");
      obj["scale"] = vector_json(g.mesh_scale);
    }
    objects.push_back(std::move(obj));
  }
  return {{"source", file.filename().string()}, {"objects", std::move(objects)}};
}

// ---- placement results ----------------------------------------------------------------------

const json& field(const json& obj, const char* key, bool (json::*is_kind)() const noexcept,
                  const std::string& where) {
  return json_field(obj, key, is_kind, where);
}

Pose read_pose(const json& obj, const std::string& where) { return json_pose(obj, where); }

json base_json(const json& in, const Pose& T_root_placed, std::size_t joint_count,
               const std::string& where) {
  const Pose T_world_placed = read_pose(in, where);
  json tasks = json::array();
  const json& in_tasks = field(in, "tasks", &json::is_array, where);
  for (std::size_t i = 0; i < in_tasks.size(); ++i) {
    const std::string at = where + " task " + std::to_string(i);
    const json& t = in_tasks[i];
    if (!t.is_object()) {
      throw Error(at + ": not an object");
    }
    json solution = json::array();
    const json& solutions = field(t, "solutions", &json::is_array, at);
    if (!solutions.empty()) {
      solution = vector_json(json_numbers(solutions.front(), joint_count, at + " solution"));
    }
    tasks.push_back({{"name", t.value("name", "task" + std::to_string(i))},
                     {"reached", field(t, "reached", &json::is_boolean, at)},
                     {"solution_count", t.value("solution_count", 0)},
                     {"quality", t.contains("quality") ? t["quality"] : json()},
                     {"solution", std::move(solution)}});
  }
  return {{"rank", in.value("rank", 0)},
          {"pose", pose_json(T_world_placed)},
          {"root_pose", pose_json(T_world_placed * T_root_placed.inverse())},
          {"score", in.contains("score") ? in["score"] : json()},
          {"reached", in.value("reached", 0)},
          {"task_count", tasks.size()},
          {"tasks", std::move(tasks)}};
}

json placement_json(const ViewInputs& inputs, json& tasks_out) {
  const std::string where = inputs.placement.string();
  json in;
  try {
    in = json::parse(read_file_bytes(inputs.placement, "placement", kMaxTextBytes));
  } catch (const json::exception& e) {
    throw Error(where + ": not valid JSON: " + e.what());
  }
  if (!in.is_object()) {
    throw Error(where + ": not a placement result (expected a JSON object)");
  }
  const std::string method = field(in, "method", &json::is_string, where).get<std::string>();
  std::string place = inputs.place;
  if (place.empty()) {
    place = method == "vertical" ? "root" : "arm";
  }
  if (place != "arm" && place != "root") {
    throw Error("--place '" + place + "': expected arm or root");
  }
  const json& joint_names = field(in, "joint_names", &json::is_array, where);
  Pose T_root_placed = Pose::Identity();
  if (inputs.robot) {
    const KinematicChain chain(inputs.robot->model, inputs.robot->chain);
    for (const json& name : joint_names) {
      if (!name.is_string() || !inputs.robot->model.find_joint(name.get<std::string>())) {
        throw Error(where + ": joint " + name.dump() + " is not a joint of robot '" +
                    inputs.robot->model.name() + "'");
      }
    }
    if (place == "arm") {
      T_root_placed = chain.T_root_base();
    }
  }
  if (tasks_out.empty()) {
    const json& tasks = field(in, "tasks", &json::is_array, where);
    for (std::size_t i = 0; i < tasks.size(); ++i) {
      json t = pose_json(read_pose(tasks[i], where + " task " + std::to_string(i)));
      t["name"] = tasks[i].value("name", "task" + std::to_string(i));
      tasks_out.push_back(std::move(t));
    }
  }
  json out{{"file", inputs.placement.filename().string()},
           {"method", method},
           {"place", place},
           {"joint_names", joint_names}};
  for (const char* list : {"bases", "cover"}) {
    json bases = json::array();
    const json& in_bases = field(in, list, &json::is_array, where);
    for (std::size_t i = 0; i < in_bases.size(); ++i) {
      const std::string at = where + " " + list + "[" + std::to_string(i) + "]";
      if (!in_bases[i].is_object()) {
        throw Error(at + ": not an object");
      }
      bases.push_back(base_json(in_bases[i], T_root_placed, joint_names.size(), at));
    }
    out[list] = std::move(bases);
  }
  out["uncovered_tasks"] = in.value("uncovered_tasks", json::array());
  return out;
}

}  // namespace

ResourceTable build_view_content(const ViewInputs& inputs, ViewLoaded* loaded) {
  ResourceTable table;
  json scene{{"version", 1}, {"base_pose", pose_json(inputs.T_world_root)}};
  scene["robot"] = inputs.robot ? robot_json(*inputs.robot, table) : json();
  json maps = json::array();
  std::vector<ReachabilityMap> inverse_maps;
  std::vector<std::size_t> inverse_ids;
  for (std::size_t i = 0; i < inputs.maps.size(); ++i) {
    const std::size_t before = inverse_maps.size();
    const bool keep = inputs.union_maps || loaded != nullptr;
    maps.push_back(map_json(inputs.maps[i], i, table, keep ? &inverse_maps : nullptr));
    if (inverse_maps.size() > before) {
      inverse_ids.push_back(i);
    }
  }
  const RobotModel* model = inputs.robot ? &inputs.robot->model : nullptr;
  json tasks = json::array();
  if (!inputs.tasks.empty()) {
    const io::TaskFrames frames = model ? io::robot_frames(*model) : io::world_frames();
    tasks = tasks_json(io::load_task_file(inputs.tasks, frames));
  }
  scene["placement"] = inputs.placement.empty() ? json() : placement_json(inputs, tasks);
  if (inputs.union_maps && !tasks.empty() && !inverse_maps.empty()) {
    std::vector<Pose> T_world_tasks;
    for (const json& t : tasks) {
      T_world_tasks.push_back(read_pose(t, "task '" + t["name"].get<std::string>() + "'"));
    }
    const json& placement = scene["placement"];
    Pose T_armbase_base = Pose::Identity();
    if (inputs.robot && placement.is_object() && placement["place"] == "root") {
      T_armbase_base =
          KinematicChain(inputs.robot->model, inputs.robot->chain).T_root_base().inverse();
    }
    for (std::size_t k = 0; k < inverse_maps.size(); ++k) {
      maps.push_back(union_json(maps[inverse_ids[k]], inverse_maps[k], T_world_tasks,
                                T_armbase_base, maps.size(), table));
    }
  }
  scene["maps"] = std::move(maps);
  scene["tasks"] = std::move(tasks);
  scene["scene"] = inputs.scene.empty() ? json() : scene_json(inputs.scene, model, table);
  scene["live"] = json();
  table["/api/scene"] = Resource{"application/json", scene.dump()};
  if (loaded != nullptr) {
    loaded->inverse_maps = std::move(inverse_maps);
    const json& placement = scene["placement"];
    loaded->place = placement.is_object() ? placement["place"].get<std::string>()
                                          : (inputs.place.empty() ? "arm" : inputs.place);
    if (scene["robot"].is_object()) {
      loaded->warnings = scene["robot"]["warnings"].get<std::vector<std::string>>();
    }
  }
  return table;
}

void add_live_description(ResourceTable& table, const std::string& live_json) {
  json scene = json::parse(table.at("/api/scene").body);
  scene["live"] = json::parse(live_json);
  table["/api/scene"].body = scene.dump();
}

}  // namespace reuleaux::viewer
