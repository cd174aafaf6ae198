// SPDX-License-Identifier: BSD-3-Clause
// Scene YAML (objects relative to the seed folder). Only reuleaux::Error may leave.
#include "reuleaux/core/error.hpp"
#include "reuleaux/io/scene_loader.hpp"

#include "fuzz_support.hpp"

#include <string>

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  try {
    const reuleaux::Scene scene =
        reuleaux::io::parse_scene(std::string(reuleaux::fuzz::as_text(data, size)),
                                  "fuzz_scene.yaml", REULEAUX_FUZZ_DATA_DIR);
    for (const auto& object : scene.objects) {
      if (!object.geometry.size.allFinite() ||
          !object.geometry.T_link_geometry.matrix().allFinite()) {
        reuleaux::fuzz::finding("a scene object has non-finite numbers");
      }
    }
  } catch (const reuleaux::Error&) {
  }
  return 0;
}
