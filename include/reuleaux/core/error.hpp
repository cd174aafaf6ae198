// SPDX-License-Identifier: BSD-3-Clause
#pragma once

/// @file
/// The one exception type of the library, thrown for invalid input, configuration or files.
/// Its message names the item, the value and (where there is one) the file. Expected outcomes,
/// such as an unreachable pose, are reported as values, never by exception.

#include <stdexcept>
#include <string>

namespace reuleaux {

/// Invalid input, configuration or file. The message is meant for the user as it is.
class Error : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

}  // namespace reuleaux
