// SPDX-License-Identifier: BSD-3-Clause
#include "reuleaux/io/map_file.hpp"

#include "reuleaux/core/error.hpp"
#include "reuleaux/core/sphere_sampling.hpp"
#include "reuleaux/io/atomic_file.hpp"

#include "hdf5_file.hpp"

#include <algorithm>
#include <array>
#include <cctype>
#include <cmath>
#include <cstdio>
#include <limits>
#include <map>
#include <numbers>
#include <numeric>
#include <sstream>

namespace reuleaux::io {
namespace {

using detail::Element;
using detail::File;
using detail::Storage;

constexpr const char* kPoses = "/Poses/poses_dataset";
constexpr const char* kSpheres = "/Spheres/sphere_dataset";
constexpr const char* kCapability = "/Capability/capability_dataset";
constexpr const char* kOurs = "/Reuleaux";
constexpr const char* kBuild = "/Reuleaux/build";
constexpr const char* kMap4dCells = "/Reuleaux/map4d_cells";
constexpr const char* kMap4dSplitCells = "/Reuleaux/map4d_split_cells";
constexpr const char* kMap4dSplitBits = "/Reuleaux/map4d_split_bits";
constexpr const char* kMap4dFineSubcells = "/Reuleaux/map4d_fine_subcells";
constexpr const char* kMap4dFineBits = "/Reuleaux/map4d_fine_bits";
constexpr std::uint32_t kFormatVersion = 1;

/// The rotation stored as (w, x, y, z) at `where`: finite and of unit norm (to 1e-3, as files
/// written in single precision hold it); anything else, a zero quaternion included, is refused.
Eigen::Quaterniond stored_rotation(double w, double x, double y, double z,
                                   const std::string& where) {
  const Eigen::Quaterniond q(w, x, y, z);
  if (!q.coeffs().allFinite() || !(std::abs(q.norm() - 1.0) < 1e-3)) {
    char text[160];
    std::snprintf(text, sizeof text, "(x y z w) = (%g, %g, %g, %g)", x, y, z, w);
    throw Error(where + " has orientation " + text + ", which is not a unit quaternion");
  }
  return q.normalized();
}

std::string kind_name(MapKind kind) {
  return kind == MapKind::Reachability ? "reachability" : "inverse_reachability";
}

std::string join_lines(const std::vector<std::string>& items) {
  std::string out;
  for (std::size_t i = 0; i < items.size(); ++i) {
    out += (i == 0 ? "" : "\n") + items[i];
  }
  return out;
}

std::vector<std::string> split_lines(const std::string& text) {
  std::vector<std::string> out;
  if (text.empty()) {
    return out;
  }
  std::istringstream s(text);
  for (std::string line; std::getline(s, line);) {
    out.push_back(line);
  }
  return out;
}

/// Writes an HDF5 file atomically (write_atomically): `write` fills the file.
template <typename Write>
void write_hdf5_atomically(const std::filesystem::path& path, std::size_t threads, Write&& write) {
  write_atomically(path, [&](const std::filesystem::path& tmp) {
    File f(tmp, detail::Mode::Create, path.string());
    f.set_threads(threads);
    write(f);
    f.close();
  });
}

/// Recorded evaluations as attributes of /Reuleaux: set names, seeds and exact-answer texts one
/// per line, and the confusion counts (TP, FP, TN, FN per set). Written only when there are
/// any, so files without an evaluation read as before.
void write_evaluations(File& f, const std::vector<MapEvaluationRecord>& records) {
  if (records.empty()) {
    return;
  }
  std::vector<std::string> sets;
  std::vector<std::string> exact;
  std::vector<std::uint64_t> counts;
  std::vector<std::uint64_t> seeds;
  for (const MapEvaluationRecord& r : records) {
    sets.push_back(r.pose_set);
    exact.push_back(r.exact);
    seeds.push_back(r.seed);
    const ConfusionCounts& c = r.counts;
    counts.insert(counts.end(),
                  {c.true_positive, c.false_positive, c.true_negative, c.false_negative});
  }
  f.write_attribute(kOurs, "evaluation_sets", join_lines(sets));
  f.write_attribute(kOurs, "evaluation_exact", join_lines(exact));
  f.write_attribute(kOurs, "evaluation_seeds", Element::UInt64, seeds.data(), seeds.size());
  f.write_attribute(kOurs, "evaluation_counts", Element::UInt64, counts.data(), counts.size());
}

std::vector<MapEvaluationRecord> read_evaluations(const File& f) {
  std::vector<MapEvaluationRecord> records;
  if (!f.has_attribute(kOurs, "evaluation_sets")) {
    return records;
  }
  const std::vector<std::string> sets =
      split_lines(f.read_string_attribute(kOurs, "evaluation_sets"));
  std::vector<std::string> exact = split_lines(f.read_string_attribute(kOurs, "evaluation_exact"));
  exact.resize(sets.size());
  std::vector<std::uint64_t> seeds(sets.size());
  std::vector<std::uint64_t> counts(4 * sets.size());
  f.read_attribute(kOurs, "evaluation_seeds", Element::UInt64, seeds.data(), seeds.size());
  f.read_attribute(kOurs, "evaluation_counts", Element::UInt64, counts.data(), counts.size());
  for (std::size_t i = 0; i < sets.size(); ++i) {
    MapEvaluationRecord& r = records.emplace_back();
    r.pose_set = sets[i];
    r.exact = exact[i];
    r.seed = seeds[i];
    r.counts = {counts[4 * i], counts[4 * i + 1], counts[4 * i + 2], counts[4 * i + 3]};
  }
  return records;
}

void write_metadata(File& f, const MapMetadata& m, const std::string& kind, double resolution) {
  f.write_attribute(kOurs, "format", "reuleaux");
  f.write_attribute(kOurs, "format_version", Element::UInt32, &kFormatVersion, 1);
  f.write_attribute(kOurs, "kind", kind);
  f.write_attribute(kOurs, "resolution", Element::Float64, &resolution, 1);
  f.write_attribute(kOurs, "robot_name", m.robot_name);
  f.write_attribute(kOurs, "urdf_sha256", m.urdf_sha256);
  f.write_attribute(kOurs, "base_link", m.base_link);
  f.write_attribute(kOurs, "tip_link", m.tip_link);
  const Eigen::Quaterniond q(m.T_tip_tool.linear());
  const Vector3 t = m.T_tip_tool.translation();
  const std::array<double, 7> tool{t.x(), t.y(), t.z(), q.x(), q.y(), q.z(), q.w()};
  f.write_attribute(kOurs, "tool_pose", Element::Float64, tool.data(), tool.size());
  f.write_attribute(kOurs, "joint_names", join_lines(m.joint_names));
  f.write_attribute(kOurs, "sampling", m.sampling);
  f.write_attribute(kOurs, "solver", m.solver);
  f.write_attribute(kOurs, "collision", m.collision);
  f.write_attribute(kOurs, "tool_version", m.tool_version);
  f.write_attribute(kOurs, "region", m.region);
  f.write_attribute(kOurs, "voxels_sampled", Element::UInt64, &m.voxels_sampled, 1);
  write_evaluations(f, m.evaluations);
  // In a group of its own, so that comparing two builds of one map can leave it out
  // (h5diff --exclude-path /Reuleaux/build).
  if (!m.process_layout.empty()) {
    f.create_group(kBuild);
    f.write_attribute(kBuild, "processes", m.process_layout);
  }
}

MapMetadata read_metadata(const File& f) {
  MapMetadata m;
  m.robot_name = f.read_string_attribute(kOurs, "robot_name");
  m.urdf_sha256 = f.read_string_attribute(kOurs, "urdf_sha256");
  m.base_link = f.read_string_attribute(kOurs, "base_link");
  m.tip_link = f.read_string_attribute(kOurs, "tip_link");
  std::array<double, 7> tool{};
  f.read_attribute(kOurs, "tool_pose", Element::Float64, tool.data(), tool.size());
  m.T_tip_tool = Pose::Identity();
  m.T_tip_tool.translation() = Vector3(tool[0], tool[1], tool[2]);
  m.T_tip_tool.linear() =
      stored_rotation(tool[6], tool[3], tool[4], tool[5], f.name() + ": attribute 'tool_pose'")
          .toRotationMatrix();
  m.joint_names = split_lines(f.read_string_attribute(kOurs, "joint_names"));
  m.sampling = f.read_string_attribute(kOurs, "sampling");
  m.solver = f.read_string_attribute(kOurs, "solver");
  m.collision = f.read_string_attribute(kOurs, "collision");
  m.tool_version = f.read_string_attribute(kOurs, "tool_version");
  m.region = f.read_string_attribute(kOurs, "region");
  f.read_attribute(kOurs, "voxels_sampled", Element::UInt64, &m.voxels_sampled, 1);
  m.evaluations = read_evaluations(f);
  if (f.exists(kBuild)) {
    m.process_layout = f.read_string_attribute(kBuild, "processes");
  }
  return m;
}

// `what` is "cannot save the map" or "the map is inconsistent" (on loading).
void check_consistent(const ReachabilityMap& map, const std::string& file,
                      const std::string& what) {
  std::uint64_t next = 0;
  for (std::size_t s = 0; s < map.spheres.size(); ++s) {
    const MapSphere& sphere = map.spheres[s];
    bool ok = sphere.first_pose == next && next + sphere.pose_count <= map.poses.size();
    for (std::uint64_t p = next; ok && p < next + sphere.pose_count; ++p) {
      ok = map.poses[p].sphere == s;
    }
    if (!ok) {
      throw Error(file + ": " + what + ": the poses of sphere " + std::to_string(s) +
                  " are not stored contiguously in sphere order");
    }
    next += sphere.pose_count;
  }
  if (next != map.poses.size()) {
    throw Error(file + ": " + what + ": " + std::to_string(map.poses.size() - next) +
                " poses belong to no sphere");
  }
  const auto n = static_cast<Eigen::Index>(map.poses.size());
  if (map.joint_solutions.cols() != 0 && map.joint_solutions.cols() != n) {
    throw Error(file + ": " + what + ": " + std::to_string(map.joint_solutions.cols()) +
                " joint solutions for " + std::to_string(n) + " poses");
  }
  if (!map.all_solution_first.empty() &&
      (map.all_solution_first.size() != map.poses.size() + 1 ||
       map.all_solution_first.back() != static_cast<std::uint64_t>(map.all_solutions.cols()))) {
    throw Error(file + ": " + what + ": all-solution offsets do not match the poses");
  }
  for (std::size_t p = 0; p + 1 < map.all_solution_first.size(); ++p) {
    if (map.all_solution_first[p] > map.all_solution_first[p + 1]) {
      throw Error(file + ": " + what + ": all-solution offsets of pose " + std::to_string(p) +
                  " decrease (" + std::to_string(map.all_solution_first[p]) + " then " +
                  std::to_string(map.all_solution_first[p + 1]) + ")");
    }
  }
  if (!(map.resolution_m > 0.0) || !std::isfinite(map.resolution_m)) {
    throw Error(file + ": " + what + ": resolution " + std::to_string(map.resolution_m) +
                " m is not a positive number");
  }
  for (std::size_t s = 0; s < map.spheres.size(); ++s) {
    const MapSphere& sphere = map.spheres[s];
    if (!sphere.centre.allFinite()) {
      throw Error(file + ": " + what + ": sphere " + std::to_string(s) +
                  " has a non-finite centre");
    }
    // D = 100 R / N: a forward map cannot reach more poses than it sampled.
    if (map.kind == MapKind::Reachability && sphere.reachable > sphere.sampled) {
      throw Error(file + ": " + what + ": sphere " + std::to_string(s) +
                  " has R = " + std::to_string(sphere.reachable) + " reachable of N = " +
                  std::to_string(sphere.sampled) + " sampled poses (D = 100 R / N > 100)");
    }
  }
  for (std::size_t p = 0; p < map.poses.size(); ++p) {
    const MapPose& pose = map.poses[p];
    if (!pose.position.allFinite() || !pose.orientation.coeffs().allFinite() ||
        !(std::abs(pose.orientation.norm() - 1.0) < 1e-3)) {
      throw Error(file + ": " + what + ": pose " + std::to_string(p) +
                  " has a non-finite position or an orientation that is not a unit quaternion");
    }
  }
  if (map.joint_solutions.cols() != 0 && !map.joint_solutions.allFinite()) {
    throw Error(file + ": " + what + ": the joint solutions hold non-finite values");
  }
}

/// Column-major dof x n matrix -> row-major n x dof table (the same bytes, as Eigen stores
/// columns contiguously).
std::vector<double> columns(const Eigen::MatrixXd& m) { return {m.data(), m.data() + m.size()}; }

void write_map(File& f, const ReachabilityMap& map) {
  const std::size_t n = map.poses.size();
  const std::size_t m = map.spheres.size();
  // The original layout. Centres are written as float in both datasets so that readers can
  // match a pose to its sphere by exact comparison.
  std::vector<float> pose_rows(n * 10);
  for (std::size_t p = 0; p < n; ++p) {
    const MapPose& pose = map.poses[p];
    const Vector3& c = map.spheres[pose.sphere].centre;
    const Eigen::Quaterniond& q = pose.orientation;
    const std::array<double, 10> row{
        c.x(), c.y(), c.z(), pose.position.x(), pose.position.y(), pose.position.z(), q.x(),
        q.y(), q.z(), q.w()};
    std::transform(row.begin(), row.end(), pose_rows.begin() + static_cast<std::ptrdiff_t>(p * 10),
                   [](double v) { return static_cast<float>(v); });
  }
  std::vector<double> sphere_rows(m * 4);
  for (std::size_t s = 0; s < m; ++s) {
    const MapSphere& sphere = map.spheres[s];
    for (int a = 0; a < 3; ++a) {
      sphere_rows[s * 4 + static_cast<std::size_t>(a)] =
          static_cast<double>(static_cast<float>(sphere.centre[a]));
    }
    sphere_rows[s * 4 + 3] = sphere.reachability_index();
  }
  f.create_group("/Poses");
  f.write(kPoses, Element::Float32, n, 10, pose_rows.data(), Storage::ChunkedHalf);
  f.create_group("/Spheres");
  f.write(kSpheres, Element::Float64, m, 4, sphere_rows.data(), Storage::Contiguous);
  const auto resolution = static_cast<float>(map.resolution_m);
  f.write_attribute(kSpheres, "Resolution", Element::Float32, &resolution, 1);

  // Our data, full precision.
  f.create_group(kOurs);
  write_metadata(f, map.metadata, kind_name(map.kind), map.resolution_m);
  std::vector<double> centres(m * 3);
  std::vector<std::uint32_t> counts(m * 3);
  for (std::size_t s = 0; s < m; ++s) {
    const MapSphere& sphere = map.spheres[s];
    for (int a = 0; a < 3; ++a) {
      centres[s * 3 + static_cast<std::size_t>(a)] = sphere.centre[a];
    }
    counts[s * 3] = sphere.sampled;
    counts[s * 3 + 1] = sphere.reachable;
    counts[s * 3 + 2] = sphere.pose_count;
  }
  f.write("/Reuleaux/sphere_centre", Element::Float64, m, 3, centres.data(), Storage::Compressed);
  f.write("/Reuleaux/sphere_counts", Element::UInt32, m, 3, counts.data(), Storage::Compressed);
  std::vector<std::uint32_t> sphere_of(n);
  std::vector<std::uint32_t> sample(n);
  std::vector<std::uint16_t> solutions(n);
  std::vector<float> manipulability(n);
  std::vector<double> position(n * 3);
  std::vector<double> orientation(n * 4);
  for (std::size_t p = 0; p < n; ++p) {
    const MapPose& pose = map.poses[p];
    sphere_of[p] = pose.sphere;
    sample[p] = pose.sample;
    solutions[p] = pose.solution_count;
    manipulability[p] = pose.manipulability;
    for (int a = 0; a < 3; ++a) {
      position[p * 3 + static_cast<std::size_t>(a)] = pose.position[a];
    }
    const auto& q = pose.orientation.coeffs();  // x, y, z, w
    for (int a = 0; a < 4; ++a) {
      orientation[p * 4 + static_cast<std::size_t>(a)] = q[a];
    }
  }
  f.write("/Reuleaux/pose_sphere", Element::UInt32, n, 1, sphere_of.data(), Storage::Compressed);
  f.write("/Reuleaux/pose_sample", Element::UInt32, n, 1, sample.data(), Storage::Compressed);
  f.write("/Reuleaux/pose_solution_count", Element::UInt16, n, 1, solutions.data(),
          Storage::Compressed);
  f.write("/Reuleaux/pose_manipulability", Element::Float32, n, 1, manipulability.data(),
          Storage::Compressed);
  f.write("/Reuleaux/pose_position", Element::Float64, n, 3, position.data(), Storage::Compressed);
  f.write("/Reuleaux/pose_orientation", Element::Float64, n, 4, orientation.data(),
          Storage::Compressed);
  if (map.joint_solutions.cols() > 0 && map.joint_solutions.rows() > 0) {
    const std::vector<double> q = columns(map.joint_solutions);
    f.write("/Reuleaux/joint_solution", Element::Float64, n,
            static_cast<std::size_t>(map.joint_solutions.rows()), q.data(), Storage::Compressed);
  }
  if (!map.all_solution_first.empty() && map.all_solutions.rows() > 0) {
    const std::vector<double> q = columns(map.all_solutions);
    f.write("/Reuleaux/all_solutions", Element::Float64,
            static_cast<std::size_t>(map.all_solutions.cols()),
            static_cast<std::size_t>(map.all_solutions.rows()), q.data(), Storage::Compressed);
    f.write("/Reuleaux/all_solutions_first", Element::UInt64, map.all_solution_first.size(), 1,
            map.all_solution_first.data(), Storage::Compressed);
  }
}

/// Reads a dataset that must have `rows` rows and `cols` columns.
template <typename T>
std::vector<T> read_table(const File& f, const std::string& name, Element e, std::size_t rows,
                          std::size_t cols) {
  const auto [r, c] = f.shape(name);
  if (r != rows || c != cols) {
    throw Error(f.name() + ": dataset " + name + " is " + std::to_string(r) + " x " +
                std::to_string(c) + ", expected " + std::to_string(rows) + " x " +
                std::to_string(cols));
  }
  std::vector<T> out;
  f.read(name, e, out);
  return out;
}

Eigen::MatrixXd matrix_of(const std::vector<double>& v, std::size_t rows, std::size_t cols) {
  Eigen::MatrixXd m(static_cast<Eigen::Index>(rows), static_cast<Eigen::Index>(cols));
  std::copy(v.begin(), v.end(), m.data());
  return m;
}

ReachabilityMap read_ours(const File& f, std::size_t n, std::size_t m) {
  ReachabilityMap map;
  const std::string kind = f.read_string_attribute(kOurs, "kind");
  if (kind != "reachability" && kind != "inverse_reachability") {
    throw Error(f.name() + ": holds a " + kind + " map, not a (inverse) reachability map");
  }
  map.kind = kind == "reachability" ? MapKind::Reachability : MapKind::InverseReachability;
  f.read_attribute(kOurs, "resolution", Element::Float64, &map.resolution_m, 1);
  map.metadata = read_metadata(f);
  const auto centres = read_table<double>(f, "/Reuleaux/sphere_centre", Element::Float64, m, 3);
  const auto counts =
      read_table<std::uint32_t>(f, "/Reuleaux/sphere_counts", Element::UInt32, m, 3);
  map.spheres.resize(m);
  std::uint64_t first = 0;
  for (std::size_t s = 0; s < m; ++s) {
    MapSphere& sphere = map.spheres[s];
    sphere.centre = Vector3(centres[s * 3], centres[s * 3 + 1], centres[s * 3 + 2]);
    sphere.sampled = counts[s * 3];
    sphere.reachable = counts[s * 3 + 1];
    sphere.pose_count = counts[s * 3 + 2];
    sphere.first_pose = first;
    first += sphere.pose_count;
  }
  if (first != n) {
    throw Error(f.name() + ": sphere pose counts add up to " + std::to_string(first) + ", but " +
                kPoses + " has " + std::to_string(n) + " rows");
  }
  const auto sphere_of =
      read_table<std::uint32_t>(f, "/Reuleaux/pose_sphere", Element::UInt32, n, 1);
  const auto sample = read_table<std::uint32_t>(f, "/Reuleaux/pose_sample", Element::UInt32, n, 1);
  const auto solutions =
      read_table<std::uint16_t>(f, "/Reuleaux/pose_solution_count", Element::UInt16, n, 1);
  const auto manipulability =
      read_table<float>(f, "/Reuleaux/pose_manipulability", Element::Float32, n, 1);
  const auto position = read_table<double>(f, "/Reuleaux/pose_position", Element::Float64, n, 3);
  const auto orientation =
      read_table<double>(f, "/Reuleaux/pose_orientation", Element::Float64, n, 4);
  map.poses.resize(n);
  for (std::size_t s = 0; s < m; ++s) {
    const MapSphere& sphere = map.spheres[s];
    for (std::uint64_t p = sphere.first_pose; p < sphere.first_pose + sphere.pose_count; ++p) {
      if (sphere_of[p] != s) {
        throw Error(f.name() + ": pose " + std::to_string(p) + " names sphere " +
                    std::to_string(sphere_of[p]) + " but is stored with sphere " +
                    std::to_string(s));
      }
    }
  }
  for (std::size_t p = 0; p < n; ++p) {
    MapPose& pose = map.poses[p];
    pose.sphere = sphere_of[p];
    pose.sample = sample[p];
    pose.solution_count = solutions[p];
    pose.manipulability = manipulability[p];
    pose.position = Vector3(position[p * 3], position[p * 3 + 1], position[p * 3 + 2]);
    pose.orientation = Eigen::Quaterniond(orientation[p * 4 + 3], orientation[p * 4],
                                          orientation[p * 4 + 1], orientation[p * 4 + 2]);
  }
  const std::size_t dof = map.metadata.joint_names.size();
  if (f.exists("/Reuleaux/joint_solution")) {
    const auto [rows, cols] = f.shape("/Reuleaux/joint_solution");
    if (cols != dof) {
      throw Error(f.name() + ": /Reuleaux/joint_solution has " + std::to_string(cols) +
                  " columns for a robot of " + std::to_string(dof) + " joints");
    }
    const auto q = read_table<double>(f, "/Reuleaux/joint_solution", Element::Float64, n, cols);
    (void)rows;
    map.joint_solutions = matrix_of(q, cols, n);
  } else {
    map.joint_solutions.resize(static_cast<Eigen::Index>(dof), 0);
  }
  if (f.exists("/Reuleaux/all_solutions")) {
    const auto [rows, cols] = f.shape("/Reuleaux/all_solutions");
    if (cols != dof) {
      throw Error(f.name() + ": /Reuleaux/all_solutions has " + std::to_string(cols) +
                  " columns for a robot of " + std::to_string(dof) + " joints");
    }
    const auto q = read_table<double>(f, "/Reuleaux/all_solutions", Element::Float64, rows, cols);
    map.all_solutions = matrix_of(q, cols, rows);
    map.all_solution_first =
        read_table<std::uint64_t>(f, "/Reuleaux/all_solutions_first", Element::UInt64, n + 1, 1);
    if (map.all_solution_first.back() != rows) {
      throw Error(f.name() + ": /Reuleaux/all_solutions_first does not match all_solutions");
    }
  }
  return map;
}

bool name_says_inverse(const std::filesystem::path& path) {
  std::string name = path.filename().string();
  std::transform(name.begin(), name.end(), name.begin(),
                 [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  return name.find("inv") != std::string::npos;
}

ReachabilityMap read_original(const File& f, const std::filesystem::path& path, std::size_t n,
                              std::size_t m) {
  ReachabilityMap map;
  map.kind = name_says_inverse(path) ? MapKind::InverseReachability : MapKind::Reachability;
  float resolution = 0.0F;
  f.read_attribute(kSpheres, "Resolution", Element::Float32, &resolution, 1);
  map.resolution_m = static_cast<double>(resolution);
  // Poses may be float (the original creator) or double (its sampled maps); read as double,
  // match centres in float as the original readers do.
  const auto pose_rows = read_table<double>(f, kPoses, Element::Float64, n, 10);
  const auto sphere_rows = read_table<double>(f, kSpheres, Element::Float64, m, 4);
  std::map<std::array<float, 3>, std::uint32_t> sphere_index;
  map.spheres.resize(m);
  for (std::size_t s = 0; s < m; ++s) {
    const std::array<float, 3> key{static_cast<float>(sphere_rows[s * 4]),
                                   static_cast<float>(sphere_rows[s * 4 + 1]),
                                   static_cast<float>(sphere_rows[s * 4 + 2])};
    if (!sphere_index.emplace(key, static_cast<std::uint32_t>(s)).second) {
      throw Error(f.name() + ": sphere " + std::to_string(s) +
                  " repeats the centre of an earlier " + "sphere in " + kSpheres);
    }
    map.spheres[s].centre =
        Vector3(sphere_rows[s * 4], sphere_rows[s * 4 + 1], sphere_rows[s * 4 + 2]);
  }
  for (std::size_t i = 0; i < pose_rows.size(); ++i) {
    if (!std::isfinite(pose_rows[i])) {
      throw Error(f.name() + ": pose row " + std::to_string(i / 10) + " of " + kPoses +
                  " has a non-finite value in column " + std::to_string(i % 10));
    }
  }
  for (std::size_t i = 0; i < sphere_rows.size(); ++i) {
    if (!std::isfinite(sphere_rows[i])) {
      throw Error(f.name() + ": sphere row " + std::to_string(i / 4) + " of " + kSpheres +
                  " has a non-finite value in column " + std::to_string(i % 4));
    }
  }
  std::vector<std::uint32_t> sphere_of(n);
  for (std::size_t p = 0; p < n; ++p) {
    const std::array<float, 3> key{static_cast<float>(pose_rows[p * 10]),
                                   static_cast<float>(pose_rows[p * 10 + 1]),
                                   static_cast<float>(pose_rows[p * 10 + 2])};
    const auto it = sphere_index.find(key);
    if (it == sphere_index.end()) {
      throw Error(f.name() + ": pose row " + std::to_string(p) + " has centre (" +
                  std::to_string(key[0]) + ", " + std::to_string(key[1]) + ", " +
                  std::to_string(key[2]) + ") that matches no row of " + kSpheres);
    }
    sphere_of[p] = it->second;
  }
  std::vector<std::size_t> order(n);
  std::iota(order.begin(), order.end(), std::size_t{0});
  std::stable_sort(order.begin(), order.end(),
                   [&](std::size_t a, std::size_t b) { return sphere_of[a] < sphere_of[b]; });

  const SphereOffsets reuleaux50 = sphere_offsets(SphereSampling{});
  bool all_match = map.kind == MapKind::Reachability && n > 0;
  map.poses.resize(n);
  for (std::size_t i = 0; i < n; ++i) {
    const std::size_t p = order[i];
    const double* row = &pose_rows[p * 10];
    MapPose& pose = map.poses[i];
    pose.sphere = sphere_of[p];
    pose.position = Vector3(row[3], row[4], row[5]);
    pose.orientation = stored_rotation(row[9], row[6], row[7], row[8],
                                       f.name() + ": pose row " + std::to_string(p));
    // Recover the sample index when the pose is one of the 50 original samples.
    double best = -1.0;
    for (std::size_t k = 0; k < reuleaux50.orientation.size(); ++k) {
      const double dot = std::abs(reuleaux50.orientation[k].dot(pose.orientation));
      if (dot > best) {
        best = dot;
        pose.sample = static_cast<std::uint32_t>(k);
      }
    }
    all_match = all_match && best > std::cos(1e-3);
    map.spheres[pose.sphere].pose_count++;
  }
  std::uint64_t first = 0;
  for (std::size_t s = 0; s < m; ++s) {
    MapSphere& sphere = map.spheres[s];
    sphere.first_pose = first;
    first += sphere.pose_count;
    sphere.reachable = sphere.pose_count;
    const double ri = sphere_rows[s * 4 + 3];
    if (!std::isfinite(ri) || ri < 0.0 || (ri > 100.0 && map.kind == MapKind::Reachability)) {
      throw Error(f.name() + ": sphere " + std::to_string(s) + " of " + kSpheres +
                  " has reachability index D = " + std::to_string(ri) +
                  " (expected 0 to 100 percent)");
    }
    // N = 100 R / D, bounded: D >= 100 R / 2^32 or the sphere's N does not fit its counter.
    const double sampled = ri > 0.0 ? 100.0 * sphere.pose_count / ri : sphere.pose_count;
    if (!(sampled <= static_cast<double>(std::numeric_limits<std::uint32_t>::max()))) {
      throw Error(f.name() + ": sphere " + std::to_string(s) + " of " + kSpheres +
                  " has D = " + std::to_string(ri) + " for " + std::to_string(sphere.pose_count) +
                  " poses, which gives an impossible number of samples");
    }
    sphere.sampled = static_cast<std::uint32_t>(std::lround(sampled));
  }
  if (!all_match) {
    for (MapPose& pose : map.poses) {
      pose.sample = 0;
    }
  } else {
    map.metadata.sampling = "reuleaux50";
  }
  map.metadata.tool_version = "original Reuleaux file";
  return map;
}

}  // namespace

void save_map(const ReachabilityMap& map, const std::filesystem::path& path, std::size_t threads) {
  check_consistent(map, path.string(), "cannot save the map");
  write_hdf5_atomically(path, threads, [&](File& f) { write_map(f, map); });
}

ReachabilityMap load_map(const std::filesystem::path& path) {
  const File f(path, detail::Mode::Read, path.string());
  if (!f.exists(kSpheres) || !f.exists(kPoses)) {
    if (f.exists(kCapability)) {
      throw Error(path.string() + ": is a capability map, not a reachability map");
    }
    if (f.exists(kMap4dCells)) {
      throw Error(path.string() +
                  ": is a 4-D map (map create --type 4d), which this command does not read");
    }
    throw Error(path.string() + ": not a Reuleaux map file (no " + std::string(kSpheres) + " and " +
                kPoses + ")");
  }
  const auto [n, pose_cols] = f.shape(kPoses);
  const auto [m, sphere_cols] = f.shape(kSpheres);
  if (pose_cols != 10 || sphere_cols != 4) {
    throw Error(path.string() + ": " + kPoses + " must have 10 columns and " + kSpheres +
                " 4, got " + std::to_string(pose_cols) + " and " + std::to_string(sphere_cols));
  }
  ReachabilityMap map =
      f.has_attribute(kOurs, "kind") ? read_ours(f, n, m) : read_original(f, path, n, m);
  check_consistent(map, path.string(), "the map is inconsistent");
  return map;
}

void save_capability_map(const CapabilityMap& map, const std::filesystem::path& path,
                         std::size_t threads) {
  write_hdf5_atomically(path, threads, [&](File& f) {
    const std::size_t k = map.shapes.size();
    std::vector<double> rows(k * 10);
    std::vector<double> axis(k * 3);
    std::vector<double> angle(k);
    std::vector<std::uint32_t> counts(k * 3);
    for (std::size_t i = 0; i < k; ++i) {
      const CapabilityShape& s = map.shapes[i];
      const bool cone = s.type == CapabilityType::Cone;
      const Eigen::Quaterniond q =
          cone ? Eigen::Quaterniond::FromTwoVectors(Vector3::UnitX(), s.axis)
               : Eigen::Quaterniond::Identity();
      const std::array<double, 10> row{static_cast<double>(s.type),
                                       s.reachability_index,
                                       cone ? original_cone_alpha(s.half_angle_rad) : 0.0,
                                       s.centre.x(),
                                       s.centre.y(),
                                       s.centre.z(),
                                       q.x(),
                                       q.y(),
                                       q.z(),
                                       q.w()};
      std::copy(row.begin(), row.end(), rows.begin() + static_cast<std::ptrdiff_t>(i * 10));
      for (int a = 0; a < 3; ++a) {
        axis[i * 3 + static_cast<std::size_t>(a)] = s.axis[a];
      }
      angle[i] = s.half_angle_rad;
      counts[i * 3] = s.directions;
      counts[i * 3 + 1] = s.reachable_directions;
      counts[i * 3 + 2] = s.misclassified;
    }
    f.create_group("/Capability");
    f.write(kCapability, Element::Float64, k, 10, rows.data(), Storage::Contiguous);
    const auto resolution = static_cast<float>(map.resolution_m);
    f.write_attribute(kCapability, "Resolution", Element::Float32, &resolution, 1);
    f.create_group(kOurs);
    write_metadata(f, map.metadata, "capability", map.resolution_m);
    f.write("/Reuleaux/capability_axis", Element::Float64, k, 3, axis.data(), Storage::Compressed);
    f.write("/Reuleaux/capability_half_angle", Element::Float64, k, 1, angle.data(),
            Storage::Compressed);
    f.write("/Reuleaux/capability_counts", Element::UInt32, k, 3, counts.data(),
            Storage::Compressed);
  });
}

bool is_capability_file(const std::filesystem::path& path) {
  const File f(path, detail::Mode::Read, path.string());
  return f.exists(kCapability);
}

CapabilityMap load_capability_map(const std::filesystem::path& path) {
  const File f(path, detail::Mode::Read, path.string());
  if (!f.exists(kCapability)) {
    throw Error(path.string() + ": not a capability map (no " + std::string(kCapability) + ")");
  }
  const auto [k, cols] = f.shape(kCapability);
  const auto rows = read_table<double>(f, kCapability, Element::Float64, k, 10);
  (void)cols;
  CapabilityMap map;
  float resolution = 0.0F;
  f.read_attribute(kCapability, "Resolution", Element::Float32, &resolution, 1);
  map.resolution_m = static_cast<double>(resolution);
  const bool ours = f.has_attribute(kOurs, "kind");
  std::vector<double> axis;
  std::vector<double> angle;
  std::vector<std::uint32_t> counts;
  if (ours) {
    f.read_attribute(kOurs, "resolution", Element::Float64, &map.resolution_m, 1);
    map.metadata = read_metadata(f);
    axis = read_table<double>(f, "/Reuleaux/capability_axis", Element::Float64, k, 3);
    angle = read_table<double>(f, "/Reuleaux/capability_half_angle", Element::Float64, k, 1);
    counts = read_table<std::uint32_t>(f, "/Reuleaux/capability_counts", Element::UInt32, k, 3);
  }
  if (!(map.resolution_m > 0.0) || !std::isfinite(map.resolution_m)) {
    throw Error(path.string() + ": capability map resolution " + std::to_string(map.resolution_m) +
                " m is not a positive number");
  }
  map.shapes.resize(k);
  for (std::size_t i = 0; i < k; ++i) {
    const double* row = &rows[i * 10];
    CapabilityShape& s = map.shapes[i];
    for (int c = 0; c < 10; ++c) {
      if (!std::isfinite(row[c])) {
        throw Error(path.string() + ": capability row " + std::to_string(i) + " column " +
                    std::to_string(c) + " is not finite");
      }
    }
    if (ours && (!std::isfinite(angle[i]) || !std::isfinite(axis[i * 3]) ||
                 !std::isfinite(axis[i * 3 + 1]) || !std::isfinite(axis[i * 3 + 2]))) {
      throw Error(path.string() + ": capability shape " + std::to_string(i) +
                  " has a non-finite axis or half angle");
    }
    const int type = static_cast<int>(std::lround(row[0]));
    if (type != 1 && type != 2) {
      throw Error(path.string() + ": capability row " + std::to_string(i) + " has type " +
                  std::to_string(row[0]) + " (expected 1 = cone or 2 = sphere)");
    }
    s.type = type == 1 ? CapabilityType::Cone : CapabilityType::Sphere;
    s.reachability_index = row[1];
    s.centre = Vector3(row[3], row[4], row[5]);
    if (ours) {
      s.axis = Vector3(axis[i * 3], axis[i * 3 + 1], axis[i * 3 + 2]);
      s.half_angle_rad = angle[i];
      s.directions = counts[i * 3];
      s.reachable_directions = counts[i * 3 + 1];
      s.misclassified = counts[i * 3 + 2];
    } else if (s.type == CapabilityType::Cone) {
      s.axis = stored_rotation(row[9], row[6], row[7], row[8],
                               path.string() + ": capability row " + std::to_string(i)) *
               Vector3::UnitX();
      s.half_angle_rad = half_angle_from_alpha(row[2]);
    } else {
      s.half_angle_rad = std::numbers::pi;
    }
  }
  return map;
}

namespace {

/// The most cells a 4-D map file may declare (16 GiB of masks).
constexpr std::uint64_t kMaxMap4dCells = std::uint64_t{1} << 32U;

void check_map4d(const ReachabilityMap4d& map, const std::string& file, const std::string& what) {
  const Map4dGrid& g = map.grid;
  const Map4dSymmetry& s = map.symmetry;
  const auto fail = [&](const std::string& why) { throw Error(file + ": " + what + ": " + why); };
  if (!std::isfinite(g.position_step_m) || !(g.position_step_m > 0.0) ||
      !std::isfinite(g.z_min_m) || !std::isfinite(g.planar_radius_m) ||
      !(g.planar_radius_m > 0.0)) {
    fail("the grid's step, height or radius is not finite and positive (step " +
         std::to_string(g.position_step_m) + " m, radius " + std::to_string(g.planar_radius_m) +
         " m)");
  }
  const std::uint64_t limit = 1'000'000;
  if (g.z_cells == 0 || g.planar_cells == 0 || g.tilt_cells == 0 || g.roll_cells == 0 ||
      g.z_cells > limit || g.planar_cells > limit || g.tilt_cells > limit || g.roll_cells > limit ||
      g.joint1_bins == 0 || g.joint1_bins > kMaxJoint1Bins) {
    fail("grid cell counts out of range (z " + std::to_string(g.z_cells) + ", planar " +
         std::to_string(g.planar_cells) + ", tilt " + std::to_string(g.tilt_cells) + ", roll " +
         std::to_string(g.roll_cells) + ", joint-1 bins " + std::to_string(g.joint1_bins) + ")");
  }
  const double cells = static_cast<double>(g.z_cells) * g.planar_cells * g.planar_cells *
                       g.tilt_cells * g.roll_cells;
  if (cells > static_cast<double>(kMaxMap4dCells)) {
    fail("the grid declares " + std::to_string(cells) + " cells, more than a map may hold");
  }
  if (map.cells.size() != g.cell_count()) {
    fail("it holds " + std::to_string(map.cells.size()) + " cells, its grid " +
         std::to_string(g.cell_count()));
  }
  if (!s.axis_point.allFinite() || (s.axis_sign != 1.0 && s.axis_sign != -1.0) ||
      !std::isfinite(s.joint1_lower) || !std::isfinite(s.joint1_upper) ||
      !(s.joint1_lower <= s.joint1_upper) || !s.tool_axis.allFinite() ||
      !(std::abs(s.tool_axis.norm() - 1.0) < 1e-6) || !s.roll_reference.allFinite() ||
      !(std::abs(s.roll_reference.norm() - 1.0) < 1e-6)) {
    fail("its symmetry (axis point, sign, first-joint limits, tool axis) is not valid");
  }
  if (map.split_cells.size() != map.split_bits.size()) {
    fail("it lists " + std::to_string(map.split_cells.size()) + " split cells but " +
         std::to_string(map.split_bits.size()) + " sub-cell masks");
  }
  const std::uint32_t subcells = map4d_subcells_per_cell(g);
  const std::uint32_t all_subcells = map4d_all_subcells(g);
  for (std::size_t i = 0; i < map.split_cells.size(); ++i) {
    const std::uint64_t c = map.split_cells[i];
    if (c >= map.cells.size() || (i > 0 && c <= map.split_cells[i - 1])) {
      fail("split cell " + std::to_string(i) + " is cell " + std::to_string(c) +
           ", not ascending within the grid's " + std::to_string(map.cells.size()) + " cells");
    }
    if (map.split_bits[i] == 0 || (map.split_bits[i] & ~all_subcells) != 0 || map.cells[c] == 0) {
      fail("split cell " + std::to_string(c) + " has sub-cell mask " +
           std::to_string(map.split_bits[i]) + " and mask " + std::to_string(map.cells[c]) +
           " (both must be non-zero, the sub-cells within " + std::to_string(subcells) + ")");
    }
  }
  if (map.fine_subcells.size() != map.fine_bits.size()) {
    fail("it lists " + std::to_string(map.fine_subcells.size()) + " finer split sub-cells but " +
         std::to_string(map.fine_bits.size()) + " finer sub-cell masks");
  }
  for (std::size_t i = 0; i < map.fine_subcells.size(); ++i) {
    const std::uint64_t key = map.fine_subcells[i];
    const std::uint64_t c = key / 32U;
    const auto sub = static_cast<std::uint32_t>(key % 32U);
    const auto at = std::lower_bound(map.split_cells.begin(), map.split_cells.end(), c);
    if ((i > 0 && key <= map.fine_subcells[i - 1]) || at == map.split_cells.end() || *at != c ||
        ((map.split_bits[static_cast<std::size_t>(at - map.split_cells.begin())] >> sub) & 1U) ==
            0) {
      fail("finer split " + std::to_string(i) + " is sub-cell " + std::to_string(sub) +
           " of cell " + std::to_string(c) +
           ", not ascending or not a reachable sub-cell of a split cell");
    }
    if (map.fine_bits[i] == 0 || (map.fine_bits[i] & ~all_subcells) != 0) {
      fail("sub-cell " + std::to_string(sub) + " of cell " + std::to_string(c) +
           " has finer sub-cell mask " + std::to_string(map.fine_bits[i]) +
           " (it must be non-zero, the finer sub-cells within " + std::to_string(subcells) + ")");
    }
  }
  if (g.joint1_bins < kMaxJoint1Bins) {
    const std::uint32_t allowed = (std::uint32_t{1} << g.joint1_bins) - 1U;
    for (std::size_t i = 0; i < map.cells.size(); ++i) {
      if ((map.cells[i] & ~allowed) != 0) {
        fail("cell " + std::to_string(i) + " has mask " + std::to_string(map.cells[i]) +
             ", with bits beyond its " + std::to_string(g.joint1_bins) + " joint-1 bins");
      }
    }
  }
}

}  // namespace

void save_map4d(const ReachabilityMap4d& map, const std::filesystem::path& path,
                std::size_t threads) {
  check_map4d(map, path.string(), "cannot save the 4-D map");
  write_hdf5_atomically(path, threads, [&](File& f) {
    f.create_group(kOurs);
    write_metadata(f, map.metadata, "reachability_4d", map.grid.position_step_m);
    const Map4dGrid& g = map.grid;
    const std::array<double, 3> extent{g.position_step_m, g.z_min_m, g.planar_radius_m};
    const std::array<std::uint32_t, 5> counts{g.z_cells, g.planar_cells, g.tilt_cells, g.roll_cells,
                                              g.joint1_bins};
    f.write_attribute(kOurs, "map4d_extent", Element::Float64, extent.data(), extent.size());
    f.write_attribute(kOurs, "map4d_cells_zxyt_roll_bins", Element::UInt32, counts.data(),
                      counts.size());
    const Map4dSymmetry& s = map.symmetry;
    const std::array<double, 13> symmetry{
        s.axis_point.x(),       s.axis_point.y(),     s.axis_point.z(),     s.axis_sign,
        s.joint1_lower,         s.joint1_upper,       s.tool_axis.x(),      s.tool_axis.y(),
        s.tool_axis.z(),        s.roll_reference.x(), s.roll_reference.y(), s.roll_reference.z(),
        s.free_roll ? 1.0 : 0.0};
    f.write_attribute(kOurs, "map4d_symmetry", Element::Float64, symmetry.data(), symmetry.size());
    const std::array<std::uint64_t, 2> sampled{map.configurations_sampled, map.seed};
    f.write_attribute(kOurs, "map4d_configurations_seed", Element::UInt64, sampled.data(),
                      sampled.size());
    f.write(kMap4dCells, Element::UInt32, map.cells.size(), 1, map.cells.data(),
            Storage::Compressed);
    if (!map.split_cells.empty()) {
      f.write(kMap4dSplitCells, Element::UInt64, map.split_cells.size(), 1, map.split_cells.data(),
              Storage::Compressed);
      f.write(kMap4dSplitBits, Element::UInt32, map.split_bits.size(), 1, map.split_bits.data(),
              Storage::Compressed);
    }
    if (!map.fine_subcells.empty()) {
      f.write(kMap4dFineSubcells, Element::UInt64, map.fine_subcells.size(), 1,
              map.fine_subcells.data(), Storage::Compressed);
      f.write(kMap4dFineBits, Element::UInt32, map.fine_bits.size(), 1, map.fine_bits.data(),
              Storage::Compressed);
    }
  });
}

bool is_map4d_file(const std::filesystem::path& path) {
  const File f(path, detail::Mode::Read, path.string());
  return f.exists(kMap4dCells);
}

ReachabilityMap4d load_map4d(const std::filesystem::path& path) {
  const File f(path, detail::Mode::Read, path.string());
  if (!f.exists(kMap4dCells)) {
    throw Error(path.string() + ": not a 4-D map file (no " + std::string(kMap4dCells) + ")");
  }
  ReachabilityMap4d map;
  map.metadata = read_metadata(f);
  std::array<double, 3> extent{};
  std::array<std::uint32_t, 5> counts{};
  std::array<double, 13> symmetry{};
  std::array<std::uint64_t, 2> sampled{};
  f.read_attribute(kOurs, "map4d_extent", Element::Float64, extent.data(), extent.size());
  f.read_attribute(kOurs, "map4d_cells_zxyt_roll_bins", Element::UInt32, counts.data(),
                   counts.size());
  f.read_attribute(kOurs, "map4d_symmetry", Element::Float64, symmetry.data(), symmetry.size());
  f.read_attribute(kOurs, "map4d_configurations_seed", Element::UInt64, sampled.data(),
                   sampled.size());
  Map4dGrid& g = map.grid;
  g.position_step_m = extent[0];
  g.z_min_m = extent[1];
  g.planar_radius_m = extent[2];
  g.z_cells = counts[0];
  g.planar_cells = counts[1];
  g.tilt_cells = counts[2];
  g.roll_cells = counts[3];
  g.joint1_bins = counts[4];
  Map4dSymmetry& s = map.symmetry;
  s.axis_point = Vector3(symmetry[0], symmetry[1], symmetry[2]);
  s.axis_sign = symmetry[3];
  s.joint1_lower = symmetry[4];
  s.joint1_upper = symmetry[5];
  s.tool_axis = Vector3(symmetry[6], symmetry[7], symmetry[8]);
  s.roll_reference = Vector3(symmetry[9], symmetry[10], symmetry[11]);
  s.free_roll = symmetry[12] != 0.0;
  map.configurations_sampled = sampled[0];
  map.seed = sampled[1];
  // The declared grid is checked before the cells are read, so that a small file cannot make
  // the reader allocate for a grid it does not hold.
  map.cells.clear();
  const auto [rows, cols] = f.shape(kMap4dCells);
  if (cols != 1 || rows != g.cell_count()) {
    throw Error(path.string() + ": " + kMap4dCells + " has " + std::to_string(rows) + " x " +
                std::to_string(cols) + " values, its grid " + std::to_string(g.cell_count()) +
                " cells");
  }
  f.read(kMap4dCells, Element::UInt32, map.cells);
  // A sparse list: `keys_name` and `bits_name` come together, one column of at most `limit`.
  const auto read_list = [&](const char* keys_name, const char* bits_name,
                             std::vector<std::uint64_t>& keys, std::vector<std::uint32_t>& bits,
                             std::uint64_t limit, const std::string& bound) {
    if (f.exists(keys_name) != f.exists(bits_name)) {
      throw Error(path.string() + ": " + keys_name + " and " + bits_name +
                  " come together; the file has only one of them");
    }
    if (!f.exists(keys_name)) {
      return;
    }
    for (const char* name : {keys_name, bits_name}) {
      const auto [n, width] = f.shape(name);
      if (width != 1 || n > limit) {
        throw Error(path.string() + ": " + name + " has " + std::to_string(n) + " x " +
                    std::to_string(width) + " values, more than " + bound + " or not one column");
      }
    }
    f.read(keys_name, Element::UInt64, keys);
    f.read(bits_name, Element::UInt32, bits);
  };
  read_list(kMap4dSplitCells, kMap4dSplitBits, map.split_cells, map.split_bits, map.cells.size(),
            "the grid's " + std::to_string(map.cells.size()) + " cells");
  read_list(
      kMap4dFineSubcells, kMap4dFineBits, map.fine_subcells, map.fine_bits,
      32U * map.split_cells.size(),
      "the 32 sub-cells of each of " + std::to_string(map.split_cells.size()) + " split cells");
  check_map4d(map, path.string(), "the 4-D map is inconsistent");
  return map;
}

}  // namespace reuleaux::io
