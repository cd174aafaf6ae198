// SPDX-License-Identifier: BSD-3-Clause
#include "reuleaux/io/srdf_loader.hpp"

#include "reuleaux/core/error.hpp"

#include <tinyxml2.h>

#include <fstream>
#include <set>
#include <sstream>
#include <string>

namespace reuleaux::io {
namespace {

std::string in_quotes(std::string_view s) {
  std::string out;
  out.reserve(s.size() + 2);
  out.push_back('\'');
  out.append(s);
  out.push_back('\'');
  return out;
}

class SrdfReader {
 public:
  SrdfReader(const std::string& source, const RobotModel& model) : source_(source), model_(model) {}

  std::string required(const tinyxml2::XMLElement* e, const char* attribute) const {
    const char* value = e->Attribute(attribute);
    if (value == nullptr) {
      throw Error(source_ + ": <" + e->Name() + "> at line " + std::to_string(e->GetLineNum()) +
                  " has no " + attribute + " attribute");
    }
    return value;
  }

  std::string link(const tinyxml2::XMLElement* e, const char* attribute) const {
    std::string name = required(e, attribute);
    if (!model_.find_link(name)) {
      throw Error(source_ + ": <" + e->Name() + "> at line " + std::to_string(e->GetLineNum()) +
                  " names unknown link " + in_quotes(name) + " (robot " + in_quotes(model_.name()) +
                  ")");
    }
    return name;
  }

  std::string joint(const tinyxml2::XMLElement* e) const {
    std::string name = required(e, "name");
    // Virtual joints (e.g. a mobile base's planar joint) are SRDF-only and may be named too.
    if (!model_.find_joint(name) && !virtual_joints_.contains(name)) {
      throw Error(source_ + ": <joint> at line " + std::to_string(e->GetLineNum()) +
                  " names unknown joint " + in_quotes(name) + " (robot " +
                  in_quotes(model_.name()) + ")");
    }
    return name;
  }

  void add_virtual_joint(std::string name) { virtual_joints_.insert(std::move(name)); }

 private:
  const std::string& source_;
  const RobotModel& model_;
  std::set<std::string> virtual_joints_;
};

}  // namespace

SemanticModel parse_srdf(std::string_view xml, const std::string& source, const RobotModel& model) {
  tinyxml2::XMLDocument doc;
  if (doc.Parse(xml.data(), xml.size()) != tinyxml2::XML_SUCCESS) {
    throw Error(source + ": malformed XML at line " + std::to_string(doc.ErrorLineNum()) + ": " +
                doc.ErrorStr());
  }
  const tinyxml2::XMLElement* robot = doc.FirstChildElement("robot");
  if (robot == nullptr) {
    throw Error(source + ": not an SRDF: the top element is not <robot>");
  }
  SemanticModel srdf;
  srdf.source = source;
  srdf.robot_name = robot->Attribute("name") ? robot->Attribute("name") : "";
  SrdfReader reader(source, model);

  for (const auto* e = robot->FirstChildElement("virtual_joint"); e != nullptr;
       e = e->NextSiblingElement("virtual_joint")) {
    reader.add_virtual_joint(reader.required(e, "name"));
  }
  for (const auto* e = robot->FirstChildElement("group"); e != nullptr;
       e = e->NextSiblingElement("group")) {
    PlanningGroup group;
    group.name = reader.required(e, "name");
    for (const auto* c = e->FirstChildElement(); c != nullptr; c = c->NextSiblingElement()) {
      const std::string tag = c->Name();
      if (tag == "chain") {
        group.chains.emplace_back(reader.link(c, "base_link"), reader.link(c, "tip_link"));
      } else if (tag == "joint") {
        group.joints.push_back(reader.joint(c));
      } else if (tag == "link") {
        group.links.push_back(reader.link(c, "name"));
      } else if (tag == "group") {
        group.subgroups.push_back(reader.required(c, "name"));
      }
    }
    srdf.groups.push_back(std::move(group));
  }
  for (const PlanningGroup& g : srdf.groups) {
    for (const std::string& sub : g.subgroups) {
      if (!srdf.find_group(sub)) {
        throw Error(source + ": group " + in_quotes(g.name) + " names unknown subgroup " +
                    in_quotes(sub));
      }
    }
  }
  for (const auto* e = robot->FirstChildElement("end_effector"); e != nullptr;
       e = e->NextSiblingElement("end_effector")) {
    EndEffector ee;
    ee.name = reader.required(e, "name");
    ee.parent_link = reader.link(e, "parent_link");
    ee.group = reader.required(e, "group");
    if (const char* pg = e->Attribute("parent_group")) {
      ee.parent_group = pg;
    }
    srdf.end_effectors.push_back(std::move(ee));
  }
  for (const auto* e = robot->FirstChildElement("disable_collisions"); e != nullptr;
       e = e->NextSiblingElement("disable_collisions")) {
    srdf.disabled_collisions.push_back({reader.link(e, "link1"), reader.link(e, "link2"),
                                        e->Attribute("reason") ? e->Attribute("reason") : ""});
  }
  for (const auto* e = robot->FirstChildElement("disable_default_collisions"); e != nullptr;
       e = e->NextSiblingElement("disable_default_collisions")) {
    srdf.disabled_default_links.push_back(reader.link(e, "link"));
  }
  for (const auto* e = robot->FirstChildElement("enable_collisions"); e != nullptr;
       e = e->NextSiblingElement("enable_collisions")) {
    srdf.enabled_collisions.push_back({reader.link(e, "link1"), reader.link(e, "link2"),
                                       e->Attribute("reason") ? e->Attribute("reason") : ""});
  }
  return srdf;
}

SemanticModel load_srdf(const std::filesystem::path& file, const RobotModel& model) {
  std::ifstream in(file, std::ios::binary);
  if (!in) {
    throw Error(file.string() + ": cannot open the semantic description (SRDF) for reading");
  }
  std::ostringstream text;
  text << in.rdbuf();
  return parse_srdf(text.str(), file.string(), model);
}

}  // namespace reuleaux::io
