// SPDX-License-Identifier: BSD-3-Clause
// reuleaux view: a local web server showing the robot, maps, tasks, scene and placement result
// in the browser, or one self-contained HTML page of them (--export).

#include "reuleaux/core/error.hpp"
#include "reuleaux/pipeline/robot.hpp"

#include "commands.hpp"
#include "option_checks.hpp"
#include "options.hpp"

#ifdef REULEAUX_HAVE_VIEWER
#include "reuleaux/io/scene_loader.hpp"
#include "reuleaux/pipeline/arm.hpp"

#include "viewer/html_export.hpp"
#include "viewer/http_server.hpp"
#include "viewer/live_placement.hpp"
#include "viewer/view_content.hpp"

#include <filesystem>
#include <iostream>
#include <memory>
#include <system_error>
#ifdef __GLIBC__
#include <malloc.h>
#endif
#endif

#include <string>
#include <vector>

namespace reuleaux::cli {

namespace {

struct ViewArgs {
  RobotArgs robot;
  SolverArgs solver;
  bool no_live = false;
  std::vector<std::string> maps;
  std::string tasks;
  std::string scene;
  std::string placement;
  std::string place;
  std::vector<double> base_pose;  ///< x y z roll pitch yaw
  std::string host = "127.0.0.1";
  int port = 0;
  std::string export_file;
  std::string assets;
  bool no_union = false;
};

#ifdef REULEAUX_HAVE_VIEWER

/// The built viewer: --assets, else next to the program (installed copy), else the build tree.
std::filesystem::path find_assets(const std::string& given) {
  if (!given.empty()) {
    return given;
  }
  std::error_code ec;
  const std::filesystem::path exe = std::filesystem::read_symlink("/proc/self/exe", ec);
  if (!ec) {
    const auto installed = exe.parent_path() / ".." / "share" / "reuleaux" / "viewer";
    if (std::filesystem::is_regular_file(installed / "index.html", ec)) {
      return installed.lexically_normal();
    }
  }
  const std::filesystem::path built = REULEAUX_VIEWER_BUILD_ASSETS;
  if (std::filesystem::is_regular_file(built / "index.html", ec)) {
    return built;
  }
  throw Error("view: the viewer's files are not installed (looked in " +
              (exe.parent_path() / ".." / "share" / "reuleaux" / "viewer").string() + " and " +
              built.string() + "); give --assets DIR");
}

/// The interactive placement of a served page: the arm (with its collision model for the
/// scene), the scene and the first inverse map, loaded once.
std::unique_ptr<viewer::LivePlacement> make_live(
    const ViewArgs& a, const std::shared_ptr<const pipeline::Robot>& robot,
    viewer::ViewLoaded& loaded) {
  pipeline::ArmOptions arm_opts = arm_options(a.solver);
  arm_opts.collision_model = !a.scene.empty();
  viewer::LiveOptions live;
  live.arm = std::make_shared<const pipeline::Arm>(robot, arm_opts);
  print_arm_notes(*live.arm, false);  // the robot's own warnings are printed when it is loaded
  if (!a.scene.empty()) {
    live.scene = io::load_scene(a.scene, &robot->model);
  }
  live.placed =
      loaded.place == "root" ? pipeline::PlacedFrame::RobotRoot : pipeline::PlacedFrame::ArmBase;
  if (!loaded.inverse_maps.empty()) {
    live.irm = std::move(loaded.inverse_maps.front());
  }
  return std::make_unique<viewer::LivePlacement>(std::move(live));
}

int run_view(const ViewArgs& a) {
  viewer::ViewInputs inputs;
  std::shared_ptr<const pipeline::Robot> robot;
  if (!a.robot.urdf.empty()) {
    robot = pipeline::load_robot(robot_request(a.robot));
    print_warnings(robot->warnings);
    inputs.robot = viewer::ViewRobot{a.robot.urdf, robot->model, robot->chain_options};
  }
  if (!a.base_pose.empty()) {
    const auto& p = a.base_pose;
    inputs.T_world_root = pipeline::pose_from_xyz_rpy(p[0], p[1], p[2], p[3], p[4], p[5]);
  }
  inputs.maps.assign(a.maps.begin(), a.maps.end());
  inputs.tasks = a.tasks;
  inputs.scene = a.scene;
  inputs.placement = a.placement;
  inputs.place = a.place;
  inputs.union_maps = !a.no_union;

  viewer::ViewLoaded loaded;
  viewer::ResourceTable table = viewer::build_view_content(inputs, &loaded);
  print_warnings(loaded.warnings);
  viewer::add_asset_folder(table, find_assets(a.assets));
  if (!a.export_file.empty()) {
    viewer::save_html(table, a.export_file);
    std::cout << "wrote " << a.export_file << '\n';
    return kExitOk;
  }
#ifdef __GLIBC__
  // The server's many threads (connections, search workers) would each get a malloc arena of
  // their own, whose freed memory is kept: with two the memory stays flat under a flood of
  // searches instead of growing towards one arena per thread.
  mallopt(M_ARENA_MAX, 2);
#endif
  viewer::ServerOptions server;
  server.host = a.host;
  server.port = a.port;
#ifdef __GLIBC__
  // After a burst of searches the freed memory is given back: the server's footprint returns
  // to what it holds (its maps and scene) instead of staying at the burst's peak.
  server.on_idle = [] { malloc_trim(0); };
#endif
  std::unique_ptr<viewer::LivePlacement> live;
  if (robot && !a.no_live) {
    live = make_live(a, robot, loaded);
    viewer::add_live_description(table, live->describe().dump());
    server.post = live->endpoints();
  }
  const std::string shown_host =
      a.host.find(':') != std::string::npos ? "[" + a.host + "]" : a.host;
  viewer::serve(table, server, [&shown_host](int port) {
    std::cout << "serving http://" << shown_host << ':' << port << "/" << std::endl;
  });
  return kExitOk;
}

#endif

}  // namespace

void add_view_command(CLI::App& app, Action& run) {
  CLI::App* cmd = app.add_subcommand(
      "view", "Show the robot, maps, tasks, scene and base placement in a web browser");
  auto args = std::make_shared<ViewArgs>();
  cmd->add_option("maps", args->maps,
                  "Map files to show: reachability, inverse reachability, capability");
  add_robot_options(*cmd, args->robot, RobotPositional::NotAllowed, false);
  add_solver_options(*cmd, args->solver);
  cmd->add_flag("--no-live", args->no_live,
                "Serve no interactive placement (no dragging of the base or the tasks)");
  cmd->add_option("--tasks", args->tasks, "Task poses (YAML, JSON or CSV)");
  cmd->add_option("--scene", args->scene, "Obstacle scene (YAML)");
  cmd->add_option("--placement", args->placement, "Result of 'reuleaux place' (JSON)");
  cmd->add_option("--place", args->place,
                  "Frame the placement's bases are: arm (the chain base) or root (the robot's root "
                  "link); default as 'reuleaux place' (root for --method vertical, else arm)")
      ->check(one_of({"arm", "root"}));
  cmd->add_option("--base-pose", args->base_pose,
                  "Pose of the robot's root link in the world: x y z roll pitch yaw (m, rad)")
      ->expected(6)
      ->check(finite_in(-1e6, 1e6));
  cmd->add_flag("--no-union", args->no_union,
                "Do not show the union map of each inverse map with the tasks");
  cmd->add_option("--host", args->host,
                  "Address to listen on (default 127.0.0.1: this machine only)");
  cmd->add_option("--port", args->port, "Port to listen on (0: any free port)")
      ->check(CLI::Range(0, 65535));
  cmd->add_option("--export", args->export_file,
                  "Write one self-contained HTML page (opens with no server) instead of serving");
  cmd->add_option("--assets", args->assets,
                  "Folder of the built viewer (default: the installed one)");
  set_house_style(*cmd);
  cmd->callback([args, &run] {
#ifdef REULEAUX_HAVE_VIEWER
    run = [args] { return run_view(*args); };
#else
    run = []() -> int {
      throw Error("view: this reuleaux was built without the viewer (REULEAUX_BUILD_VIEWER)");
    };
#endif
  });
}

}  // namespace reuleaux::cli
