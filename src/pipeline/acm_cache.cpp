// SPDX-License-Identifier: BSD-3-Clause
#include "reuleaux/pipeline/acm_cache.hpp"

#include "reuleaux/core/error.hpp"
#include "reuleaux/io/acm_file.hpp"
#include "reuleaux/io/atomic_file.hpp"
#include "reuleaux/io/sha256.hpp"
#include "reuleaux/pipeline/map_build.hpp"

#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <set>
#include <sstream>
#include <system_error>

namespace reuleaux::pipeline {
namespace {

// Bumped when the analysis or the file changes meaning.
constexpr const char* kAcmCacheFormat = "reuleaux-acm-cache-1";

std::string exact(double v) {
  char buf[40];
  std::snprintf(buf, sizeof buf, "%.17g", v);
  return buf;
}

}  // namespace

std::string automatic_acm_key(const Robot& robot, const CollisionAnalysisOptions& options) {
  std::ostringstream s;
  s << kAcmCacheFormat << ';' << kToolVersion << ";urdf=" << robot.urdf_sha256;
  // Every distinct mesh file with its scale, in a fixed order.
  std::set<std::string> meshes;
  for (const Link& link : robot.model.links()) {
    for (const Geometry& g : link.collision) {
      if (g.type == ShapeType::Mesh) {
        meshes.insert(g.mesh_path + '|' + exact(g.mesh_scale.x()) + ',' + exact(g.mesh_scale.y()) +
                      ',' + exact(g.mesh_scale.z()));
      }
    }
  }
  for (const std::string& m : meshes) {
    const std::string path = m.substr(0, m.find('|'));
    s << ";mesh=" << io::file_sha256(path) << m.substr(m.find('|'));
  }
  s << ";samples=" << options.samples << ";always_samples=" << options.always_samples
    << ";always_fraction=" << exact(options.always_fraction) << ";seed=" << options.seed
    << ";mesh_test=" << (options.mesh_test == MeshTest::Exact ? "exact" : "conservative");
  return io::sha256_hex(s.str());
}

AutomaticAcm automatic_acm(const Robot& robot, const CollisionModel& collision,
                           const std::filesystem::path& cache_dir,
                           const CollisionAnalysisOptions& options) {
  AutomaticAcm out;
  const RobotModel& model = robot.model;
  const AllowedCollisionMatrix adjacent = adjacent_links_matrix(model);
  std::filesystem::path file;
  if (!cache_dir.empty()) {
    file = cache_dir / "acm" / (automatic_acm_key(robot, options) + ".acm.yaml");
    std::error_code ec;
    if (std::filesystem::is_regular_file(file, ec)) {
      try {
        out.acm = io::load_acm(file, model);
        out.file = file;
        out.from_cache = true;
        out.analysed_pairs =
            out.acm.disabled.size() - std::min(out.acm.disabled.size(), adjacent.disabled.size());
        return out;
      } catch (const Error& e) {
        out.warning = std::string(e.what()) + "; computing the matrix again";
      }
    }
  }
  const auto t0 = std::chrono::steady_clock::now();
  AllowedCollisionMatrix start;
  start.link_count = model.links().size();
  out.acm = analyse_self_collisions(model, collision, start, options).acm;
  out.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  out.analysed_pairs =
      out.acm.disabled.size() - std::min(out.acm.disabled.size(), adjacent.disabled.size());
  if (!file.empty()) {
    try {
      std::error_code ec;
      std::filesystem::create_directories(file.parent_path(), ec);
      if (ec) {
        throw Error(file.parent_path().string() + ": cannot create the cache folder (" +
                    ec.message() + ")");
      }
      io::save_acm(file, out.acm, model, {options.samples, options.seed});
      out.file = file;
    } catch (const Error& e) {
      out.warning = std::string(e.what()) + "; the matrix is not cached";
    }
  }
  return out;
}

std::filesystem::path default_cache_dir() {
  const auto set = [](const char* name) -> const char* {
    const char* v = std::getenv(name);
    return v != nullptr && *v != '\0' ? v : nullptr;
  };
  if (const char* dir = set("REULEAUX_CACHE_DIR")) {
    return dir;
  }
  if (const char* dir = set("XDG_CACHE_HOME")) {
    return std::filesystem::path(dir) / "reuleaux";
  }
  if (const char* home = set("HOME")) {
    return std::filesystem::path(home) / ".cache" / "reuleaux";
  }
  return {};
}

}  // namespace reuleaux::pipeline
