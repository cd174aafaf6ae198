// SPDX-License-Identifier: BSD-3-Clause
// Unit tests of interactive placement on the server side: the endpoints' JSON against the
// pipeline called directly (the numbers `reuleaux place --method user` gives), their refusal of
// malformed requests, and superseded searches.

#include "reuleaux/core/error.hpp"
#include "reuleaux/core/inverse_reachability.hpp"
#include "reuleaux/core/union_map.hpp"
#include "reuleaux/pipeline/arm.hpp"
#include "reuleaux/pipeline/map_build.hpp"
#include "reuleaux/pipeline/placement.hpp"

#include "viewer/live_json.hpp"
#include "viewer/live_placement.hpp"
#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <filesystem>
#include <limits>
#include <numbers>
#include <thread>
#include <vector>

namespace reuleaux::viewer {
namespace {

using nlohmann::json;
using ::testing::HasSubstr;
using ::testing::ThrowsMessage;

/// The UR5-like arm; the searches are tested without self-collision (quick in the sanitizer
/// build), the evaluation with it.
std::shared_ptr<const pipeline::Arm> ur5_like_arm(bool self_collision = true) {
  pipeline::RobotRequest r;
  r.urdf = std::filesystem::path(REULEAUX_DATA_DIR) / "robots/ur5_like/ur5_like.urdf";
  r.tip_link = "tool0";
  pipeline::ArmOptions o;
  o.self_collision = self_collision;
  return std::make_shared<const pipeline::Arm>(pipeline::load_robot(r), o);
}

const ReachabilityMap& small_irm(const pipeline::Arm& arm) {
  // Built once for the tests of this file (a map of a few hundred poses).
  static const ReachabilityMap irm = [&arm] {
    pipeline::MapBuildRequest b;
    b.resolution_m = 0.25;
    b.radius_m = 0.75;
    b.sampling = "fibonacci:6";
    b.threads = 2;
    return invert_map(*pipeline::build_reachability_map(arm, b).map);
  }();
  return irm;
}

json task(const char* name, double x, double y, double z) {
  // Tool z axis pointing down: a rotation of pi about x.
  return {{"name", name}, {"position", {x, y, z}}, {"orientation_xyzw", {1.0, 0.0, 0.0, 0.0}}};
}

json tasks3() {
  return json::array(
      {task("a", 0.5, 0.2, 0.3), task("b", 0.55, 0.0, 0.3), task("far", 2.5, 0, 0.3)});
}

json pose(double x, double y, double z) {
  return {{"position", {x, y, z}}, {"orientation_xyzw", {0.0, 0.0, 0.0, 1.0}}};
}

Pose pose_of(const json& j) {
  Pose T = Pose::Identity();
  T.translation() = Vector3(j["position"][0].get<double>(), j["position"][1].get<double>(),
                            j["position"][2].get<double>());
  const auto& q = j["orientation_xyzw"];
  T.linear() = Eigen::Quaterniond(q[3].get<double>(), q[0].get<double>(), q[1].get<double>(),
                                  q[2].get<double>())
                   .toRotationMatrix();
  return T;
}

std::vector<Pose> poses_of(const json& tasks) {
  std::vector<Pose> out;
  for (const json& t : tasks) {
    out.push_back(pose_of(t));
  }
  return out;
}

TEST(LiveJson, MalformedRequestsNameTheFieldAndTheValue) {
  const auto refused = [](const std::string& body, const std::string& what) {
    EXPECT_THAT([&] { (void)read_place_request(parse_request(body)); },
                ThrowsMessage<Error>(HasSubstr(what)))
        << body;
  };
  refused("{not json", "not valid JSON");
  refused("[1, 2]", "expected a JSON object");
  refused(R"({"method": "pca"})", "'tasks'");
  refused(R"({"tasks": []})", "1 to 200 tasks, got 0");
  refused(R"({"tasks": [{"position": [0, 0], "orientation_xyzw": [0, 0, 0, 1]}]})",
          "task 0 position: expected 3 numbers");
  refused(R"({"tasks": [{"position": [0, 0, "x"], "orientation_xyzw": [0, 0, 0, 1]}]})",
          "value \"x\" is not a finite number");
  refused(R"({"tasks": [{"position": [0, 0, 0], "orientation_xyzw": [0, 0, 0, 2]}]})",
          "not a unit quaternion (norm 2");
  refused(R"({"tasks": [{"name": 7, "position": [0, 0, 0], "orientation_xyzw": [0, 0, 0, 1]}]})",
          "task 0: 'name'");
  const std::string one = R"("tasks": [{"position": [0, 0, 0], "orientation_xyzw": [0, 0, 0, 1]}])";
  refused("{" + one + R"(, "method": "user"})", "'method' \"user\"");
  refused("{" + one + R"(, "n": 0})", "'n' must be an integer from 1 to 20, got 0");
  refused("{" + one + R"(, "n": 21})", "got 21");
  refused("{" + one + R"(, "floor_z": "low"})", "'floor_z'");
  refused("{" + one + R"(, "colour": 1})", "unknown field 'colour'");
  json many = json::array();
  for (int i = 0; i < 201; ++i) {
    many.push_back(task("t", 0, 0, 0));
  }
  refused(json{{"tasks", many}}.dump(), "got 201");
  EXPECT_THAT([&] { (void)read_evaluate_request(parse_request("{" + one + "}")); },
              ThrowsMessage<Error>(HasSubstr("'base'")));

  const PlaceRequest ok =
      read_place_request(parse_request("{" + one + R"(, "method": "vertical", "n": 4})"));
  EXPECT_EQ(ok.method, PlacementMethod::Vertical);
  EXPECT_EQ(ok.n, 4U);
  EXPECT_EQ(ok.tasks.names, std::vector<std::string>{"task0"});
}

// The answer of /api/evaluate carries the numbers of the user method for that base, and its
// root pose is the base composed with the placed frame's root.
TEST(LivePlacement, EvaluateAnswersTheUserMethodsNumbers) {
  const auto arm = ur5_like_arm();
  LivePlacement live(LiveOptions{arm, std::nullopt, pipeline::PlacedFrame::ArmBase, {}, 1});
  const json base = pose(0.05, -0.02, 0.0);
  const PostReply r = live.evaluate(json{{"base", base}, {"tasks", tasks3()}}.dump());
  ASSERT_EQ(r.status, 200) << r.body;
  const json answer = json::parse(r.body);

  const pipeline::PlacementSetup setup(arm, poses_of(tasks3()), {}, PlacementMethod::User);
  PlacementOptions o;
  o.method = PlacementMethod::User;
  o.user_bases = {pose_of(base)};
  o.threads = 1;
  const BaseEvaluation ref = setup.place(ReachabilityMap{}, o).bases.at(0);
  EXPECT_EQ(answer["reached"], ref.reached);
  EXPECT_EQ(answer["reached"], 2);
  EXPECT_DOUBLE_EQ(answer["score"].get<double>(), ref.score);
  EXPECT_EQ(answer["total_solutions"], ref.total_solutions);
  ASSERT_EQ(answer["tasks"].size(), 3U);
  for (std::size_t i = 0; i < 3; ++i) {
    EXPECT_EQ(answer["tasks"][i]["reached"], ref.tasks[i].reached);
    EXPECT_EQ(answer["tasks"][i]["solution_count"], ref.tasks[i].solution_count);
    EXPECT_EQ(answer["tasks"][i]["solutions"].size(),
              static_cast<std::size_t>(ref.tasks[i].solutions.cols()));
  }
  EXPECT_EQ(answer["tasks"][2]["name"], "far");
  EXPECT_EQ(answer["joint_names"], json(arm->chain().joint_names()));
  const Pose T_world_root = pose_of(base) * arm->chain().T_root_base().inverse();
  EXPECT_TRUE(pose_of(answer["root_pose"]).isApprox(T_world_root, 1e-9));

  const PostReply bad = live.evaluate(R"({"base": {"position": [0, 0, 0]}, "tasks": []})");
  EXPECT_EQ(bad.status, 400);
  EXPECT_THAT(json::parse(bad.body)["error"].get<std::string>(), HasSubstr("orientation_xyzw"));
  EXPECT_EQ(live.evaluate("").status, 400);
}

// /api/place finds bases as place_base does, each scored as /api/evaluate scores it, with every
// voxel of the union map; /api/report writes the user method's placement result.
TEST(LivePlacement, PlaceAndReportAgreeWithThePipeline) {
  const auto arm = ur5_like_arm(false);
  const ReachabilityMap& irm = small_irm(*arm);
  LivePlacement live(LiveOptions{arm, std::nullopt, pipeline::PlacedFrame::ArmBase, irm, 2});
  const json tasks = json::array({task("a", 1.0, 0.3, 0.4), task("b", 1.1, 0.1, 0.4)});
  const PostReply r = live.place(json{{"tasks", tasks}, {"method", "pca"}, {"n", 2}}.dump());
  ASSERT_EQ(r.status, 200) << r.body;
  const json answer = json::parse(r.body);

  const pipeline::PlacementSetup setup(arm, poses_of(tasks), {}, PlacementMethod::Pca);
  PlacementOptions o;
  o.n_bases = 2;
  o.threads = 2;
  const PlacementResult ref = setup.place(irm, o);
  ASSERT_EQ(answer["bases"].size(), ref.bases.size());
  ASSERT_FALSE(ref.bases.empty());
  for (std::size_t i = 0; i < ref.bases.size(); ++i) {
    const json& b = answer["bases"][i];
    EXPECT_TRUE(pose_of(b["pose"]).isApprox(ref.bases[i].T_world_base, 1e-9));
    EXPECT_DOUBLE_EQ(b["score"].get<double>(), ref.bases[i].score);
    const json e =
        json::parse(live.evaluate(json{{"base", b["pose"]}, {"tasks", tasks}}.dump()).body);
    EXPECT_EQ(e["reached"], b["reached"]);
    EXPECT_NEAR(e["score"].get<double>(), b["score"].get<double>(), 1e-9);
  }
  UnionMapOptions umo;
  umo.keep_voxels = std::numeric_limits<std::size_t>::max();
  const UnionMap um = build_union_map(poses_of(tasks), irm, umo);
  EXPECT_EQ(answer["union"]["count"], um.occupied_voxels);
  EXPECT_EQ(answer["union"]["voxels"].size(), 4 * um.occupied_voxels);

  const PostReply rep =
      live.report(json{{"base", answer["bases"][0]["pose"]}, {"tasks", tasks}}.dump());
  ASSERT_EQ(rep.status, 200) << rep.body;
  const json report = json::parse(rep.body);
  EXPECT_EQ(report["method"], "user");
  EXPECT_EQ(report["bases"][0]["reached"], answer["bases"][0]["reached"]);
  EXPECT_NEAR(report["bases"][0]["score"].get<double>(), answer["bases"][0]["score"].get<double>(),
              1e-6);
  EXPECT_EQ(report["tasks"][1]["name"], "b");

  LivePlacement no_map(LiveOptions{arm, std::nullopt, pipeline::PlacedFrame::ArmBase, {}, 1});
  const PostReply refused = no_map.place(json{{"tasks", tasks}}.dump());
  EXPECT_EQ(refused.status, 422);
  EXPECT_TRUE(no_map.describe()["methods"].empty());
  EXPECT_EQ(live.describe()["methods"].size(), 4U);
}

// Many searches at once: each is answered (200, or 204 when a newer one superseded it), none
// fails, and the next one runs normally (no cancel flag left set).
TEST(LivePlacement, NewerSearchesSupersedeOlderOnes) {
  const auto arm = ur5_like_arm(false);
  LivePlacement live(
      LiveOptions{arm, std::nullopt, pipeline::PlacedFrame::ArmBase, small_irm(*arm), 1});
  const std::string body =
      json{{"tasks", json::array({task("a", 1.0, 0.3, 0.4), task("b", 1.1, 0.1, 0.4)})}}.dump();
  std::vector<int> status(12, 0);
  std::vector<std::thread> threads;
  for (std::size_t i = 0; i < status.size(); ++i) {
    threads.emplace_back([&, i] { status[i] = live.place(body).status; });
  }
  for (std::thread& t : threads) {
    t.join();
  }
  int ok = 0;
  for (const int s : status) {
    EXPECT_TRUE(s == 200 || s == 204) << s;
    ok += s == 200 ? 1 : 0;
  }
  EXPECT_GE(ok, 1);
  EXPECT_EQ(live.place(body).status, 200);
}

}  // namespace
}  // namespace reuleaux::viewer
