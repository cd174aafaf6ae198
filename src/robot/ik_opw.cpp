// SPDX-License-Identifier: BSD-3-Clause
#include "reuleaux/robot/ik_opw.hpp"

#include "reuleaux/core/error.hpp"

namespace reuleaux {

AnalyticFit check_opw_fit(const KinematicChain& /*chain*/) {
  return {false, "the opw solver is not part of this build"};
}

std::unique_ptr<IkSolver> make_opw_solver(const KinematicChain& chain) {
  throw Error(chain.source() + ": " + check_opw_fit(chain).reason);
}

}  // namespace reuleaux
