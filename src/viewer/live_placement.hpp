// SPDX-License-Identifier: BSD-3-Clause
#pragma once

/// @file
/// Interactive placement for the viewer: the arm, the scene and the inverse map loaded once, and
/// the endpoints the page calls while a person drags the base or the tasks (JSON in
/// viewer/live_json.hpp):
///
///     POST /api/evaluate   scores one base exactly (IK with limits, self-collision, scene)
///     POST /api/place      searches the best bases for the tasks (and their union map)
///     POST /api/report     the placement result of the user method for one base, as
///                          `reuleaux place --method user` writes it
///
/// A newer request supersedes an older one of the same endpoint: a search still running is
/// cancelled (PlacementOptions::cancel) and a request still waiting for its turn is answered
/// 204 (no content) without doing any work, so requests never pile up behind each other. Bad
/// requests get 400 with {"error": message}, problems the placement refuses (e.g. no candidate
/// base) 422.

#include "reuleaux/analysis/base_evaluation.hpp"
#include "reuleaux/core/reachability_map.hpp"
#include "reuleaux/pipeline/arm.hpp"
#include "reuleaux/pipeline/placement.hpp"
#include "reuleaux/robot/scene.hpp"

#include "viewer/http_server.hpp"
#include <nlohmann/json.hpp>

#include <atomic>
#include <cstdint>
#include <map>
#include <memory>
#include <mutex>
#include <optional>
#include <string>

namespace reuleaux::viewer {

struct LiveOptions {
  std::shared_ptr<const pipeline::Arm> arm;  ///< required
  /// Obstacles (the arm needs its collision model); nullopt: none.
  std::optional<Scene> scene;
  /// The frame the bases place: the chain base or the robot's root link.
  pipeline::PlacedFrame placed = pipeline::PlacedFrame::ArmBase;
  /// The inverse reachability map the searches use; nullopt: /api/place answers 422.
  std::optional<ReachabilityMap> irm;
  std::size_t threads = 0;  ///< of a search; 0 = hardware concurrency
};

class LivePlacement {
 public:
  /// Throws reuleaux::Error as PlacementSetup does (a scene without collision model).
  explicit LivePlacement(LiveOptions options);
  LivePlacement(const LivePlacement&) = delete;
  LivePlacement& operator=(const LivePlacement&) = delete;
  LivePlacement(LivePlacement&&) = delete;
  LivePlacement& operator=(LivePlacement&&) = delete;
  ~LivePlacement();

  /// The endpoints, for ServerOptions::post. They refer to this object.
  [[nodiscard]] std::map<std::string, PostHandler> endpoints();

  /// What the page needs to know: {"place": "arm"|"root", "methods": [...] (empty without an
  /// inverse map), "joint_names", "collision", "scene": bool, "max_tasks", "max_bases"}.
  [[nodiscard]] nlohmann::json describe() const;

  [[nodiscard]] PostReply evaluate(const std::string& body);
  [[nodiscard]] PostReply place(const std::string& body);
  [[nodiscard]] PostReply report(const std::string& body);

 private:
  /// Requests of one endpoint: the newest wins.
  struct Lane {
    std::mutex mutex;                      ///< held by the request being worked on
    std::atomic<std::uint64_t> latest{0};  ///< number of the newest request
    std::atomic<bool> cancel{false};       ///< tells the running search to stop
  };

  LiveOptions options_;
  std::unique_ptr<pipeline::PlacementSetup> setup_;
  std::optional<UnionMapSource> union_source_;  // options_.irm prepared once for every search
  Pose T_placed_root_ = Pose::Identity();
  std::unique_ptr<EvaluationWorkspace> workspace_;  ///< of evaluate(), under evaluate_lane_
  Lane evaluate_lane_;
  Lane place_lane_;
  Lane report_lane_;
};

}  // namespace reuleaux::viewer
