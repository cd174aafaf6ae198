// SPDX-License-Identifier: BSD-3-Clause
// Task files: YAML, JSON and CSV, frames, paths, and the messages of bad files.

#include "reuleaux/core/error.hpp"
#include "reuleaux/io/task_file.hpp"

#include "support/planar.hpp"
#include "support/test_support.hpp"
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <numbers>

namespace reuleaux {
namespace {

using ::testing::AllOf;
using ::testing::HasSubstr;
using ::testing::ThrowsMessage;

io::TaskSet yaml(const std::string& text, const io::TaskFrames& f = io::world_frames()) {
  return io::parse_task_yaml(text, "tasks.yaml", f);
}
io::TaskSet csv(const std::string& text, const io::TaskFrames& f = io::world_frames()) {
  return io::parse_task_csv(text, "tasks.csv", f);
}

Pose expected_pose(const Vector3& p, const Eigen::Quaterniond& q) {
  Pose T = Pose::Identity();
  T.linear() = q.toRotationMatrix();
  T.translation() = p;
  return T;
}

TEST(TaskFile, ReadsYamlWithQuaternionsRpyAndRobotFrames) {
  const RobotModel arm = test::planar_arm({0.5, 0.4, 0.1});
  const io::TaskFrames frames = io::robot_frames(arm);
  const io::TaskSet t = yaml(R"(
frame: world
tasks:
  - name: pick
    position: [0.5, 0.1, 0.8]
    orientation: [0, 0, 0.7071067811865476, 0.7071067811865476]
  - position: [1, 2, 3]
    rpy: [0.1, 0.2, 0.3]
  - name: at_tip
    frame: tip
    position: [0, 0, 0.1]
    orientation: [0, 0, 0, 1]
)",
                             frames);
  ASSERT_EQ(t.T_world_task.size(), 3U);
  EXPECT_EQ(t.names[0], "pick");
  EXPECT_EQ(t.names[1], "task1");
  EXPECT_TRUE(test::pose_near(
      t.T_world_task[0],
      expected_pose(Vector3(0.5, 0.1, 0.8),
                    Eigen::Quaterniond(Eigen::AngleAxisd(std::numbers::pi / 2, Vector3::UnitZ()))),
      1e-12, 1e-12));
  const Eigen::Quaterniond rpy(Eigen::AngleAxisd(0.3, Vector3::UnitZ()) *
                               Eigen::AngleAxisd(0.2, Vector3::UnitY()) *
                               Eigen::AngleAxisd(0.1, Vector3::UnitX()));
  EXPECT_TRUE(
      test::pose_near(t.T_world_task[1], expected_pose(Vector3(1, 2, 3), rpy), 1e-12, 1e-12));
  // The tip of the stretched planar arm is at x = 1.0 at the default state.
  EXPECT_TRUE(t.T_world_task[2].translation().isApprox(Vector3(1.0, 0.0, 0.1), 1e-12));
}

TEST(TaskFile, ReadsJsonAndPaths) {
  const io::TaskSet t = yaml(R"({
  "tasks": [{"name": "a", "position": [0, 0, 1], "orientation": [0, 0, 0, 1]}],
  "paths": [{"name": "seam", "step": 0.1,
             "start": {"position": [0, 0, 0], "rpy": [0, 0, 0]},
             "segments": [{"line": {"to": [0.3, 0, 0]}},
                          {"arc": {"centre": [0.3, 0.1, 0], "axis": [0, 0, 1],
                                   "angle": 3.141592653589793}}]}]
})");
  // 1 task + path: start, 3 line samples, then the arc: 0.1 pi = 0.314 m long, but the tool
  // turns by pi, so the default 0.1 rad angular step splits it into ceil(10 pi) = 32 parts.
  ASSERT_EQ(t.T_world_task.size(), 1U + 1U + 3U + 32U);
  EXPECT_EQ(t.names[1], "seam[0]");
  EXPECT_TRUE(t.T_world_task[4].translation().isApprox(Vector3(0.3, 0.0, 0.0), 1e-12));
  EXPECT_TRUE(t.T_world_task.back().translation().isApprox(Vector3(0.3, 0.2, 0.0), 1e-12));
}

