// SPDX-License-Identifier: BSD-3-Clause
#include "reuleaux/robot/ik_factory.hpp"

#include "reuleaux/core/error.hpp"
#include "reuleaux/robot/ik_ikfast.hpp"
#include "reuleaux/robot/ik_numeric.hpp"
#include "reuleaux/robot/ik_opw.hpp"
#include "reuleaux/robot/ik_ur.hpp"

#include <string>

namespace reuleaux {

std::vector<std::pair<std::string, AnalyticFit>> analytic_fits(const KinematicChain& chain) {
  return {{"ur", check_ur_fit(chain)}, {"opw", check_opw_fit(chain)}};
}

std::unique_ptr<IkSolver> make_ik_solver(const KinematicChain& chain, std::string_view spec,
                                         const IkSolverOptions& options) {
  constexpr std::string_view kIkfast = "ikfast:";
  if (std::string reason = followers_reason(chain); !reason.empty()) {
    throw Error(reason);
  }
  if (spec == "auto") {
    if (check_ur_fit(chain).fits) {
      return make_ur_solver(chain);
    }
    if (check_opw_fit(chain).fits) {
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
  if (spec == "numeric") {
    return make_numeric_solver(chain, options.numeric);
  }
  if (spec.starts_with(kIkfast) && spec.size() > kIkfast.size()) {
    return make_ikfast_solver(chain, std::string(spec.substr(kIkfast.size())), options.ikfast);
  }
  throw Error("unknown IK solver '" + std::string(spec) +
              "' (expected auto, ur, opw, numeric or ikfast:LIBRARY)");
}

}  // namespace reuleaux
