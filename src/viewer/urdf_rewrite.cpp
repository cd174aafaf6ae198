// SPDX-License-Identifier: BSD-3-Clause
#include "viewer/urdf_rewrite.hpp"

#include "reuleaux/core/error.hpp"

#include <tinyxml2.h>

#include <vector>

namespace reuleaux::viewer {

void remove_comments(tinyxml2::XMLNode& node) {
  for (tinyxml2::XMLNode* child = node.FirstChild(); child != nullptr;) {
    tinyxml2::XMLNode* next = child->NextSibling();
    if (child->ToComment() != nullptr) {
      node.DeleteChild(child);
    } else {
      remove_comments(*child);
    }
    child = next;
  }
}

std::string rewrite_urdf_meshes(std::string_view xml, const std::string& source,
                                const std::map<std::string, std::string, std::less<>>& url_of_uri) {
  tinyxml2::XMLDocument doc;
  if (doc.Parse(xml.data(), xml.size()) != tinyxml2::XML_SUCCESS) {
    throw Error(source + ": not valid XML: " + doc.ErrorStr());
  }
  tinyxml2::XMLElement* robot = doc.FirstChildElement("robot");
  if (robot == nullptr) {
    throw Error(source + ": no <robot> element");
  }
  for (tinyxml2::XMLElement* link = robot->FirstChildElement("link"); link != nullptr;
       link = link->NextSiblingElement("link")) {
    std::vector<tinyxml2::XMLElement*> dropped;
    for (const char* kind : {"visual", "collision"}) {
      for (tinyxml2::XMLElement* part = link->FirstChildElement(kind); part != nullptr;
           part = part->NextSiblingElement(kind)) {
        tinyxml2::XMLElement* geometry = part->FirstChildElement("geometry");
        tinyxml2::XMLElement* mesh =
            geometry == nullptr ? nullptr : geometry->FirstChildElement("mesh");
        if (mesh == nullptr) {
          continue;
        }
        const char* uri = mesh->Attribute("filename");
        const auto it = url_of_uri.find(std::string_view(uri == nullptr ? "" : uri));
        if (it == url_of_uri.end()) {
          dropped.push_back(part);
        } else {
          mesh->SetAttribute("filename", it->second.c_str());
        }
      }
    }
    for (tinyxml2::XMLElement* part : dropped) {
      link->DeleteChild(part);
    }
  }
  remove_comments(doc);
  tinyxml2::XMLPrinter printer;
  doc.Print(&printer);
  return std::string(printer.CStr(), static_cast<std::size_t>(printer.CStrSize() - 1));
}

}  // namespace reuleaux::viewer
