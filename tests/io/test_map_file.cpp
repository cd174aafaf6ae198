// SPDX-License-Identifier: BSD-3-Clause
#include "reuleaux/analysis/reachability_builder.hpp"
#include "reuleaux/core/error.hpp"
#include "reuleaux/core/inverse_reachability.hpp"
#include "reuleaux/io/map_file.hpp"

#include "support/file_checks.hpp"
#include "support/positioner.hpp"
#include "support/test_support.hpp"
#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <hdf5.h>

#include <array>
#include <filesystem>
#include <fstream>
#include <numbers>

namespace reuleaux {
namespace {

using ::testing::HasSubstr;
using ::testing::ThrowsMessage;

std::filesystem::path temp(const std::string& name) {
  return std::filesystem::path(::testing::TempDir()) / name;
}

/// A real map: the closed-form positioner, all solutions kept, full metadata.
ReachabilityMap positioner_map() {
  PlanOptions o;
  o.resolution_m = 0.2;
  o.radius_m = 0.9;
  o.sampling = {SamplingScheme::Fibonacci, 12, 1};
  const test::PositionerBuild b = test::build_positioner(o, true);
  MapMetadata m;
  m.robot_name = "positioner";
  m.urdf_sha256 = std::string(64, 'a');
  m.base_link = "base_link";
  m.tip_link = "tip";
  m.T_tip_tool.translation() = Vector3(0.01, 0.02, 0.03);
  m.T_tip_tool.linear() = Eigen::AngleAxisd(0.3, Vector3::UnitY()).toRotationMatrix();
  m.joint_names = b.joint_names;
  m.solver = "positioner";
  m.collision = "none";
  m.tool_version = "test";
  return assemble_map(b.plan, b.state, 3, m);
}

void expect_same(const ReachabilityMap& a, const ReachabilityMap& b) {
  EXPECT_EQ(a.kind, b.kind);
  EXPECT_EQ(a.resolution_m, b.resolution_m);
  ASSERT_EQ(a.spheres.size(), b.spheres.size());
  ASSERT_EQ(a.poses.size(), b.poses.size());
  for (std::size_t s = 0; s < a.spheres.size(); ++s) {
    EXPECT_EQ(a.spheres[s].centre, b.spheres[s].centre);
    EXPECT_EQ(a.spheres[s].sampled, b.spheres[s].sampled);
    EXPECT_EQ(a.spheres[s].reachable, b.spheres[s].reachable);
    EXPECT_EQ(a.spheres[s].first_pose, b.spheres[s].first_pose);
    EXPECT_EQ(a.spheres[s].pose_count, b.spheres[s].pose_count);
  }
  for (std::size_t i = 0; i < a.poses.size(); ++i) {
    EXPECT_EQ(a.poses[i].sphere, b.poses[i].sphere);
    EXPECT_EQ(a.poses[i].sample, b.poses[i].sample);
    EXPECT_EQ(a.poses[i].position, b.poses[i].position);
    EXPECT_EQ(a.poses[i].orientation.coeffs(), b.poses[i].orientation.coeffs());
    EXPECT_EQ(a.poses[i].solution_count, b.poses[i].solution_count);
    EXPECT_EQ(a.poses[i].manipulability, b.poses[i].manipulability);
  }
  EXPECT_EQ(a.joint_solutions, b.joint_solutions);
  EXPECT_EQ(a.all_solutions, b.all_solutions);
  EXPECT_EQ(a.all_solution_first, b.all_solution_first);
  const MapMetadata& x = a.metadata;
  const MapMetadata& y = b.metadata;
  EXPECT_EQ(x.robot_name, y.robot_name);
  EXPECT_EQ(x.urdf_sha256, y.urdf_sha256);
  EXPECT_EQ(x.base_link, y.base_link);
  EXPECT_EQ(x.tip_link, y.tip_link);
  EXPECT_TRUE(test::pose_near(x.T_tip_tool, y.T_tip_tool, 1e-15, 1e-15));
  EXPECT_EQ(x.joint_names, y.joint_names);
  EXPECT_EQ(x.sampling, y.sampling);
  EXPECT_EQ(x.solver, y.solver);
  EXPECT_EQ(x.collision, y.collision);
  EXPECT_EQ(x.tool_version, y.tool_version);
  EXPECT_EQ(x.region, y.region);
  EXPECT_EQ(x.voxels_sampled, y.voxels_sampled);
  EXPECT_EQ(x.evaluations, y.evaluations);
}

TEST(MapFile, SaveLoadRoundTrips) {
  const ReachabilityMap map = positioner_map();
  ASSERT_GT(map.poses.size(), 100U);
  const auto path = temp("roundtrip.h5");
  io::save_map(map, path);
  expect_same(io::load_map(path), map);
  EXPECT_TRUE(test::temporaries_of(path).empty());
  // The inverse map too.
  const ReachabilityMap inverse = invert_map(map);
  io::save_map(inverse, path);
  expect_same(io::load_map(path), inverse);
  std::filesystem::remove(path);
}

TEST(MapFile, RecordedEvaluationsRoundTrip) {
  ReachabilityMap map = positioner_map();
  const auto path = temp("evaluated.h5");
  // Without an evaluation the file has none of its attributes and reads back none.
  io::save_map(map, path);
  EXPECT_TRUE(io::load_map(path).metadata.evaluations.empty());
  map.metadata.evaluations = {{"uniform", {950, 12, 9000, 38}, 5, "ik=positioner,collision=none"},
                              {"fk", {7000, 0, 1, 3000}, 5, ""}};
  io::save_map(map, path);
  const ReachabilityMap back = io::load_map(path);
  EXPECT_EQ(back.metadata.evaluations, map.metadata.evaluations);
  expect_same(back, map);
  std::filesystem::remove(path);
}

/// Reads a dataset with the raw C API, as the original tool's readers do.
std::vector<double> raw_read(hid_t file, const char* name, hid_t type, std::size_t cols) {
  const hid_t ds = H5Dopen2(file, name, H5P_DEFAULT);
  EXPECT_GE(ds, 0) << name;
  const hid_t space = H5Dget_space(ds);
  std::array<hsize_t, 2> dims{0, 0};
  H5Sget_simple_extent_dims(space, dims.data(), nullptr);
  EXPECT_EQ(dims[1], cols);
  const hid_t dtype = H5Dget_type(ds);
  EXPECT_TRUE(H5Tequal(dtype, type) > 0) << name << " has another element type";
  std::vector<double> out(dims[0] * dims[1]);
  H5Dread(ds, H5T_NATIVE_DOUBLE, H5S_ALL, H5S_ALL, H5P_DEFAULT, out.data());
  H5Tclose(dtype);
  H5Sclose(space);
  H5Dclose(ds);
  return out;
}

TEST(MapFile, WritesTheOriginalLayout) {
  const ReachabilityMap map = positioner_map();
  const auto path = temp("layout.h5");
  io::save_map(map, path);
  const hid_t file = H5Fopen(path.c_str(), H5F_ACC_RDONLY, H5P_DEFAULT);
  ASSERT_GE(file, 0);
  const std::vector<double> poses = raw_read(file, "/Poses/poses_dataset", H5T_NATIVE_FLOAT, 10);
  const std::vector<double> spheres =
      raw_read(file, "/Spheres/sphere_dataset", H5T_NATIVE_DOUBLE, 4);
  ASSERT_EQ(poses.size(), map.poses.size() * 10);
  ASSERT_EQ(spheres.size(), map.spheres.size() * 4);
  // Each pose row's centre equals its sphere row's centre exactly; RI as in the map.
  for (std::size_t p = 0; p < map.poses.size(); ++p) {
    const std::size_t s = map.poses[p].sphere;
    for (std::size_t a = 0; a < 3; ++a) {
      EXPECT_EQ(poses[p * 10 + a], spheres[s * 4 + a]);
      EXPECT_NEAR(poses[p * 10 + 3 + a], map.poses[p].position[static_cast<Eigen::Index>(a)], 1e-6);
    }
    EXPECT_NEAR(poses[p * 10 + 9], map.poses[p].orientation.w(), 1e-6);
  }
  for (std::size_t s = 0; s < map.spheres.size(); ++s) {
    EXPECT_DOUBLE_EQ(spheres[s * 4 + 3], map.spheres[s].reachability_index());
  }
  const hid_t ds = H5Dopen2(file, "/Spheres/sphere_dataset", H5P_DEFAULT);
  const hid_t attr = H5Aopen(ds, "Resolution", H5P_DEFAULT);
  ASSERT_GE(attr, 0);
  float resolution = 0.0F;
  H5Aread(attr, H5T_NATIVE_FLOAT, &resolution);
  EXPECT_EQ(resolution, 0.2F);
  H5Aclose(attr);
  H5Dclose(ds);
  // The pose dataset is chunked with unlimited rows.
  const hid_t pds = H5Dopen2(file, "/Poses/poses_dataset", H5P_DEFAULT);
  const hid_t dcpl = H5Dget_create_plist(pds);
  EXPECT_EQ(H5Pget_layout(dcpl), H5D_CHUNKED);
  H5Pclose(dcpl);
  H5Dclose(pds);
  H5Fclose(file);
  std::filesystem::remove(path);
}

/// Writes an original-tool file with the raw C API: two spheres, poses as `pose_type`.
void write_original(const std::filesystem::path& path, hid_t pose_type, bool with_orphan) {
  const hid_t file = H5Fcreate(path.c_str(), H5F_ACC_TRUNC, H5P_DEFAULT, H5P_DEFAULT);
  const hid_t gp = H5Gcreate2(file, "/Poses", H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT);
  const hid_t gs = H5Gcreate2(file, "/Spheres", H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT);
  // Sphere centres as floats (what the original's octree gives), RI out of 50 samples.
  const float c0[3] = {0.1F, -0.26F, 0.42F};
  const float c1[3] = {-0.5F, 0.0F, 0.18F};
  std::vector<double> sphere_rows{c0[0], c0[1], c0[2], 100.0 * 3 / 50,
                                  c1[0], c1[1], c1[2], 100.0 * 2 / 50};
  // Poses: the original's sample (a, p) of each sphere, interleaved between spheres.
  const SphereOffsets s50 = sphere_offsets(SphereSampling{});
  const std::array<std::pair<int, std::size_t>, 5> picks{
      {{0, 7}, {1, 0}, {0, 12}, {0, 49}, {1, 33}}};
  std::vector<double> pose_rows;
  for (const auto& [sphere, k] : picks) {
    const float* c = sphere == 0 ? c0 : c1;
    const Vector3 centre(c[0], c[1], c[2]);
    const Pose T = sample_pose(s50, k, centre, 0.08);
    const Eigen::Quaterniond q = s50.orientation[k];
    for (const double v : {static_cast<double>(c[0]), static_cast<double>(c[1]),
                           static_cast<double>(c[2]), T.translation().x(), T.translation().y(),
                           T.translation().z(), q.x(), q.y(), q.z(), q.w()}) {
      pose_rows.push_back(v);
    }
  }
  if (with_orphan) {
    pose_rows.insert(pose_rows.end(), {9.0, 9.0, 9.0, 0, 0, 0, 0, 0, 0, 1});
  }
  const hsize_t n = pose_rows.size() / 10;
  const hsize_t pdims[2] = {n, 10};
  const hsize_t pmax[2] = {H5S_UNLIMITED, 10};
  const hsize_t chunk[2] = {(n + 1) / 2, 10};
  const hid_t pspace = H5Screate_simple(2, pdims, pmax);
  const hid_t dcpl = H5Pcreate(H5P_DATASET_CREATE);
  H5Pset_chunk(dcpl, 2, chunk);
  const hid_t pds =
      H5Dcreate2(gp, "poses_dataset", pose_type, pspace, H5P_DEFAULT, dcpl, H5P_DEFAULT);
  H5Dwrite(pds, H5T_NATIVE_DOUBLE, H5S_ALL, H5S_ALL, H5P_DEFAULT, pose_rows.data());
  const hsize_t sdims[2] = {2, 4};
  const hid_t sspace = H5Screate_simple(2, sdims, nullptr);
  const hid_t sds = H5Dcreate2(gs, "sphere_dataset", H5T_NATIVE_DOUBLE, sspace, H5P_DEFAULT,
                               H5P_DEFAULT, H5P_DEFAULT);
  H5Dwrite(sds, H5T_NATIVE_DOUBLE, H5S_ALL, H5S_ALL, H5P_DEFAULT, sphere_rows.data());
  const hsize_t one = 1;
  const hid_t aspace = H5Screate_simple(1, &one, nullptr);
  const hid_t attr =
      H5Acreate2(sds, "Resolution", H5T_NATIVE_FLOAT, aspace, H5P_DEFAULT, H5P_DEFAULT);
  const float res = 0.08F;
  H5Awrite(attr, H5T_NATIVE_FLOAT, &res);
  for (const hid_t id : {attr}) {
    H5Aclose(id);
  }
  for (const hid_t id : {aspace, sspace, pspace}) {
    H5Sclose(id);
  }
  H5Dclose(sds);
  H5Dclose(pds);
  H5Pclose(dcpl);
  H5Gclose(gs);
  H5Gclose(gp);
  H5Fclose(file);
}

TEST(MapFile, ReadsOriginalToolFiles) {
  for (const hid_t type : {H5T_NATIVE_FLOAT, H5T_NATIVE_DOUBLE}) {
    const auto path = temp("mh5_r0.08_reachability.h5");
    write_original(path, type, false);
    const ReachabilityMap map = io::load_map(path);
    EXPECT_EQ(map.kind, MapKind::Reachability);
    EXPECT_EQ(map.resolution_m, static_cast<double>(0.08F));
    ASSERT_EQ(map.spheres.size(), 2U);
    ASSERT_EQ(map.poses.size(), 5U);
    EXPECT_EQ(map.spheres[0].pose_count, 3U);
    EXPECT_EQ(map.spheres[1].pose_count, 2U);
    EXPECT_EQ(map.spheres[0].sampled, 50U);
    EXPECT_EQ(map.spheres[1].sampled, 50U);
    EXPECT_DOUBLE_EQ(map.spheres[0].reachability_index(), 6.0);
    EXPECT_EQ(map.spheres[1].first_pose, 3U);
    // Pose order within a sphere is kept; samples are recovered from the orientations.
    const std::array<std::uint32_t, 5> samples{7, 12, 49, 0, 33};
    for (std::size_t i = 0; i < 5; ++i) {
      EXPECT_EQ(map.poses[i].sphere, i < 3 ? 0U : 1U);
      EXPECT_EQ(map.poses[i].sample, samples[i]);
    }
    EXPECT_EQ(map.metadata.sampling, "reuleaux50");
    EXPECT_EQ(map.joint_solutions.cols(), 0);
    std::filesystem::remove(path);
  }
  const auto inv = temp("mh5_r0.08_Inv_reachability.h5");
  write_original(inv, H5T_NATIVE_FLOAT, false);
  EXPECT_EQ(io::load_map(inv).kind, MapKind::InverseReachability);
  write_original(inv, H5T_NATIVE_FLOAT, true);
  EXPECT_THAT([&] { (void)io::load_map(inv); },
              ThrowsMessage<Error>(HasSubstr("pose row 5 has centre")));
  std::filesystem::remove(inv);
}

TEST(MapFile, CapabilityMapRoundTripsAndKeepsTheOriginalRows) {
  CapabilityMap cap;
  cap.resolution_m = 0.08;
  cap.metadata.robot_name = "r";
  CapabilityShape cone;
  cone.type = CapabilityType::Cone;
  cone.centre = Vector3(0.1, 0.2, 0.3);
  cone.axis = Vector3(1, 2, 3).normalized();
  cone.half_angle_rad = 0.4;
  cone.reachability_index = 12.0;
  cone.directions = 41;
  cone.reachable_directions = 5;
  cone.misclassified = 1;
  CapabilityShape sphere;
  sphere.centre = Vector3(-0.1, 0, 0);
  sphere.half_angle_rad = std::numbers::pi;
  sphere.reachability_index = 96.0;
  cap.shapes = {cone, sphere};
  const auto path = temp("capability.h5");
  io::save_capability_map(cap, path);
  EXPECT_TRUE(io::is_capability_file(path));
  const CapabilityMap back = io::load_capability_map(path);
  ASSERT_EQ(back.shapes.size(), 2U);
  EXPECT_EQ(back.shapes[0].type, CapabilityType::Cone);
  EXPECT_EQ(back.shapes[0].axis, cone.axis);
  EXPECT_EQ(back.shapes[0].half_angle_rad, 0.4);
  EXPECT_EQ(back.shapes[0].misclassified, 1U);
  EXPECT_EQ(back.shapes[1].type, CapabilityType::Sphere);
  EXPECT_EQ(back.metadata.robot_name, "r");
  // The original columns: type, RI, alpha, centre, quaternion taking +x onto the axis.
  const hid_t file = H5Fopen(path.c_str(), H5F_ACC_RDONLY, H5P_DEFAULT);
  const std::vector<double> rows =
      raw_read(file, "/Capability/capability_dataset", H5T_NATIVE_DOUBLE, 10);
  H5Fclose(file);
  EXPECT_EQ(rows[0], 1.0);
  EXPECT_EQ(rows[1], 12.0);
  EXPECT_NEAR(half_angle_from_alpha(rows[2]), 0.4, 1e-12);
  const Eigen::Quaterniond q(rows[9], rows[6], rows[7], rows[8]);
  EXPECT_LT((q * Vector3::UnitX() - cone.axis).norm(), 1e-12);
  EXPECT_EQ(rows[10], 2.0);
  EXPECT_THAT([&] { (void)io::load_map(path); },
              ThrowsMessage<Error>(HasSubstr("is a capability map, not a reachability map")));
  std::filesystem::remove(path);
}

TEST(MapFile, BadFilesAreNamed) {
  EXPECT_THAT([] { (void)io::load_map(temp("nothing_here.h5")); },
              ThrowsMessage<Error>(HasSubstr("nothing_here.h5: file does not exist")));
  const auto junk = temp("junk.h5");
  std::ofstream(junk) << "this is not an HDF5 file at all";
  EXPECT_THAT([&] { (void)io::load_map(junk); },
              ThrowsMessage<Error>(HasSubstr("junk.h5: not an HDF5 file")));
  // Truncated: a real map cut in half.
  const auto whole = temp("whole.h5");
  io::save_map(positioner_map(), whole);
  const auto size = std::filesystem::file_size(whole);
  const auto cut = temp("truncated.h5");
  std::filesystem::copy_file(whole, cut, std::filesystem::copy_options::overwrite_existing);
  std::filesystem::resize_file(cut, size / 2);
  EXPECT_THAT([&] { (void)io::load_map(cut); }, ThrowsMessage<Error>(HasSubstr("truncated.h5: ")));
  // An HDF5 file that is not a map.
  const auto other = temp("other.h5");
  H5Fclose(H5Fcreate(other.c_str(), H5F_ACC_TRUNC, H5P_DEFAULT, H5P_DEFAULT));
  EXPECT_THAT([&] { (void)io::load_map(other); },
              ThrowsMessage<Error>(HasSubstr("other.h5: not a Reuleaux map file")));
  for (const auto& p : {junk, whole, cut, other}) {
    std::filesystem::remove(p);
  }
}

TEST(MapFile, FullDiskKeepsTheOldMapAndLeavesNoTemporary) {
  const ReachabilityMap map = positioner_map();
  const auto dir = temp("map_full_disk");
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  const auto path = dir / "map.h5";
  const ReachabilityMap small = invert_map(map);
  io::save_map(small, path);
  const auto old_size = std::filesystem::file_size(path);
  // Room for less than the new map: HDF5's writes fail as on a full disk. In a child process,
  // which is left without running HDF5's exit handler (see run_in_child).
  const int outcome = test::run_in_child([&] {
    const test::FileSizeLimit limit(16 * 1024);
    try {
      io::save_map(map, path);
    } catch (const Error& e) {
      return std::string(e.what()).find("map.h5: ") != std::string::npos ? 0 : 2;
    }
    return 1;  // no error
  });
  EXPECT_EQ(outcome, 0) << "1: saved without an error, 2: an error not naming the file";
  EXPECT_EQ(std::filesystem::file_size(path), old_size);
  expect_same(io::load_map(path), small);
  EXPECT_TRUE(test::temporaries_of(path).empty());
  // With room, the same call succeeds.
  io::save_map(map, path);
  expect_same(io::load_map(path), map);
  EXPECT_TRUE(test::temporaries_of(path).empty());
}

TEST(MapFile, UnwritableOutputLeavesNoFile) {
  const auto path = temp("no_such_folder") / "map.h5";
  EXPECT_THAT([&] { io::save_map(positioner_map(), path); },
              ThrowsMessage<Error>(HasSubstr("map.h5: cannot create the file")));
  EXPECT_FALSE(std::filesystem::exists(path));
  EXPECT_THAT([&] { io::check_writable(path); },
              ThrowsMessage<Error>(HasSubstr("cannot create the file")));
  // An inconsistent map is refused before anything is written.
  ReachabilityMap broken = positioner_map();
  broken.spheres[1].first_pose += 1;
  const auto target = temp("broken.h5");
  EXPECT_THAT([&] { io::save_map(broken, target); },
              ThrowsMessage<Error>(HasSubstr("not stored contiguously")));
  EXPECT_FALSE(std::filesystem::exists(target));
}

}  // namespace
}  // namespace reuleaux
