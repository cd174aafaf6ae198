// SPDX-License-Identifier: BSD-3-Clause
#include "reuleaux/io/scene_loader.hpp"

#include "reuleaux/core/error.hpp"
#include "reuleaux/io/mesh_loader.hpp"
#include "reuleaux/io/urdf_loader.hpp"

#include "number_text.hpp"
#include "yaml_message.hpp"
#include <yaml-cpp/yaml.h>

#include <cmath>
#include <fstream>
#include <sstream>

namespace reuleaux::io {
namespace {

namespace fs = std::filesystem;

constexpr double kMaxSceneValue = 1e6;

/// Reads the fields of one scene entry, each error naming the file and the object.
class EntryReader {
 public:
  EntryReader(const YAML::Node& node, std::string where) : node_(node), where_(std::move(where)) {}

  [[noreturn]] void fail(const std::string& what) const { throw Error(where_ + ": " + what); }

  [[nodiscard]] bool has(const char* key) const { return node_[key].IsDefined(); }

  [[nodiscard]] std::string text(const char* key) const {
    const YAML::Node v = node_[key];
    if (!v.IsDefined()) {
      fail(std::string("missing '") + key + "'");
    }
    if (!v.IsScalar()) {
      fail(std::string("'") + key + "' must be a string");
    }
    return v.as<std::string>();
  }

  [[nodiscard]] double number(const YAML::Node& v, const std::string& key) const {
    const std::string text = v.IsScalar() ? v.Scalar() : "?";
    const std::optional<double> x = parse_double(text);
    if (!x) {
      fail("'" + key + "' must be a number, got '" + text + "'");
    }
    // Scenes are metres around a robot: beyond 1000 km the collision library loses all precision.
    if (!(std::abs(*x) <= kMaxSceneValue)) {
      fail("'" + key + "' must be finite and within +-" + number_text(kMaxSceneValue) + ", got " +
           number_text(*x));
    }
    return *x;
  }

  [[nodiscard]] double number(const char* key) const {
    const YAML::Node v = node_[key];
    if (!v.IsDefined()) {
      fail(std::string("missing '") + key + "'");
    }
    return number(v, key);
  }

  [[nodiscard]] std::vector<double> numbers(const YAML::Node& v, const std::string& key,
                                            std::size_t count) const {
    if (!v.IsSequence() || v.size() != count) {
      fail("'" + key + "' must be a list of " + std::to_string(count) + " numbers");
    }
    std::vector<double> out;
    for (const YAML::Node& x : v) {
      out.push_back(number(x, key));
    }
    return out;
  }

  [[nodiscard]] double positive(const char* key) const {
    const double v = number(key);
    if (!(v > 0.0)) {
      fail(std::string("'") + key + "' must be > 0, got " + number_text(v));
    }
    return v;
  }

  [[nodiscard]] Pose pose() const {
    Pose T = Pose::Identity();
    const YAML::Node p = node_["pose"];
    if (!p.IsDefined()) {
      return T;
    }
    if (!p.IsMap()) {
      fail("'pose' must be a map with 'position' and 'orientation' or 'rpy'");
    }
    if (p["position"].IsDefined()) {
      const auto xyz = numbers(p["position"], "pose.position", 3);
      T.translation() = Vector3(xyz[0], xyz[1], xyz[2]);
    }
    if (p["orientation"].IsDefined() && p["rpy"].IsDefined()) {
      fail("'pose' has both 'orientation' and 'rpy'");
    }
    if (p["orientation"].IsDefined()) {
      const auto q = numbers(p["orientation"], "pose.orientation", 4);
      const Eigen::Quaterniond quat(q[3], q[0], q[1], q[2]);
      if (!(quat.norm() > 1e-9)) {
        fail("'pose.orientation' is not a rotation (zero quaternion)");
      }
      T.linear() = quat.normalized().toRotationMatrix();
    } else if (p["rpy"].IsDefined()) {
      const auto r = numbers(p["rpy"], "pose.rpy", 3);
      // Fixed-axis roll, pitch, yaw as in URDF: R = Rz(yaw) Ry(pitch) Rx(roll).
      T.linear() =
          (Eigen::AngleAxisd(r[2], Vector3::UnitZ()) * Eigen::AngleAxisd(r[1], Vector3::UnitY()) *
           Eigen::AngleAxisd(r[0], Vector3::UnitX()))
              .toRotationMatrix();
    }
    return T;
  }

  [[nodiscard]] Vector3 scale() const {
    const YAML::Node s = node_["scale"];
    if (!s.IsDefined()) {
      return Vector3::Ones();
    }
    Vector3 out;
    if (s.IsScalar()) {
      out = Vector3::Constant(number(s, "scale"));
    } else {
      const auto v = numbers(s, "scale", 3);
      out = Vector3(v[0], v[1], v[2]);
    }
    if (!(out.minCoeff() > 0.0)) {
      fail("'scale' must be > 0, got " + std::to_string(out.minCoeff()));
    }
    return out;
  }

  [[nodiscard]] const std::string& where() const noexcept { return where_; }

