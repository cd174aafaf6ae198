// SPDX-License-Identifier: BSD-3-Clause
#include "reuleaux/io/urdf_loader.hpp"

#include "reuleaux/core/error.hpp"

#include "xml_numbers.hpp"
#include <console_bridge/console.h>
#include <tinyxml2.h>
#include <urdf_parser/urdf_parser.h>

#include <algorithm>
#include <cstdlib>
#include <fstream>
#include <map>
#include <mutex>
#include <sstream>
#include <string>
#include <system_error>
#include <unordered_map>
#include <vector>

namespace reuleaux::io {
namespace {

namespace fs = std::filesystem;

std::string in_quotes(std::string_view s) {
  std::string out;
  out.reserve(s.size() + 2);
  out.push_back('\'');
  out.append(s);
  out.push_back('\'');
  return out;
}

const char* attribute_or(const tinyxml2::XMLElement* e, const char* name, const char* fallback) {
  const char* value = e->Attribute(name);
  return value ? value : fallback;
}

/// Serialises the parses that capture console_bridge's output. urdfdom reports through
/// console_bridge, whose output handler is one process-wide pointer: the library has no per-call
/// or per-thread sink, so the only way to keep its messages off stderr and turn them into load
/// results is to swap that pointer for the length of a parse. Without this lock two loads on two
/// threads would restore each other's handler. This is the one piece of global state the library
/// holds, and it only guards the library's own use of console_bridge's global.
std::mutex console_bridge_mutex;  // NOLINT(cppcoreguidelines-avoid-non-const-global-variables)

/// One message urdfdom logged.
struct ParserMessage {
  console_bridge::LogLevel level = console_bridge::CONSOLE_BRIDGE_LOG_ERROR;
  std::string text;
};

/// Captures console_bridge's messages while alive (scoped to one parse; thread-safe through
/// console_bridge_mutex). Messages logged by other code during the parse are captured as well.
class ConsoleCapture final : public console_bridge::OutputHandler {
 public:
  ConsoleCapture() : lock_(console_bridge_mutex), previous_(console_bridge::getOutputHandler()) {
    console_bridge::useOutputHandler(this);
  }
  ~ConsoleCapture() override { console_bridge::useOutputHandler(previous_); }
  ConsoleCapture(const ConsoleCapture&) = delete;
  ConsoleCapture& operator=(const ConsoleCapture&) = delete;
  ConsoleCapture(ConsoleCapture&&) = delete;
  ConsoleCapture& operator=(ConsoleCapture&&) = delete;

  void log(const std::string& text, console_bridge::LogLevel level, const char* /*filename*/,
           int /*line*/) override {
    const auto first = text.find_first_not_of(" \t\r\n");
    const auto last = text.find_last_not_of(" \t\r\n");
    messages_.push_back(
        {level, first == std::string::npos ? std::string() : text.substr(first, last - first + 1)});
  }

  [[nodiscard]] const std::vector<ParserMessage>& messages() const noexcept { return messages_; }

