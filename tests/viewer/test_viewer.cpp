// SPDX-License-Identifier: BSD-3-Clause
// Unit tests of the viewer's server side: encodings, the URDF rewrite, the served resources and
// the request-path policy.

#include "reuleaux/core/error.hpp"
#include "reuleaux/io/urdf_loader.hpp"

#include "viewer/collada_images.hpp"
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

std::string file_bytes(const fs::path& file) {
  std::ifstream in(file, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

TEST(ColladaImages, ReferencesResolveToLocalFiles) {
  const fs::path folder = "/robots/arm/meshes";
  EXPECT_EQ(collada_image_file("../textures/a.png", folder), "/robots/arm/textures/a.png");
  EXPECT_EQ(collada_image_file("  a.png\n", folder), "/robots/arm/meshes/a.png");
  EXPECT_EQ(collada_image_file("/abs/b.jpg", folder), "/abs/b.jpg");
  EXPECT_EQ(collada_image_file("file:///abs/b.jpg", folder), "/abs/b.jpg");
  EXPECT_EQ(collada_image_file("FILE://localhost/abs/b.jpg", folder), "/abs/b.jpg");
  EXPECT_EQ(collada_image_file("file:c.png", folder), "/robots/arm/meshes/c.png");
  EXPECT_EQ(collada_image_file("my%20tex%2Fd.png", folder), "/robots/arm/meshes/my tex/d.png");
  EXPECT_EQ(collada_image_file("50%.png", folder), "/robots/arm/meshes/50%.png");
  EXPECT_EQ(collada_image_file("http://example.com/a.png", folder), "");
  EXPECT_EQ(collada_image_file("data:image/png;base64,AAAA", folder), "");
  EXPECT_EQ(collada_image_file("", folder), "");
}

TEST(ResourceTable, ContentTypesByExtensionInAnyCase) {
  EXPECT_EQ(content_type_for(".PNG"), "image/png");
  EXPECT_EQ(content_type_for(".jpg"), "image/jpeg");
  EXPECT_EQ(content_type_for(".Jpeg"), "image/jpeg");
  EXPECT_EQ(content_type_for(".dae"), "model/vnd.collada+xml");
  EXPECT_EQ(content_type_for(".xyz"), "application/octet-stream");
}

TEST(ColladaImages, OnlyRegularPngAndJpegFilesMayBeServed) {
  const fs::path dir = fresh_dir("images");
  const fs::path png = fs::path(REULEAUX_VIEWER_TEST_DATA_DIR) / "textured/textures/checker.png";
  EXPECT_EQ(image_file_problem(png, 1 << 20), std::nullopt);
  write(dir / "photo.JPG", std::string("\xff\xd8\xff\xe0 rest", 9));
  EXPECT_EQ(image_file_problem(dir / "photo.JPG", 1 << 20), std::nullopt);
  write(dir / "fake.png", "not an image");
  EXPECT_THAT(image_file_problem(dir / "fake.png", 1 << 20).value_or(""),
              HasSubstr("no PNG signature"));
  write(dir / "fake.jpg", "\x89PNG\r\n\x1a\n");
  EXPECT_THAT(image_file_problem(dir / "fake.jpg", 1 << 20).value_or(""),
              HasSubstr("no JPEG signature"));
  write(dir / "secret.txt", "password");
  EXPECT_THAT(image_file_problem(dir / "secret.txt", 1 << 20).value_or(""),
              HasSubstr("'.txt' is not .png"));
  fs::create_symlink(png, dir / "link.png");
  EXPECT_THAT(image_file_problem(dir / "link.png", 1 << 20).value_or(""),
              HasSubstr("symbolic link"));
  fs::create_directories(dir / "folder.png");
  EXPECT_THAT(image_file_problem(dir / "folder.png", 1 << 20).value_or(""),
              HasSubstr("not a regular file"));
  EXPECT_THAT(image_file_problem(dir / "missing.png", 1 << 20).value_or(""),
              HasSubstr("no such file"));
  EXPECT_THAT(image_file_problem(png, 16).value_or(""), HasSubstr("more than the 16"));
}

TEST(ColladaImages, RewritesBothFormsAndDropsWhatCannotBeServed) {
  const std::string dae = R"(<?xml version="1.0"?>
<COLLADA version="1.5.0"><!-- made on /home/someone -->
  <library_images>
    <image id="a"><init_from>../tex/a.png</init_from></image>
    <image id="b"><init_from><ref>b%20c.png</ref></init_from></image>
    <image id="c"><init_from>/etc/passwd</init_from></image>
    <image id="d"><init_from>http://example.com/d.png</init_from></image>
    <image id="e"/>
  </library_images>
  <library_effects><effect id="x"><profile_COMMON><image id="f"><init_from>a.png</init_from></image></profile_COMMON></effect></library_effects>
</COLLADA>)";
  std::vector<fs::path> asked;
  const ImagePublisher publish = [&](const fs::path& file, std::string& why) {
    asked.push_back(file);
    if (file.filename() == "passwd") {
      why = "not an image";
      return std::optional<std::string>();
    }
    return std::optional<std::string>("/t/" + std::to_string(asked.size()) + ".png");
  };
  std::vector<std::string> warnings;
  const std::string out =
      rewrite_collada_images(dae, "/r/meshes/m.dae", "link 'x' mesh 'm.dae'", publish, warnings);
  EXPECT_THAT(asked, ::testing::ElementsAre("/r/tex/a.png", "/r/meshes/b c.png", "/etc/passwd",
                                            "/r/meshes/a.png"));
  tinyxml2::XMLDocument doc;
  ASSERT_EQ(doc.Parse(out.c_str()), tinyxml2::XML_SUCCESS);
  std::vector<std::string> ids;
  std::vector<std::string> refs;
  for (const char* path : {"library_images", "library_effects"}) {
    tinyxml2::XMLElement* parent = doc.RootElement()->FirstChildElement(path);
    if (std::string_view(path) == "library_effects") {
      parent = parent->FirstChildElement("effect")->FirstChildElement("profile_COMMON");
    }
    for (auto* image = parent->FirstChildElement("image"); image != nullptr;
         image = image->NextSiblingElement("image")) {
      ids.emplace_back(image->Attribute("id"));
      auto* init = image->FirstChildElement("init_from");
      auto* ref = init->FirstChildElement("ref");
      refs.emplace_back((ref != nullptr ? ref : init)->GetText());
    }
  }
  EXPECT_THAT(ids, ::testing::ElementsAre("a", "b", "f"));
  EXPECT_THAT(refs, ::testing::ElementsAre("/t/1.png", "/t/2.png", "/t/4.png"));
  EXPECT_THAT(out, ::testing::Not(HasSubstr("someone")));
  ASSERT_EQ(warnings.size(), 3U);
  EXPECT_THAT(warnings[0], HasSubstr("link 'x' mesh 'm.dae': image 'c' is drawn without its "
                                     "texture: '/etc/passwd' (/etc/passwd): not an image"));
  EXPECT_THAT(warnings[1], HasSubstr("image 'd'"));
  EXPECT_THAT(warnings[1], HasSubstr("'http://example.com/d.png' is not a local file"));
  EXPECT_THAT(warnings[2], HasSubstr("image 'e' is drawn without its texture: it names no file"));
  EXPECT_THAT(
      [&] {
        (void)rewrite_collada_images("<COLLADA>", "m.dae", "mesh 'm.dae'", publish, warnings);
      },
      ThrowsMessage<Error>(HasSubstr("mesh 'm.dae': not valid XML")));
}

TEST(ViewContent, ServesTheTexturesOfColladaMeshesUnderItsOwnUrls) {
  const fs::path data = fs::path(REULEAUX_VIEWER_TEST_DATA_DIR) / "textured";
  ViewInputs inputs;
  inputs.robot = load_view_robot(data / "textured.urdf", {}, "base_link", "tool_link");
  const ResourceTable table = build_view_content(inputs);
  // Both meshes name the same image (COLLADA 1.4 and 1.5 forms): it is served once.
  EXPECT_EQ(table.at("/robot/mesh/texture/0.png").body, file_bytes(data / "textures/checker.png"));
  EXPECT_EQ(table.at("/robot/mesh/texture/0.png").content_type, "image/png");
  EXPECT_EQ(table.count("/robot/mesh/texture/1.png"), 0U);
  for (const char* mesh : {"/robot/mesh/0.dae", "/robot/mesh/1.dae"}) {
    const std::string& dae = table.at(mesh).body;
    EXPECT_THAT(dae, HasSubstr("/robot/mesh/texture/0.png")) << mesh;
    EXPECT_THAT(dae, ::testing::Not(HasSubstr("textures"))) << mesh;
    EXPECT_THAT(dae, ::testing::Not(HasSubstr("checker.png"))) << mesh;
  }
  const auto scene = nlohmann::json::parse(table.at("/api/scene").body);
  EXPECT_TRUE(scene["robot"]["warnings"].empty());

  // A copy whose mesh names a file that is no image, and one that is missing: the meshes are
  // served without them, the warnings say so, and nothing else is published.
  const fs::path dir = fresh_dir("textures");
  fs::create_directories(dir / "meshes");
  fs::copy_file(data / "textured.urdf", dir / "textured.urdf");
  std::string dae = file_bytes(data / "meshes/cube.dae");
  dae.replace(dae.find("../textures/checker.png"), 23, "../textured.urdf");
  write(dir / "meshes/cube.dae", dae);
  dae = file_bytes(data / "meshes/cube_1_5.dae");
  dae.replace(dae.find("..%2Ftextures%2Fchecker.png"), 27, "gone.png");
  write(dir / "meshes/cube_1_5.dae", dae);
  inputs.robot = load_view_robot(dir / "textured.urdf", {}, "base_link", "tool_link");
  ViewLoaded loaded;
  const ResourceTable bad = build_view_content(inputs, &loaded);
  for (const auto& [url, resource] : bad) {
    EXPECT_EQ(url.find("/robot/mesh/texture/"), std::string::npos) << url;
  }
  ASSERT_EQ(loaded.warnings.size(), 2U);
  EXPECT_THAT(loaded.warnings[0], HasSubstr("link 'base_link' mesh 'cube.dae': image "
                                            "'checker-image' is drawn without its texture: "
                                            "'../textured.urdf'"));
  EXPECT_THAT(loaded.warnings[0], HasSubstr("is not .png, .jpg or .jpeg"));
  EXPECT_THAT(loaded.warnings[1], HasSubstr("'cube_1_5.dae'"));
  EXPECT_THAT(loaded.warnings[1], HasSubstr("'gone.png'"));
  EXPECT_THAT(loaded.warnings[1], HasSubstr("no such file"));
  EXPECT_EQ(nlohmann::json::parse(bad.at("/api/scene").body)["robot"]["warnings"].size(), 2U);
  EXPECT_THAT(bad.at("/robot/mesh/0.dae").body, ::testing::Not(HasSubstr("textured.urdf")));
}

TEST(ViewContent, AColladaMeshThatIsNotXmlIsLeftOutWithAWarning) {
  const fs::path data = fs::path(REULEAUX_VIEWER_TEST_DATA_DIR) / "textured";
  const fs::path dir = fresh_dir("broken_dae");
  fs::create_directories(dir / "meshes");
  fs::create_directories(dir / "textures");
  fs::copy_file(data / "textured.urdf", dir / "textured.urdf");
  fs::copy_file(data / "meshes/cube.dae", dir / "meshes/cube.dae");
  fs::copy_file(data / "textures/checker.png", dir / "textures/checker.png");
  write(dir / "meshes/cube_1_5.dae", "<COLLADA><library_images>");
  ViewInputs inputs;
  inputs.robot = load_view_robot(dir / "textured.urdf", {}, "base_link", "tool_link");
  ViewLoaded loaded;
  const ResourceTable table = build_view_content(inputs, &loaded);
  ASSERT_EQ(loaded.warnings.size(), 1U);
  EXPECT_THAT(loaded.warnings[0], HasSubstr("link 'arm_link' mesh 'cube_1_5.dae': not valid XML"));
  EXPECT_THAT(loaded.warnings[0], HasSubstr("the mesh is not drawn"));
  EXPECT_EQ(table.count("/robot/mesh/0.dae"), 1U);
  EXPECT_EQ(table.count("/robot/mesh/1.dae"), 0U);
  // The served URDF keeps the base's visual and drops the arm's.
  const std::string& urdf = table.at("/robot/robot.urdf").body;
  EXPECT_THAT(urdf, HasSubstr("/robot/mesh/0.dae"));
  EXPECT_THAT(urdf, ::testing::Not(HasSubstr("cube_1_5")));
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
