// SPDX-License-Identifier: BSD-3-Clause
#include "reuleaux/robot/ik_ur.hpp"

#include "reuleaux/core/error.hpp"

namespace reuleaux {

AnalyticFit check_ur_fit(const KinematicChain& /*chain*/) {
  return {false, "the ur solver is not part of this build"};
}

std::unique_ptr<IkSolver> make_ur_solver(const KinematicChain& chain) {
  throw Error(chain.source() + ": " + check_ur_fit(chain).reason);
}

}  // namespace reuleaux
