// SPDX-License-Identifier: BSD-3-Clause
#include "reuleaux/robot/ik_factory.hpp"

#include "reuleaux/core/error.hpp"
#include "reuleaux/robot/ik_ikfast.hpp"
#include "reuleaux/robot/ik_numeric.hpp"
#include "reuleaux/robot/ik_opw.hpp"
#include "reuleaux/robot/ik_shoulder.hpp"
#include "reuleaux/robot/ik_ur.hpp"

#include <charconv>
#include <string>

namespace reuleaux {

std::vector<std::pair<std::string, AnalyticFit>> analytic_fits(const KinematicChain& chain) {
  return {{"ur", check_ur_fit(chain)},
          {"opw", check_opw_fit(chain)},
          {"shoulder", check_shoulder_fit(chain)}};
}

std::string auto_family(const KinematicChain& chain) {
  if (check_ur_fit(chain).fits) {
    return "ur";
  }
  if (check_opw_fit(chain).fits) {
    return "opw";
  }
  return "numeric";
}

std::unique_ptr<IkSolver> make_ik_solver(const KinematicChain& chain, std::string_view spec,
                                         const IkSolverOptions& options) {
  constexpr std::string_view kIkfast = "ikfast:";
  if (std::string reason = followers_reason(chain); !reason.empty()) {
    throw Error(reason);
  }
  if (spec == "auto") {
    const std::string family = auto_family(chain);
    if (family == "ur") {
      return make_ur_solver(chain);
    }
    if (family == "opw") {
      return make_opw_solver(chain);
    }
    return make_numeric_solver(chain, options.numeric);
  }
  if (spec == "ur") {
    return make_ur_solver(chain);
  }
  if (spec == "opw") {
    return make_opw_solver(chain);
  }
  constexpr std::string_view kShoulder = "shoulder";
  if (spec == kShoulder) {
    return make_shoulder_solver(chain, options.shoulder_joint7_samples);
  }
  if (spec.starts_with(kShoulder) && spec.size() > kShoulder.size() + 1 &&
      spec[kShoulder.size()] == ':') {
    const std::string_view count = spec.substr(kShoulder.size() + 1);
    int samples = 0;
    const auto [end, ec] = std::from_chars(count.data(), count.data() + count.size(), samples);
    if (ec != std::errc() || end != count.data() + count.size() || samples < 1) {
      throw Error("IK solver '" + std::string(spec) +
                  "': the number of joint-7 values must be a whole number >= 1, got '" +
                  std::string(count) + "'");
    }
    return make_shoulder_solver(chain, samples);
  }
  if (spec == "numeric") {
    return make_numeric_solver(chain, options.numeric);
  }
  if (spec.starts_with(kIkfast) && spec.size() > kIkfast.size()) {
    return make_ikfast_solver(chain, std::string(spec.substr(kIkfast.size())), options.ikfast);
  }
  throw Error("unknown IK solver '" + std::string(spec) +
              "' (expected auto, ur, opw, shoulder[:N], numeric or ikfast:LIBRARY)");
}

}  // namespace reuleaux
