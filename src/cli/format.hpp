// SPDX-License-Identifier: BSD-3-Clause
#pragma once

// Numbers and counts printed for people.

#include <cstddef>
#include <string>

namespace reuleaux::cli {

/// `value` with `significant` digits, rounding-noise zeros printed as 0 (6.04785e-17 -> "0"),
/// no trailing zeros, and no exponent for ordinary magnitudes.
[[nodiscard]] std::string format_number(double value, int significant = 6);

/// `value` with exactly `decimals` digits after the point (a -0 is printed as 0).
[[nodiscard]] std::string format_fixed(double value, int decimals);

/// "1 solution", "3 solutions"; `plural_word` for irregular plurals.
[[nodiscard]] std::string count(std::size_t n, const std::string& word,
                                const std::string& plural_word = "");

}  // namespace reuleaux::cli