TEST(TaskFile, ReadsCsvWithEitherOrientationForm) {
  const io::TaskSet q =
      csv("# a comment\n"
          "name, x, y, z, qx, qy, qz, qw\n"
          "a, 1, 2, 3, 0, 0, 0, 1\n"
          "\n"
          "b, 4, 5, 6, 1, 0, 0, 0\n");
  ASSERT_EQ(q.T_world_task.size(), 2U);
  EXPECT_EQ(q.names[1], "b");
  EXPECT_TRUE(q.T_world_task[1].linear().isApprox(
      Eigen::AngleAxisd(std::numbers::pi, Vector3::UnitX()).toRotationMatrix(), 1e-12));
  const io::TaskSet r = csv("x,y,z,roll,pitch,yaw\n0,0,0,0,0,1.5\n");
  EXPECT_TRUE(r.T_world_task[0].linear().isApprox(
      Eigen::AngleAxisd(1.5, Vector3::UnitZ()).toRotationMatrix(), 1e-12));
}

TEST(TaskFile, NonFiniteValuesAreReportedWithTheirPlace) {
  EXPECT_THAT(
      [] {
        (void)yaml(
            "tasks:\n  - name: p\n    position: [0, .nan, 1]\n"
            "    orientation: [0, 0, 0, 1]\n");
      },
      ThrowsMessage<Error>(AllOf(HasSubstr("tasks.yaml: line 3"), HasSubstr("task 0 ('p')"),
                                 HasSubstr("position has a non-finite value (nan)"))));
  EXPECT_THAT([] { (void)csv("x,y,z,qx,qy,qz,qw\n0,0,0,0,0,0,1\n1,nan,0,0,0,0,1\n"); },
              ThrowsMessage<Error>(AllOf(HasSubstr("tasks.csv: line 3: task 1"),
                                         HasSubstr("non-finite value (nan)"))));
}

TEST(TaskFile, NonUnitQuaternionsAreRejectedWithTheTolerance) {
  EXPECT_THAT(
      [] { (void)yaml("tasks:\n  - position: [0, 0, 0]\n    orientation: [0, 0, 0, 1.2]\n"); },
      ThrowsMessage<Error>(AllOf(HasSubstr("line 3"), HasSubstr("task 0"),
                                 HasSubstr("has norm 1.2"),
                                 HasSubstr("unit length within 0.001"))));
  // Within the tolerance the quaternion is accepted and normalised.
  const io::TaskSet t =
      yaml("tasks:\n  - position: [0, 0, 0]\n    orientation: [0, 0, 0, 1.0005]\n");
  EXPECT_NEAR(Eigen::Quaterniond(t.T_world_task[0].linear()).norm(), 1.0, 1e-12);
}

TEST(TaskFile, UnknownFramesListTheKnownOnes) {
  EXPECT_THAT(
      [] {
        (void)yaml(
            "tasks:\n  - frame: table\n    position: [0, 0, 0]\n"
            "    orientation: [0, 0, 0, 1]\n");
      },
      ThrowsMessage<Error>(AllOf(HasSubstr("tasks.yaml: line 2"),
                                 HasSubstr("unknown frame 'table' (known: world)"))));
  EXPECT_THAT([] { (void)csv("frame,x,y,z,qx,qy,qz,qw\nshelf,0,0,0,0,0,0,1\n"); },
              ThrowsMessage<Error>(HasSubstr("line 2: task 0: unknown frame 'shelf'")));
}

TEST(TaskFile, EmptyFilesAreRejected) {
  EXPECT_THAT([] { (void)yaml(""); }, ThrowsMessage<Error>(HasSubstr("tasks.yaml: no tasks")));
  EXPECT_THAT([] { (void)yaml("tasks: []\n"); },
              ThrowsMessage<Error>(HasSubstr("tasks.yaml: no tasks")));
  EXPECT_THAT([] { (void)csv("# nothing\n"); },
              ThrowsMessage<Error>(HasSubstr("tasks.csv: no tasks")));
  EXPECT_THAT([] { (void)csv("x,y,z,qx,qy,qz,qw\n"); },
              ThrowsMessage<Error>(HasSubstr("tasks.csv: no tasks (only a header)")));
}

