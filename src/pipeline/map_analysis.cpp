// SPDX-License-Identifier: BSD-3-Clause
#include "reuleaux/pipeline/map_analysis.hpp"

#include "reuleaux/core/error.hpp"
#include "reuleaux/core/sphere_sampling.hpp"

namespace reuleaux::pipeline {

CapabilityMap capability_of(const ReachabilityMap& map, const CapabilityOptions& options,
                            const std::string& source) {
  if (map.metadata.sampling.empty()) {
    throw Error(source +
                ": the map does not record its pose sampling, which a capability map needs");
  }
  const SphereOffsets offsets = sphere_offsets(parse_sampling(map.metadata.sampling));
  return make_capability_map(map, offsets, options);
}

EvaluationResult evaluate_accuracy(const Arm& arm, const ReachabilityMap& map,
                                   MapEvaluationOptions options) {
  options.validator = arm.self_collision();
  return evaluate_map(map, arm.chain(), arm.solver(), options);
}

}  // namespace reuleaux::pipeline
