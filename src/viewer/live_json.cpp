// SPDX-License-Identifier: BSD-3-Clause
#include "viewer/live_json.hpp"

#include "reuleaux/core/error.hpp"

#include "viewer/json_fields.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <initializer_list>
#include <optional>

namespace reuleaux::viewer {

using nlohmann::json;

namespace {

LiveTasks read_tasks(const json& in) {
  const json& tasks = json_field(in, "tasks", &json::is_array, "request");
  if (tasks.empty() || tasks.size() > kMaxLiveTasks) {
    throw Error("request: 'tasks' must hold 1 to " + std::to_string(kMaxLiveTasks) +
                " tasks, got " + std::to_string(tasks.size()));
  }
  LiveTasks out;
  for (std::size_t i = 0; i < tasks.size(); ++i) {
    const std::string where = "request: task " + std::to_string(i);
    out.T_world_tasks.push_back(json_pose(tasks[i], where));
    std::string name = "task" + std::to_string(i);
    if (tasks[i].contains("name")) {
      const json& n = tasks[i]["name"];
      if (!n.is_string() || n.get<std::string>().empty() ||
          n.get<std::string>().size() > kMaxTaskNameLength) {
        throw Error(where + ": 'name' must be a string of 1 to " +
                    std::to_string(kMaxTaskNameLength) + " characters, got " +
                    n.dump().substr(0, 80));
      }
      name = n.get<std::string>();
    }
    out.names.push_back(std::move(name));
  }
  return out;
}

void only_keys(const json& in, std::initializer_list<const char*> keys) {
  for (const auto& item : in.items()) {
    bool known = false;
    for (const char* k : keys) {
      known = known || item.key() == k;
    }
    if (!known) {
      throw Error("request: unknown field '" + item.key().substr(0, 80) + "'");
    }
  }
}

}  // namespace

json parse_request(const std::string& body) {
  json in;
  try {
    in = json::parse(body);
  } catch (const json::exception& e) {
    throw Error(std::string("request: not valid JSON: ") + e.what());
  }
  if (!in.is_object()) {
    throw Error("request: expected a JSON object, got " + in.dump().substr(0, 80));
  }
  return in;
}

EvaluateRequest read_evaluate_request(const json& in) {
  only_keys(in, {"base", "tasks"});
  EvaluateRequest out;
  out.T_world_base =
      json_pose(json_field(in, "base", &json::is_object, "request"), "request: base");
  out.tasks = read_tasks(in);
  return out;
}

PlaceRequest read_place_request(const json& in) {
  only_keys(in, {"tasks", "method", "n", "floor_z", "refine"});
  PlaceRequest out;
  out.tasks = read_tasks(in);
  if (in.contains("method")) {
    const json& m = in["method"];
    const auto method = m.is_string() ? parse_placement_method(m.get<std::string>())
                                      : std::optional<PlacementMethod>{};
    if (!method || *method == PlacementMethod::User) {
      throw Error("request: 'method' " + m.dump().substr(0, 80) +
                  ": expected pca, grasp-reachability, ik-solution or vertical");
    }
    out.method = *method;
  }
  if (in.contains("n")) {
    const json& n = in["n"];
    if (!n.is_number_integer() || n.get<std::int64_t>() < 1 ||
        n.get<std::int64_t>() > static_cast<std::int64_t>(kMaxLiveBases)) {
      throw Error("request: 'n' must be an integer from 1 to " + std::to_string(kMaxLiveBases) +
                  ", got " + n.dump().substr(0, 80));
    }
    out.n = n.get<std::size_t>();
  }
  if (in.contains("floor_z")) {
    const json& z = in["floor_z"];
    if (!z.is_number() || !std::isfinite(z.get<double>()) || std::abs(z.get<double>()) > 1e3) {
      throw Error("request: 'floor_z' must be a number of metres within 1000, got " +
                  z.dump().substr(0, 80));
    }
    out.floor_z_m = z.get<double>();
  }
  if (in.contains("refine")) {
    if (!in["refine"].is_boolean()) {
      throw Error("request: 'refine' must be true or false, got " +
                  in["refine"].dump().substr(0, 80));
    }
    out.refine = in["refine"].get<bool>();
  }
  return out;
}

json base_to_json(const BaseEvaluation& base, const Pose& T_placed_root,
                  const std::vector<std::string>& task_names) {
  json tasks = json::array();
  for (std::size_t i = 0; i < base.tasks.size(); ++i) {
    const TaskReach& t = base.tasks[i];
    json solutions = json::array();
    for (Eigen::Index k = 0; k < t.solutions.cols(); ++k) {
      solutions.push_back(vector_json(t.solutions.col(k)));
    }
    tasks.push_back({{"name", i < task_names.size() ? task_names[i] : "task" + std::to_string(i)},
                     {"reached", t.reached},
                     {"solution_count", t.solution_count},
                     {"branch_count", t.branch_count},
                     {"quality", t.quality},
                     {"solutions", std::move(solutions)}});
  }
  return {{"pose", pose_json(base.T_world_base)},
          {"root_pose", pose_json(base.T_world_base * T_placed_root)},
          {"yaw_rad", yaw_of(base.T_world_base.linear())},
          {"reached", base.reached},
          {"task_count", base.tasks.size()},
          {"score", base.score},
          {"total_solutions", base.total_solutions},
          {"tasks", std::move(tasks)}};
}

json union_to_json(const UnionMapSummary& map) {
  json voxels = json::array();
  double d_max = 0.0;
  for (const UnionCell& v : map.cells) {
    for (const double x : {v.centre.x(), v.centre.y(), v.centre.z(), v.place_base_index}) {
      voxels.push_back(x);
    }
    d_max = std::max(d_max, v.place_base_index);
  }
  return {{"resolution_m", map.resolution_m},
          {"count", map.cells.size()},
          {"d_max", d_max},
          {"voxels", std::move(voxels)}};
}

}  // namespace reuleaux::viewer