TEST(TaskFile, MalformedFilesNameTheLine) {
  EXPECT_THAT(
      [] { (void)yaml("tasks:\n  - position: [0, 0\n  - x\n"); },
      ThrowsMessage<Error>(AllOf(HasSubstr("tasks.yaml: line"), HasSubstr("malformed file"))));
  EXPECT_THAT([] { (void)yaml("tasks:\n  - position: [0, 0]\n    orientation: [0, 0, 0, 1]\n"); },
              ThrowsMessage<Error>(HasSubstr("line 2: task 0: position: expected a list of 3")));
  EXPECT_THAT(
      [] { (void)yaml("tasks:\n  - position: [0, a, 0]\n    orientation: [0, 0, 0, 1]\n"); },
      ThrowsMessage<Error>(HasSubstr("position: 'a' is not a number")));
  EXPECT_THAT([] { (void)yaml("tasks:\n  - position: [0, 0, 0]\n"); },
              ThrowsMessage<Error>(HasSubstr("missing 'orientation'")));
  EXPECT_THAT([] { (void)yaml("task:\n  - position: [0, 0, 0]\n"); },
              ThrowsMessage<Error>(HasSubstr("line 1: unknown key 'task'")));
  EXPECT_THAT([] { (void)csv("x,y,z,qx,qy,qz,qw\n1,2,3\n"); },
              ThrowsMessage<Error>(HasSubstr("line 2: task 0: expected 7 values")));
  EXPECT_THAT([] { (void)csv("a,b,c\n1,2,3\n"); },
              ThrowsMessage<Error>(HasSubstr("line 1: header: needs columns x, y, z")));
}

TEST(TaskFile, LoadsByExtension) {
  const std::filesystem::path dir = ::testing::TempDir();
  const std::filesystem::path good = dir / "reuleaux_tasks.json";
  std::ofstream(good) << R"([{"position": [1, 2, 3], "orientation": [0, 0, 0, 1]}])";
  EXPECT_EQ(io::load_task_file(good, io::world_frames()).T_world_task.size(), 1U);
  const std::filesystem::path bad = dir / "reuleaux_tasks.xml";
  std::ofstream(bad) << "x";
  EXPECT_THAT([&] { (void)io::load_task_file(bad, io::world_frames()); },
              ThrowsMessage<Error>(HasSubstr("unknown task file type '.xml'")));
  EXPECT_THAT([&] { (void)io::load_task_file(dir / "missing.yaml", io::world_frames()); },
              ThrowsMessage<Error>(HasSubstr("missing.yaml: task file does not exist")));
}

// One pose per line, no header: x y z qx qy qz qw, by commas or spaces, in .txt or .csv.
TEST(TaskFile, PoseListsWithoutHeaderAreRead) {
  const std::filesystem::path dir = ::testing::TempDir();
  const std::filesystem::path txt = dir / "reuleaux_poses.txt";
  std::ofstream(txt) << "# x y z qx qy qz qw\n0.5 0.1 .3 0 0 0 1\n\n-1,2, 3e-1, 1,0,0,0\n";
  const io::TaskSet set = io::load_task_file(txt, io::world_frames());
  ASSERT_EQ(set.T_world_task.size(), 2U);
  EXPECT_TRUE(set.T_world_task[0].translation().isApprox(Vector3(0.5, 0.1, 0.3)));
  EXPECT_TRUE(set.T_world_task[0].linear().isIdentity(1e-12));
  EXPECT_TRUE(set.T_world_task[1].translation().isApprox(Vector3(-1.0, 2.0, 0.3)));
  EXPECT_TRUE(set.T_world_task[1].linear().isApprox(
      Eigen::Matrix3d(Eigen::AngleAxisd(3.14159265358979323846, Vector3::UnitX()))));
  EXPECT_EQ(set.names[1], "task1");
  EXPECT_THAT(
      [&] {
        (void)io::parse_task_csv("1 2 3 0 0 0 1\n1 2 3 0 0 1\n", "p.csv", io::world_frames());
      },
      ThrowsMessage<Error>(HasSubstr("p.csv: line 2: task 1: expected 7 values (x y z qx "
                                     "qy qz qw), got 6")));
  EXPECT_THAT([&] { (void)io::parse_task_csv("1 2 3 0 0 0 2\n", "p.csv", io::world_frames()); },
              ThrowsMessage<Error>(HasSubstr("has norm 2")));
  EXPECT_THAT(
      [&] {
        (void)io::parse_task_csv("1 2 3 0 0 0 1\n1 2 x 0 0 0 1\n", "p.csv", io::world_frames());
      },
      ThrowsMessage<Error>(HasSubstr("column 'z': 'x' is not a number")));
}

