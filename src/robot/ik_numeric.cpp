// SPDX-License-Identifier: BSD-3-Clause
#include "reuleaux/robot/ik_numeric.hpp"

#include "reuleaux/core/error.hpp"

namespace reuleaux {

std::unique_ptr<IkSolver> make_numeric_solver(const KinematicChain& chain,
                                              const NumericIkOptions& /*options*/) {
  throw Error(chain.source() + ": the numeric solver is not part of this build");
}

}  // namespace reuleaux