 private:
  const YAML::Node& node_;
  std::string where_;
};

fs::path resolve(const fs::path& base_dir, const std::string& name) {
  const fs::path p(name);
  return p.is_absolute() ? p : base_dir / p;
}

void add_urdf_objects(const fs::path& file, const std::string& prefix, const Pose& T_frame_root,
                      const std::string& frame, MeshCache& cache, Scene& scene) {
  const RobotModel urdf = load_urdf(file).model;
  const std::vector<Pose> T_root_link = urdf.link_poses(urdf.default_positions());
  for (std::size_t l = 0; l < urdf.links().size(); ++l) {
    const Link& link = urdf.links()[l];
    for (std::size_t k = 0; k < link.collision.size(); ++k) {
      SceneObject object;
      object.name = prefix + link.name;
      if (link.collision.size() > 1) {
        object.name += '#';
        object.name += std::to_string(k);
      }
      object.geometry = link.collision[k];
      object.geometry.T_link_geometry =
          T_frame_root * T_root_link[l] * link.collision[k].T_link_geometry;
      object.frame = frame;
      if (object.geometry.type == ShapeType::Mesh) {
        object.mesh = cache.load(object.geometry.mesh_path, object.geometry.mesh_scale,
                                 file.string() + ": link '" + link.name + "' collision");
      }
      scene.objects.push_back(std::move(object));
    }
  }
}

}  // namespace

namespace {

Scene read_scene(const YAML::Node& root, const std::string& source, const fs::path& base_dir,
                 const RobotModel* model) {
  Scene scene;
  scene.source = source;
  if (root.IsNull()) {
    return scene;
  }
  const YAML::Node objects = root.IsMap() ? root["objects"] : YAML::Node();
  if (!objects.IsDefined() || !objects.IsSequence()) {
    throw Error(source + ": a scene file needs a list 'objects'");
  }
  MeshCache cache;
  std::size_t index = 0;
  for (const YAML::Node& node : objects) {
    ++index;
    if (!node.IsMap()) {
      throw Error(source + ": object " + std::to_string(index) + " is not a map");
    }
    const std::string name = node["name"].IsDefined() && node["name"].IsScalar()
                                 ? node["name"].Scalar()
                                 : std::to_string(index);
    const EntryReader r(node, source + ": object '" + name + "'");
    SceneObject object;
    object.name = name;
    object.frame = r.has("frame") ? r.text("frame") : "";
    if (!object.frame.empty() && object.frame != kWorldFrame && model != nullptr &&
        !model->find_link(object.frame)) {
      r.fail("frame '" + object.frame + "' is neither '" + kWorldFrame + "' nor a link of robot '" +
             model->name() + "'");
    }
    const std::string type = r.text("type");
    Geometry& g = object.geometry;
    g.T_link_geometry = r.pose();
    if (type == "box") {
      g.type = ShapeType::Box;
      const auto s = r.numbers(node["size"], "size", 3);
      for (double v : s) {
        if (!(v > 0.0)) {
          r.fail("box 'size' must be > 0, got " + number_text(v));
        }
      }
      g.size = Vector3(s[0], s[1], s[2]);
    } else if (type == "cylinder") {
      g.type = ShapeType::Cylinder;
      g.size = Vector3(r.positive("radius"), r.positive("length"), 0.0);
    } else if (type == "sphere") {
      g.type = ShapeType::Sphere;
      g.size = Vector3(r.positive("radius"), 0.0, 0.0);
    } else if (type == "mesh") {
      g.type = ShapeType::Mesh;
      g.mesh_uri = r.text("filename");
      g.mesh_path = resolve(base_dir, g.mesh_uri).string();
      g.mesh_scale = r.scale();
      object.mesh = cache.load(g.mesh_path, g.mesh_scale, r.where());
    } else if (type == "urdf") {
      const fs::path file = resolve(base_dir, r.text("filename"));
      try {
        add_urdf_objects(file, name + "/", g.T_link_geometry, object.frame, cache, scene);
      } catch (const Error& e) {
        r.fail(e.what());
      }
      continue;
    } else {
      r.fail("unknown type '" + type + "' (expected box, cylinder, sphere, mesh or urdf)");
    }
    scene.objects.push_back(std::move(object));
  }
  scene.meshes = cache.release();
  return scene;
}

}  // namespace

Scene parse_scene(const std::string& yaml, const std::string& source, const fs::path& base_dir,
                  const RobotModel* model) {
  // Every yaml-cpp exception, from parsing or from reading a node of another shape than
  // expected, becomes a message naming the file.
  try {
    return read_scene(YAML::Load(yaml), source, base_dir, model);
  } catch (const YAML::Exception& e) {
    throw Error(yaml_error(source, e));
  }
}

Scene load_scene(const fs::path& file, const RobotModel* model) {
  std::ifstream in(file, std::ios::binary);
  if (!in) {
    throw Error(file.string() + ": cannot open the scene file for reading");
  }
  std::ostringstream text;
  text << in.rdbuf();
  return parse_scene(text.str(), file.string(), file.parent_path(), model);
}

Scene load_scene_urdf(const fs::path& file, const std::string& frame) {
  Scene scene;
  scene.source = file.string();
  MeshCache cache;
  add_urdf_objects(file, "", Pose::Identity(), frame, cache, scene);
  scene.meshes = cache.release();
  return scene;
}

}  // namespace reuleaux::io