TEST(TaskFile, DecimalsWithALeadingDotAreReadAsWritten) {
  // YAML floats may start with a dot; .inf and .nan are YAML's spellings (and are refused).
  const io::TaskSet t = yaml("tasks:\n  - {position: [.4, -.2, +.3], orientation: [0, 0, 0, 1]}\n");
  ASSERT_EQ(t.T_world_task.size(), 1U);
  EXPECT_EQ(t.T_world_task[0].translation(), Vector3(0.4, -0.2, 0.3));
  const io::TaskSet c = csv("x,y,z,roll,pitch,yaw\n.5,-.25,1e-1,0,0,0\n");
  EXPECT_EQ(c.T_world_task[0].translation(), Vector3(0.5, -0.25, 0.1));
  EXPECT_THAT(
      [] { (void)yaml("tasks:\n  - {position: [.4, -.inf, 0], orientation: [0, 0, 0, 1]}\n"); },
      ThrowsMessage<Error>(HasSubstr("position has a non-finite value (-inf)")));
  EXPECT_THAT(
      [] { (void)yaml("tasks:\n  - {position: [.4, 0x10, 0], orientation: [0, 0, 0, 1]}\n"); },
      ThrowsMessage<Error>(HasSubstr("'0x10' is not a number")));
}

TEST(TaskFile, PathsThatWouldNeedTooManySamplesAreRefusedBeforeSampling) {
  const std::string start =
      "paths:\n  - name: p\n    start: {position: [1, 0, 0], rpy: [0, 0, 0]}\n";
  for (const std::string& bad :
       {start + "    step: 1e-300\n    segments: [{line: {to: [2, 0, 0]}}]\n",
        start + "    step: 1e-9\n    segments: [{line: {to: [2, 0, 0]}}]\n",
        start + "    segments: [{arc: {centre: [0, 0, 0], angle: 1e300}}]\n",
        start + "    segments: [{arc: {centre: [0, 0, 0], angle: 1e7}}]\n"}) {
    EXPECT_THAT([&] { (void)yaml(bad); },
                ThrowsMessage<Error>(AllOf(HasSubstr("tasks.yaml: line 2: path 0 ('p')"),
                                           HasSubstr("samples"), HasSubstr("use a larger step"))))
        << bad;
  }
  // The same path at a sensible step: 1 m at 0.25 m gives the start and 4 samples.
  EXPECT_EQ(
      yaml(start + "    step: 0.25\n    segments: [{line: {to: [2, 0, 0]}}]\n").T_world_task.size(),
      5U);
}

TEST(TaskFile, TheTaskCountIsBounded) {
  io::TaskFileOptions options;
  options.max_tasks = 2;
  std::string text = "tasks:\n";
  for (int i = 0; i < 3; ++i) {
    text += "  - {position: [0, 0, 0], orientation: [0, 0, 0, 1]}\n";
  }
  EXPECT_THAT([&] { (void)io::parse_task_yaml(text, "many.yaml", io::world_frames(), options); },
              ThrowsMessage<Error>(HasSubstr("many.yaml: line 4: task 2: more than 2 tasks")));
}

TEST(TaskFile, TasksThatAreNotMapsAreNamed) {
  EXPECT_THAT([] { (void)yaml("tasks:\n  - 5\n"); },
              ThrowsMessage<Error>(HasSubstr("line 2: task 0: expected a map")));
}

}  // namespace
}  // namespace reuleaux
