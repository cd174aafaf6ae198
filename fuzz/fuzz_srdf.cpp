// SPDX-License-Identifier: BSD-3-Clause
// SRDF text against a fixed small robot. Only reuleaux::Error may leave.
#include "reuleaux/core/error.hpp"
#include "reuleaux/io/srdf_loader.hpp"
#include "reuleaux/io/urdf_loader.hpp"

#include "fuzz_support.hpp"

#include <optional>

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  static const reuleaux::RobotModel model =
      reuleaux::io::load_urdf(REULEAUX_FUZZ_DATA_DIR "/planar_3r.urdf").model;
  try {
    (void)reuleaux::io::parse_srdf(reuleaux::fuzz::as_text(data, size), "fuzz.srdf", model);
  } catch (const reuleaux::Error&) {
  }
  return 0;
}
