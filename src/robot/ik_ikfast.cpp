// SPDX-License-Identifier: BSD-3-Clause
#include "reuleaux/robot/ik_ikfast.hpp"

#include "reuleaux/core/error.hpp"

namespace reuleaux {

std::unique_ptr<IkSolver> make_ikfast_solver(const KinematicChain& /*chain*/,
                                             const std::filesystem::path& library) {
  throw Error(library.string() + ": IKFast solvers are not part of this build");
}

}  // namespace reuleaux