 private:
  std::lock_guard<std::mutex> lock_;
  console_bridge::OutputHandler* previous_;
  std::vector<ParserMessage> messages_;
};

/// The parser's messages about a material it ignores (a <material> with neither colour nor
/// texture): they change nothing this library reads. Returns the material's name, or empty.
std::string ignored_material(std::string_view text) {
  constexpr std::string_view kPrefix = "Material [";
  if (!text.starts_with(kPrefix)) {
    return {};
  }
  for (const std::string_view suffix : {"] color has no rgba", "] not defined in file"}) {
    if (text.ends_with(suffix) && text.size() > kPrefix.size() + suffix.size()) {
      return std::string(text.substr(kPrefix.size(), text.size() - kPrefix.size() - suffix.size()));
    }
  }
  return {};
}

/// One line for the load's warnings summarising what the parser said about an accepted file;
/// empty when it said nothing.
std::string summarise_parser_messages(const std::vector<ParserMessage>& messages,
                                      const std::string& source) {
  std::vector<std::string> materials;
  std::string first_material_message;
  std::string others;
  for (const ParserMessage& m : messages) {
    const std::string material = ignored_material(m.text);
    if (material.empty()) {
      others += (others.empty() ? "" : "; ") + m.text;
    } else {
      if (first_material_message.empty()) {
        first_material_message = m.text;
      }
      if (std::find(materials.begin(), materials.end(), material) == materials.end()) {
        materials.push_back(material);
      }
    }
  }
  std::string line;
  if (!materials.empty()) {
    line = std::to_string(materials.size()) + (materials.size() == 1 ? " material" : " materials") +
           " without colour or texture ignored (";
    for (std::size_t i = 0; i < materials.size(); ++i) {
      line += (i == 0 ? "" : ", ") + in_quotes(materials[i]);
    }
    line += "; urdfdom: \"" + first_material_message + "\")";
  }
  if (!others.empty()) {
    line += (line.empty() ? "urdfdom: " : "; urdfdom also reported: ") + others;
  }
  return line.empty() ? line : source + ": " + line;
}

/// The links and joints form one tree: every joint names known links, no link has two parents,
/// exactly one link has none, and every link hangs below it. urdfdom rejects such descriptions
/// too, but leaks what it has built by then and names less.
void check_tree(const tinyxml2::XMLElement& robot, const std::string& source) {
  std::map<std::string, int> line_of_link;
  for (const auto* link = robot.FirstChildElement("link"); link != nullptr;
       link = link->NextSiblingElement("link")) {
    const std::string name = attribute_or(link, "name", "");
    if (name.empty()) {
      throw Error(source + ": link (line " + std::to_string(link->GetLineNum()) + ") has no name");
    }
    if (!line_of_link.emplace(name, link->GetLineNum()).second) {
      throw Error(source + ": link " + in_quotes(name) + " is defined twice (lines " +
                  std::to_string(line_of_link[name]) + " and " +
                  std::to_string(link->GetLineNum()) + ")");
    }
  }
  std::map<std::string, std::string> parent_of;  // child link -> parent link
  std::multimap<std::string, std::string> children_of;
  for (const auto* joint = robot.FirstChildElement("joint"); joint != nullptr;
       joint = joint->NextSiblingElement("joint")) {
    const std::string where = source + ": joint " + in_quotes(attribute_or(joint, "name", "")) +
                              " (line " + std::to_string(joint->GetLineNum()) + ")";
    const std::string parent = joint->FirstChildElement("parent")->Attribute("link");
    const std::string child = joint->FirstChildElement("child")->Attribute("link");
    for (const std::string& link : {parent, child}) {
      if (line_of_link.count(link) == 0) {
        throw Error(where + " names link " + in_quotes(link) + ", which is not defined");
      }
    }
    if (!parent_of.emplace(child, parent).second) {
      throw Error(where + ": link " + in_quotes(child) + " already has parent " +
                  in_quotes(parent_of[child]) + "; a link has one parent joint");
    }
    children_of.emplace(parent, child);
  }
  std::vector<std::string> roots;
  for (const auto& [name, line] : line_of_link) {
    if (parent_of.count(name) == 0) {
      roots.push_back(name);
    }
  }
  if (roots.size() != 1) {
    std::string names;
    for (const std::string& r : roots) {
      names += (names.empty() ? "" : ", ") + in_quotes(r);
    }
    throw Error(source + ": the links form " +
                (roots.empty()
                     ? std::string("a loop with no root link")
                     : std::to_string(roots.size()) + " trees (root links " + names + ")") +
                "; a robot's links must form one tree");
  }
  std::vector<std::string> stack{roots.front()};
  std::size_t reached = 0;
  while (!stack.empty()) {
    const std::string link = stack.back();
    stack.pop_back();
    ++reached;
    const auto [first, last] = children_of.equal_range(link);
    for (auto it = first; it != last; ++it) {
      stack.push_back(it->second);
    }
  }
  if (reached != line_of_link.size()) {
    throw Error(source + ": some links form a loop of joints, not hanging below the root link " +
                in_quotes(roots.front()));
  }
}

/// Checks what urdfdom would reject without saying why, so that the user gets a message naming
/// the file, the item and the value.
void prevalidate(const tinyxml2::XMLDocument& doc, const std::string& source) {
  const tinyxml2::XMLElement* robot = doc.FirstChildElement("robot");
  if (robot == nullptr) {
    throw Error(source + ": not a URDF: the top element is not <robot>");
  }
  if (robot->Attribute("name") == nullptr) {
    throw Error(source + ": <robot> has no name attribute");
  }
  check_urdf_numbers(*robot, source);
  for (const auto* joint = robot->FirstChildElement("joint"); joint != nullptr;
       joint = joint->NextSiblingElement("joint")) {
    const std::string name = attribute_or(joint, "name", "");
    const std::string type = attribute_or(joint, "type", "");
    const std::string where = source + ": joint " + in_quotes(name) + " (line " +
                              std::to_string(joint->GetLineNum()) + ")";
    if (name.empty()) {
      throw Error(where + " has no name");
    }
    if (type != "revolute" && type != "continuous" && type != "prismatic" && type != "fixed" &&
        type != "floating" && type != "planar") {
      throw Error(where + " has unknown type " + in_quotes(type));
    }
    for (const char* tag : {"parent", "child"}) {
      const auto* e = joint->FirstChildElement(tag);
      if (e == nullptr || e->Attribute("link") == nullptr) {
        throw Error(where + " has no <" + tag + " link=...>");
      }
    }
    // urdfdom rejects these too, but leaks the links it has linked up by then.
    const std::string parent = joint->FirstChildElement("parent")->Attribute("link");
    const std::string child = joint->FirstChildElement("child")->Attribute("link");
    if (parent == child) {
      throw Error(where + " has link " + in_quotes(parent) + " as both parent and child");
    }
    if (type == "revolute" || type == "prismatic") {
      const auto* limit = joint->FirstChildElement("limit");
      if (limit == nullptr) {
        throw Error(where + " is " + type +
                    " but has no <limit>; revolute and prismatic joints need lower and upper "
                    "position limits");
      }
      if (limit->Attribute("lower") == nullptr && limit->Attribute("upper") == nullptr) {
        throw Error(where + " is " + type +
                    " but its <limit> gives neither lower nor upper position limit");
      }
    }
  }
  check_tree(*robot, source);
  for (const auto* link = robot->FirstChildElement("link"); link != nullptr;
       link = link->NextSiblingElement("link")) {
    const std::string name = attribute_or(link, "name", "");
    for (const char* kind : {"collision", "visual"}) {
      for (const auto* g = link->FirstChildElement(kind); g != nullptr;
           g = g->NextSiblingElement(kind)) {
        const auto* geometry = g->FirstChildElement("geometry");
        if (geometry == nullptr) {
          continue;
        }
        const std::string where = source + ": link " + in_quotes(name) + " " + kind + " (line " +
                                  std::to_string(geometry->GetLineNum()) + ")";
        if (const auto* box = geometry->FirstChildElement("box")) {
          std::istringstream in(attribute_or(box, "size", ""));
          double x = 0;
          double y = 0;
          double z = 0;
          if (!(in >> x >> y >> z)) {
            throw Error(where + ": box size " + in_quotes(attribute_or(box, "size", "")) +
                        " is not three numbers");
          }
          if (!(x >= 0 && y >= 0 && z >= 0)) {
            throw Error(where + ": box size " + in_quotes(attribute_or(box, "size", "")) +
                        " has a negative edge length");
          }
        }
        for (const char* shape : {"cylinder", "sphere"}) {
          if (const auto* e = geometry->FirstChildElement(shape)) {
            for (const char* attr : {"radius", "length"}) {
              const char* text = e->Attribute(attr);
              if (text != nullptr && std::strtod(text, nullptr) < 0) {
                throw Error(where + ": " + shape + " " + attr + " " + in_quotes(text) +
                            " is negative");
              }
            }
          }
        }
      }
    }
  }
}

Pose to_pose(const urdf::Pose& p) {
  Pose T = Pose::Identity();
  T.translation() = Vector3(p.position.x, p.position.y, p.position.z);
  T.linear() = Eigen::Quaterniond(p.rotation.w, p.rotation.x, p.rotation.y, p.rotation.z)
                   .normalized()
                   .toRotationMatrix();
  return T;
}

JointType to_joint_type(int type) {
  switch (type) {
    case urdf::Joint::REVOLUTE:
      return JointType::Revolute;
    case urdf::Joint::CONTINUOUS:
      return JointType::Continuous;
    case urdf::Joint::PRISMATIC:
      return JointType::Prismatic;
    case urdf::Joint::FLOATING:
      return JointType::Floating;
    case urdf::Joint::PLANAR:
      return JointType::Planar;
    default:
      return JointType::Fixed;
  }
}

/// Converts one urdfdom geometry; returns false when it should be dropped (missing visual mesh).
bool convert_geometry(const urdf::Geometry& g, const urdf::Pose& origin, const std::string& where,
                      const fs::path& base_dir, const UrdfLoadOptions& options, bool required,
                      Geometry& out, std::vector<std::string>& warnings) {
  out.T_link_geometry = to_pose(origin);
  switch (g.type) {
    case urdf::Geometry::BOX: {
      const auto& box = dynamic_cast<const urdf::Box&>(g);
      out.type = ShapeType::Box;
      out.size = Vector3(box.dim.x, box.dim.y, box.dim.z);
      return true;
    }
    case urdf::Geometry::CYLINDER: {
      const auto& cyl = dynamic_cast<const urdf::Cylinder&>(g);
      out.type = ShapeType::Cylinder;
      out.size = Vector3(cyl.radius, cyl.length, 0.0);
      return true;
    }
    case urdf::Geometry::SPHERE: {
      const auto& sphere = dynamic_cast<const urdf::Sphere&>(g);
      out.type = ShapeType::Sphere;
      out.size = Vector3(sphere.radius, 0.0, 0.0);
      return true;
    }
    case urdf::Geometry::MESH: {
      const auto& mesh = dynamic_cast<const urdf::Mesh&>(g);
      out.type = ShapeType::Mesh;
      out.mesh_uri = mesh.filename;
      out.mesh_scale = Vector3(mesh.scale.x, mesh.scale.y, mesh.scale.z);
      if (!(out.mesh_scale.minCoeff() > 0.0)) {
        throw Error(where + ": mesh " + in_quotes(mesh.filename) + " has a non-positive scale");
      }
      try {
        out.mesh_path = resolve_mesh_uri(mesh.filename, base_dir, options, where).string();
      } catch (const Error& e) {
        if (required) {
          throw;
        }
        warnings.emplace_back(e.what());
        return false;
      }
      return true;
    }
  }
  return false;
}

}  // namespace

std::vector<fs::path> split_path_list(std::string_view list) {
  std::vector<fs::path> out;
  std::size_t start = 0;
  while (start <= list.size()) {
    const std::size_t end = std::min(list.find(':', start), list.size());
    if (end > start) {
      out.emplace_back(std::string(list.substr(start, end - start)));
    }
    start = end + 1;
  }
  return out;
}

fs::path resolve_mesh_uri(std::string_view uri, const fs::path& base_dir,
                          const UrdfLoadOptions& options, const std::string& context) {
  constexpr std::string_view kPackage = "package://";
  constexpr std::string_view kFile = "file://";
  std::error_code ec;
  if (uri.starts_with(kPackage)) {
    const std::string_view rest = uri.substr(kPackage.size());
    const std::size_t slash = rest.find('/');
    const std::string package(rest.substr(0, slash));
    const std::string inner(slash == std::string_view::npos ? "" : rest.substr(slash + 1));
    std::string searched;
    for (const fs::path& dir : options.package_paths) {
      for (const fs::path& candidate :
           {dir / package / inner, dir.filename() == package ? dir / inner : fs::path()}) {
        if (!candidate.empty() && fs::is_regular_file(candidate, ec)) {
          return candidate;
        }
      }
      if (!searched.empty()) {
        searched.push_back(':');
      }
      searched.append(dir.string());
    }
    throw Error(context + ": mesh " + in_quotes(uri) + " not found: package " + in_quotes(package) +
                (searched.empty() ? std::string(" cannot be resolved without a package path "
                                                "(--package-path or ROS_PACKAGE_PATH)")
                                  : " has no such file in the package path " + searched));
  }
  fs::path path;
  if (uri.starts_with(kFile)) {
    path = fs::path(std::string(uri.substr(kFile.size())));
  } else if (uri.find("://") != std::string_view::npos) {
    throw Error(context + ": mesh " + in_quotes(uri) +
                " uses an unsupported URI scheme (use package://, file:// or a path)");
  } else {
    path = fs::path(std::string(uri));
    if (path.is_relative()) {
      path = base_dir / path;
    }
  }
  if (!fs::is_regular_file(path, ec)) {
    throw Error(context + ": mesh file " + in_quotes(path.string()) + " does not exist");
  }
  return path;
}

UrdfLoadResult parse_urdf(std::string_view xml, const std::string& source, const fs::path& base_dir,
                          const UrdfLoadOptions& options) {
  tinyxml2::XMLDocument doc;
  if (doc.Parse(xml.data(), xml.size()) != tinyxml2::XML_SUCCESS) {
    throw Error(source + ": malformed XML at line " + std::to_string(doc.ErrorLineNum()) + ": " +
                doc.ErrorStr());
  }
  prevalidate(doc, source);

  urdf::ModelInterfaceSharedPtr parsed;
  std::vector<ParserMessage> parser_messages;
  {
    const ConsoleCapture capture;
    parsed = urdf::parseURDF(std::string(xml));
    parser_messages = capture.messages();
  }
  if (!parsed) {
    std::string reasons;
    for (const ParserMessage& m : parser_messages) {
      if (m.level >= console_bridge::CONSOLE_BRIDGE_LOG_ERROR && ignored_material(m.text).empty()) {
        reasons += (reasons.empty() ? "" : "; ") + m.text;
      }
    }
    throw Error(source + ": the robot description was rejected by the URDF parser" +
                (reasons.empty() ? std::string(" (it gave no reason)") : ": " + reasons));
  }

  // Keep the document's order of links and joints, so indices are stable and readable.
  const tinyxml2::XMLElement* robot = doc.FirstChildElement("robot");
  std::vector<Link> links;
  std::unordered_map<std::string, std::size_t> link_index;
  std::vector<std::string> warnings;
  if (std::string summary = summarise_parser_messages(parser_messages, source); !summary.empty()) {
    warnings.push_back(std::move(summary));
  }
  for (const auto* e = robot->FirstChildElement("link"); e != nullptr;
       e = e->NextSiblingElement("link")) {
    const std::string name = attribute_or(e, "name", "");
    const urdf::LinkConstSharedPtr ul = parsed->getLink(name);
    if (!ul) {
      throw Error(source + ": link " + in_quotes(name) + " could not be read");
    }
    Link link;
    link.name = name;
    for (const auto& c : ul->collision_array) {
      if (c && c->geometry) {
        Geometry g;
        if (convert_geometry(*c->geometry, c->origin,
                             source + ": link " + in_quotes(name) + " collision", base_dir, options,
                             true, g, warnings)) {
          link.collision.push_back(std::move(g));
        }
      }
    }
    for (const auto& v : ul->visual_array) {
      if (v && v->geometry) {
        Geometry g;
        if (convert_geometry(*v->geometry, v->origin,
                             source + ": link " + in_quotes(name) + " visual", base_dir, options,
                             options.require_visual_meshes, g, warnings)) {
          link.visual.push_back(std::move(g));
        }
      }
    }
    link_index.emplace(name, links.size());
    links.push_back(std::move(link));
  }

  std::vector<Joint> joints;
  for (const auto* e = robot->FirstChildElement("joint"); e != nullptr;
       e = e->NextSiblingElement("joint")) {
    const std::string name = attribute_or(e, "name", "");
    const urdf::JointConstSharedPtr uj = parsed->getJoint(name);
    if (!uj) {
      throw Error(source + ": joint " + in_quotes(name) + " could not be read");
    }
    Joint joint;
    joint.name = name;
    joint.type = to_joint_type(uj->type);
    for (const auto& [field, link_name] : {std::pair{&joint.parent_link, uj->parent_link_name},
                                           std::pair{&joint.child_link, uj->child_link_name}}) {
      const auto it = link_index.find(link_name);
      if (it == link_index.end()) {
        throw Error(source + ": joint " + in_quotes(name) + " refers to unknown link " +
                    in_quotes(link_name));
      }
      *field = it->second;
    }
    joint.T_parent_joint = to_pose(uj->parent_to_joint_origin_transform);
    joint.axis = Vector3(uj->axis.x, uj->axis.y, uj->axis.z);
    if (uj->limits) {
      joint.limits.velocity = uj->limits->velocity;
      joint.limits.effort = uj->limits->effort;
      if (joint.type == JointType::Revolute || joint.type == JointType::Prismatic) {
        joint.limits.has_position_limits = true;
        joint.limits.lower = uj->limits->lower;
        joint.limits.upper = uj->limits->upper;
      }
    }
    if (uj->mimic) {
      joint.mimic = Mimic{uj->mimic->joint_name, uj->mimic->multiplier, uj->mimic->offset};
    }
    joints.push_back(std::move(joint));
  }

  return UrdfLoadResult{RobotModel(parsed->getName(), std::move(links), std::move(joints), source),
                        std::move(warnings)};
}

UrdfLoadResult load_urdf(const fs::path& file, const UrdfLoadOptions& options) {
  std::error_code ec;
  if (!fs::exists(file, ec)) {
    throw Error(file.string() + ": robot description file does not exist");
  }
  if (!fs::is_regular_file(file, ec)) {
    throw Error(file.string() + ": robot description is not a regular file");
  }
  std::ifstream in(file, std::ios::binary);
  if (!in) {
    throw Error(file.string() + ": cannot open the robot description for reading");
  }
  std::ostringstream text;
  text << in.rdbuf();
  fs::path base_dir = file.parent_path();
  if (base_dir.empty()) {
    base_dir = ".";
  }
  return parse_urdf(text.str(), file.string(), base_dir, options);
}

}  // namespace reuleaux::io
