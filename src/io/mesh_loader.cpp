// SPDX-License-Identifier: BSD-3-Clause
#include "reuleaux/io/mesh_loader.hpp"

#include "reuleaux/core/error.hpp"

#include <assimp/Importer.hpp>
#include <assimp/config.h>
#include <assimp/postprocess.h>
#include <assimp/scene.h>

#include <fstream>
#include <vector>

namespace reuleaux::io {
namespace {

namespace fs = std::filesystem;

std::string in_quotes(const std::string& s) { return "'" + s + "'"; }

Eigen::Matrix4d to_eigen(const aiMatrix4x4& m) {
  Eigen::Matrix4d out;
  out << m.a1, m.a2, m.a3, m.a4, m.b1, m.b2, m.b3, m.b4, m.c1, m.c2, m.c3, m.c4, m.d1, m.d2, m.d3,
      m.d4;
  return out;
}

/// Appends the triangles of `node` and its children, vertices mapped by the accumulated node
/// transform and the scale.
void collect(const aiScene& scene, const aiNode& node, const Eigen::Matrix4d& T_parent,
             const Vector3& scale, TriangleMesh& out) {
  const Eigen::Matrix4d T = T_parent * to_eigen(node.mTransformation);
  for (unsigned int m = 0; m < node.mNumMeshes; ++m) {
    const aiMesh& mesh = *scene.mMeshes[node.mMeshes[m]];
    const auto first = static_cast<std::uint32_t>(out.vertices.size());
    for (unsigned int v = 0; v < mesh.mNumVertices; ++v) {
      const aiVector3D& p = mesh.mVertices[v];
      const Eigen::Vector4d local(static_cast<double>(p.x), static_cast<double>(p.y),
                                  static_cast<double>(p.z), 1.0);
      const Eigen::Vector4d mapped = T * local;
      out.vertices.emplace_back(mapped.head<3>().cwiseProduct(scale));
    }
    for (unsigned int f = 0; f < mesh.mNumFaces; ++f) {
      const aiFace& face = mesh.mFaces[f];
      if (face.mNumIndices != 3) {
        continue;  // points and lines left after triangulation carry no volume
      }
      out.triangles.push_back(
          {first + face.mIndices[0], first + face.mIndices[1], first + face.mIndices[2]});
    }
  }
  for (unsigned int c = 0; c < node.mNumChildren; ++c) {
    collect(scene, *node.mChildren[c], T, scale, out);
  }
}

}  // namespace

TriangleMesh load_mesh(const fs::path& file, const Vector3& scale, const std::string& context) {
  const std::string name = in_quotes(file.string());
  std::error_code ec;
  if (!fs::exists(file, ec)) {
    throw Error(context + ": mesh file " + name + " does not exist");
  }
  if (!fs::is_regular_file(file, ec) || !std::ifstream(file, std::ios::binary)) {
    throw Error(context + ": mesh file " + name + " cannot be read");
  }
  if (!(scale.minCoeff() > 0.0)) {
    throw Error(context + ": mesh file " + name + " has a non-positive scale (" +
                std::to_string(scale.x()) + " " + std::to_string(scale.y()) + " " +
                std::to_string(scale.z()) + ")");
  }
  Assimp::Importer importer;
  // Keep the file's own axes (a COLLADA Y_UP tag would otherwise rotate the mesh), as the ROS
  // tools that wrote these descriptions read them.
  importer.SetPropertyBool(AI_CONFIG_IMPORT_COLLADA_IGNORE_UP_DIRECTION, true);
  importer.SetPropertyInteger(AI_CONFIG_PP_SBP_REMOVE,
                              aiPrimitiveType_POINT | aiPrimitiveType_LINE);
  const aiScene* scene =
      importer.ReadFile(file.string(), aiProcess_Triangulate | aiProcess_JoinIdenticalVertices |
                                           aiProcess_SortByPType);
  if (scene == nullptr || scene->mRootNode == nullptr) {
    throw Error(context + ": mesh file " + name +
                " cannot be read as a mesh: " + importer.GetErrorString());
  }
  TriangleMesh mesh;
  mesh.source = file.string();
  collect(*scene, *scene->mRootNode, Eigen::Matrix4d::Identity(), scale, mesh);
  if (mesh.triangles.empty()) {
    throw Error(context + ": mesh file " + name + " holds no triangles");
  }
  for (std::size_t v = 0; v < mesh.vertices.size(); ++v) {
    if (!mesh.vertices[v].allFinite()) {
      throw Error(context + ": mesh file " + name + " has vertex " + std::to_string(v) +
                  " with a non-finite coordinate");
    }
  }
  return mesh;
}

std::size_t MeshCache::load(const fs::path& file, const Vector3& scale,
                            const std::string& context) {
  const auto key =
      std::make_tuple(file.lexically_normal().string(), scale.x(), scale.y(), scale.z());
  if (const auto it = known_.find(key); it != known_.end()) {
    return it->second;
  }
  meshes_.push_back(load_mesh(file, scale, context));
  known_.emplace(key, meshes_.size() - 1);
  return meshes_.size() - 1;
}

std::vector<TriangleMesh> MeshCache::release() noexcept {
  known_.clear();
  std::vector<TriangleMesh> out = std::move(meshes_);
  meshes_.clear();
  return out;
}

RobotMeshes load_collision_meshes(const RobotModel& model) {
  MeshCache cache;
  RobotMeshes out;
  out.index.resize(model.links().size());
  for (std::size_t l = 0; l < model.links().size(); ++l) {
    const Link& link = model.links()[l];
    for (const Geometry& g : link.collision) {
      if (g.type != ShapeType::Mesh) {
        out.index[l].push_back(kNoMesh);
        continue;
      }
      const std::string context = model.source() + ": link " + in_quotes(link.name) + " collision";
      const fs::path path = g.mesh_path.empty() ? fs::path(g.mesh_uri) : fs::path(g.mesh_path);
      out.index[l].push_back(cache.load(path, g.mesh_scale, context));
    }
  }
  out.meshes = cache.release();
  return out;
}

}  // namespace reuleaux::io
