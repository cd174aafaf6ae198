// SPDX-License-Identifier: BSD-3-Clause
// Unit tests of the viewer's server side: encodings, the URDF rewrite, the served resources and
// the request-path policy.

#include "reuleaux/core/error.hpp"
#include "reuleaux/io/urdf_loader.hpp"

#include "viewer/html_export.hpp"
#include "viewer/http_server.hpp"
#include "viewer/map_encoding.hpp"
#include "viewer/resource_table.hpp"
#include "viewer/urdf_rewrite.hpp"
#include "viewer/view_content.hpp"
#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>
#include <tinyxml2.h>

#include <cstring>
#include <fstream>
#include <numbers>
#include <vector>

namespace reuleaux::viewer {
namespace {

namespace fs = std::filesystem;
using ::testing::HasSubstr;
using ::testing::ThrowsMessage;

fs::path fresh_dir(const std::string& name) {
  const fs::path dir = fs::path(::testing::TempDir()) / ("reuleaux_viewer_" + name);
  fs::remove_all(dir);
  fs::create_directories(dir);
  return dir;
}

void write(const fs::path& file, const std::string& text) {
  std::ofstream(file, std::ios::binary) << text;
}

std::vector<float> floats_of(const std::string& encoded, std::uint32_t& count,
                             std::uint32_t& stride) {
  EXPECT_EQ(encoded.substr(0, 4), "RXMP");
  std::uint32_t header[3];
  std::memcpy(header, encoded.data() + 4, sizeof header);
  EXPECT_EQ(header[0], kMapFormatVersion);
  count = header[1];
  stride = header[2];
  EXPECT_EQ(encoded.size(), 16 + std::size_t{count} * stride * sizeof(float));
  std::vector<float> out(std::size_t{count} * stride);
  std::memcpy(out.data(), encoded.data() + 16, out.size() * sizeof(float));
  return out;
}

TEST(Base64, MatchesTheRfc4648Vectors) {
  EXPECT_EQ(base64(""), "");
  EXPECT_EQ(base64("f"), "Zg==");
  EXPECT_EQ(base64("fo"), "Zm8=");
  EXPECT_EQ(base64("foo"), "Zm9v");
  EXPECT_EQ(base64("foob"), "Zm9vYg==");
  EXPECT_EQ(base64("fooba"), "Zm9vYmE=");
  EXPECT_EQ(base64("foobar"), "Zm9vYmFy");
  EXPECT_EQ(base64(std::string("\xff\x00\xfe", 3)), "/wD+");
}

TEST(HttpServer, ServesOnlyTablePathsAndRefusesTraversal) {
  ResourceTable table;
  table["/"] = Resource{"text/html", "x"};
  table["/assets/viewer.js"] = Resource{"text/javascript", "y"};
  EXPECT_EQ(status_of_path(table, "/"), 200);
  EXPECT_EQ(status_of_path(table, "/assets/viewer.js"), 200);
  EXPECT_EQ(status_of_path(table, "/assets/other.js"), 404);
  EXPECT_EQ(status_of_path(table, "/etc/passwd"), 404);
  EXPECT_EQ(status_of_path(table, "/assets/...js"), 404);  // dots inside a name are a name
  for (const char* bad :
       {"", "assets/viewer.js", "/..", "/../etc/passwd", "/assets/../../x", "/assets/..",
        "//etc/passwd", "/assets//viewer.js", "/a\\b", "/a\x01", "/a\x7f"}) {
    EXPECT_EQ(status_of_path(table, bad), 403) << bad;
  }
  EXPECT_EQ(status_of_path(table, std::string("/assets/viewer.js\0.png", 22)), 403);
}

TEST(MapEncoding, SpheresCarryCentresAndReachabilityIndex) {
  ReachabilityMap map;
  map.resolution_m = 0.1;
  for (int i = 0; i < 5; ++i) {
    MapSphere s;
    s.centre = Vector3(0.1 * i, -0.2 * i, 0.3);
    s.sampled = 50;
    s.reachable = static_cast<std::uint32_t>(7 * i);
    map.spheres.push_back(s);
  }
  std::uint32_t count = 0;
  std::uint32_t stride = 0;
  const auto f = floats_of(encode_spheres(map), count, stride);
  ASSERT_EQ(count, 5U);
  ASSERT_EQ(stride, kSphereFloats);
  for (std::size_t i = 0; i < count; ++i) {
    EXPECT_FLOAT_EQ(f[i * 4 + 0], static_cast<float>(0.1 * static_cast<double>(i)));
    EXPECT_FLOAT_EQ(f[i * 4 + 1], static_cast<float>(-0.2 * static_cast<double>(i)));
    EXPECT_FLOAT_EQ(f[i * 4 + 2], 0.3F);
    EXPECT_FLOAT_EQ(f[i * 4 + 3], static_cast<float>(100.0 * 7.0 * static_cast<double>(i) / 50));
  }
}

TEST(MapEncoding, CapabilityShapesCarryAxisAndAngle) {
  CapabilityMap map;
  CapabilityShape s;
  s.centre = Vector3(1, 2, 3);
  s.axis = Vector3(0, 0.6, 0.8);
  s.half_angle_rad = 0.5;
  s.reachability_index = 42;
  map.shapes = {s, s};
  std::uint32_t count = 0;
  std::uint32_t stride = 0;
  const auto f = floats_of(encode_capability(map), count, stride);
  ASSERT_EQ(count, 2U);
  ASSERT_EQ(stride, kCapabilityFloats);
  const std::vector<float> expected{1, 2, 3, 42, 0, 0.6F, 0.8F, 0.5F};
  EXPECT_EQ(std::vector<float>(f.begin() + 8, f.end()), expected);
}

TEST(UrdfRewrite, ReplacesKnownMeshesAndDropsTheOthers) {
  const std::string xml = R"(<robot name="r">
    <link name="a">
      <visual><geometry><mesh filename="package://p/a.stl"/></geometry></visual>
      <visual><geometry><mesh filename="missing.dae"/></geometry></visual>
      <visual><geometry><box size="1 1 1"/></geometry></visual>
      <collision><geometry><mesh filename="package://p/a.stl"/></geometry></collision>
    </link></robot>)";
  const std::string out =
      rewrite_urdf_meshes(xml, "r.urdf", {{"package://p/a.stl", "/robot/mesh/0.stl"}});
  tinyxml2::XMLDocument doc;
  ASSERT_EQ(doc.Parse(out.c_str()), tinyxml2::XML_SUCCESS);
  const tinyxml2::XMLElement* link = doc.FirstChildElement("robot")->FirstChildElement("link");
  std::vector<std::string> meshes;
  int visuals = 0;
  for (const auto* v = link->FirstChildElement("visual"); v; v = v->NextSiblingElement("visual")) {
    ++visuals;
    if (const auto* m = v->FirstChildElement("geometry")->FirstChildElement("mesh")) {
      meshes.emplace_back(m->Attribute("filename"));
    }
  }
  EXPECT_EQ(visuals, 2);  // the missing mesh's visual is gone, the box stays
  EXPECT_EQ(meshes, std::vector<std::string>{"/robot/mesh/0.stl"});
  EXPECT_STREQ(link->FirstChildElement("collision")
                   ->FirstChildElement("geometry")
                   ->FirstChildElement("mesh")
                   ->Attribute("filename"),
               "/robot/mesh/0.stl");
  EXPECT_THAT([] { (void)rewrite_urdf_meshes("<robot", "bad.urdf", {}); },
              ThrowsMessage<Error>(HasSubstr("bad.urdf")));
}

TEST(AssetFolder, ListsRegularFilesSkipsSymlinksAndServesIndexAtRoot) {
  const fs::path dir = fresh_dir("assets");
  const fs::path outside = fresh_dir("outside") / "secret.txt";
  write(outside, "secret");
  write(dir / "index.html", "<html></html>");
  fs::create_directories(dir / "assets");
  write(dir / "assets" / "viewer.js", "js");
  fs::create_symlink(outside, dir / "assets" / "secret.txt");
  fs::create_directory_symlink(outside.parent_path(), dir / "linked");
  ResourceTable table;
  add_asset_folder(table, dir);
  EXPECT_EQ(table.at("/").body, "<html></html>");
  EXPECT_EQ(table.at("/assets/viewer.js").body, "js");
  EXPECT_EQ(table.at("/assets/viewer.js").content_type, "text/javascript; charset=utf-8");
  EXPECT_EQ(table.count("/assets/secret.txt"), 0U);
  EXPECT_EQ(table.count("/linked/secret.txt"), 0U);
  EXPECT_EQ(table.size(), 3U);
  EXPECT_THAT([&] { add_asset_folder(table, dir / "assets"); },
              ThrowsMessage<Error>(HasSubstr("index.html")));
}

ViewRobot load_view_robot(const fs::path& urdf, const std::vector<fs::path>& packages,
                          const std::string& base, const std::string& tip) {
  io::UrdfLoadOptions options;
  options.package_paths = packages;
  ViewRobot robot{urdf, io::load_urdf(urdf, options).model, {}};
  robot.chain.base_link = base;
  robot.chain.tip_link = tip;
  return robot;
}

TEST(ViewContent, ServesPackageMeshesUnderTheirOwnUrls) {
  ViewInputs inputs;
  inputs.robot = load_view_robot(fs::path(REULEAUX_TEST_DATA_DIR) / "package_mesh.urdf",
                                 {fs::path(REULEAUX_TEST_DATA_DIR) / "packages"}, "", "");
  inputs.robot->chain.base_link = inputs.robot->model.links()[inputs.robot->model.root_link()].name;
  inputs.robot->chain.tip_link = inputs.robot->model.links().back().name;
  const ResourceTable table = build_view_content(inputs);
  const std::string& urdf = table.at("/robot/robot.urdf").body;
  EXPECT_THAT(urdf, HasSubstr("filename=\"/robot/mesh/0.stl\""));
  EXPECT_THAT(urdf, ::testing::Not(HasSubstr("package://")));
  std::ifstream in(fs::path(REULEAUX_TEST_DATA_DIR) / "packages/tetra_robot/meshes/tetra.stl",
                   std::ios::binary);
  const std::string bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  EXPECT_EQ(table.at("/robot/mesh/0.stl").body, bytes);
  const auto scene = nlohmann::json::parse(table.at("/api/scene").body);
  EXPECT_EQ(scene["robot"]["name"], "package_mesh");
  EXPECT_TRUE(scene["placement"].is_null());
}

TEST(ViewContent, PlacedArmBaseGivesTheRootPoseThroughTheMount) {
  const fs::path urdf =
      fs::path(REULEAUX_DATA_DIR) / "robots/mobile_manipulator/mobile_manipulator.urdf";
  ViewInputs inputs;
  inputs.robot = load_view_robot(urdf, {}, "arm_base_link", "arm_tool0");
  const fs::path result = fresh_dir("placement") / "result.json";
  write(result, R"({"method": "pca", "joint_names": [], "tasks": [
      {"name": "t", "position": [1, 0, 1], "orientation_xyzw": [0, 0, 0, 1]}],
    "bases": [{"rank": 1, "position": [0.5, 0.25, 0.8],
               "orientation_xyzw": [0, 0, 0.3826834324, 0.9238795325], "score": 1,
               "reached": 1, "tasks": [{"name": "t", "reached": true, "solutions": []}]}],
    "cover": [], "uncovered_tasks": []})");
  inputs.placement = result;
  const auto scene = nlohmann::json::parse(build_view_content(inputs).at("/api/scene").body);
  // Independent reference: the arm base in the root frame from the whole tree's link poses.
  const RobotModel& model = inputs.robot->model;
  const Pose T_root_arm =
      model.link_poses(model.default_positions())[model.link_index("arm_base_link")];
  Pose T_world_arm = Pose::Identity();
  T_world_arm.translation() = Vector3(0.5, 0.25, 0.8);
  T_world_arm.linear() =
      Eigen::AngleAxisd(std::numbers::pi / 4, Vector3::UnitZ()).toRotationMatrix();
  const Pose T_world_root = T_world_arm * T_root_arm.inverse();
  const auto& root = scene["placement"]["bases"][0]["root_pose"];
  for (int i = 0; i < 3; ++i) {
    EXPECT_NEAR(root["position"][static_cast<std::size_t>(i)].get<double>(),
                T_world_root.translation()[i], 1e-9);
  }
  const Eigen::Quaterniond q(T_world_root.linear());
  const auto& qj = root["orientation_xyzw"];
  EXPECT_NEAR(std::abs(q.x() * qj[0].get<double>() + q.y() * qj[1].get<double>() +
                       q.z() * qj[2].get<double>() + q.w() * qj[3].get<double>()),
              1.0, 1e-9);
  EXPECT_EQ(scene["placement"]["place"], "arm");
  EXPECT_GT(T_root_arm.translation().norm(), 0.1);  // the mount is not the identity
  EXPECT_EQ(scene["tasks"].size(), 1U);             // the placement's tasks are shown
}

TEST(ViewContent, PlacementOfTheWrongShapeNamesTheFileAndField) {
  const fs::path dir = fresh_dir("bad_placement");
  ViewInputs inputs;
  inputs.placement = dir / "bad.json";
  write(inputs.placement, R"({"method": "pca"})");
  EXPECT_THAT(
      [&] { (void)build_view_content(inputs); },
      ThrowsMessage<Error>(::testing::AllOf(HasSubstr("bad.json"), HasSubstr("joint_names"))));
  write(inputs.placement, "{not json");
  EXPECT_THAT(
      [&] { (void)build_view_content(inputs); },
      ThrowsMessage<Error>(::testing::AllOf(HasSubstr("bad.json"), HasSubstr("not valid JSON"))));
  write(inputs.placement, R"({"method": "pca", "joint_names": [], "tasks": [],
    "bases": [{"position": [0, 0], "orientation_xyzw": [0, 0, 0, 1], "tasks": []}], "cover": []})");
  EXPECT_THAT(
      [&] { (void)build_view_content(inputs); },
      ThrowsMessage<Error>(::testing::AllOf(HasSubstr("bases[0]"), HasSubstr("3 numbers"))));
}

TEST(HtmlExport, EmbedsEveryResourceAndKeepsScriptsClosed) {
  ResourceTable table;
  table["/assets/viewer.js"] = Resource{"text/javascript", "var s = '</script><!--';"};
  table["/assets/viewer.css"] = Resource{"text/css", "body{}"};
  table["/api/scene"] = Resource{"application/json", R"({"name": "</script>"})"};
  table["/robot/mesh/0.stl"] = Resource{"model/stl", std::string("\0\1\2", 3)};
  const std::string page = export_html(table);
  // One closing tag per script element: the data block and the viewer's script.
  std::size_t closings = 0;
  for (std::size_t at = page.find("</script"); at != std::string::npos;
       at = page.find("</script", at + 1)) {
    ++closings;
  }
  EXPECT_EQ(closings, 2U);
  EXPECT_EQ(page.find("<!--"), std::string::npos);
  const std::size_t begin = page.find("application/json\">") + 18;
  const auto data =
      nlohmann::json::parse(page.substr(begin, page.find("</script>", begin) - begin));
  EXPECT_EQ(data["/robot/mesh/0.stl"]["base64"], base64(std::string("\0\1\2", 3)));
  EXPECT_EQ(data["/api/scene"]["base64"], base64(R"({"name": "</script>"})"));
  EXPECT_FALSE(data.contains("/assets/viewer.js"));
}

}  // namespace
}  // namespace reuleaux::viewer
