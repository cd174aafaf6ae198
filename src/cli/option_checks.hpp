// SPDX-License-Identifier: BSD-3-Clause
#pragma once

/// @file
/// Command-line checks for numeric options: finite and in range (CLI11's PositiveNumber and
/// Range let NaN through), counts written as plain digits (so "-1" is not read as a huge count).

#include <CLI/CLI.hpp>

#include <charconv>
#include <cmath>
#include <cstdio>
#include <string>

namespace reuleaux::cli {

/// A real number, finite, in [lo, hi].
inline CLI::Validator finite_in(double lo, double hi) {
  char range[64];
  std::snprintf(range, sizeof range, "[%g, %g]", lo, hi);
  return CLI::Validator(
      [lo, hi, text = std::string(range)](std::string& s) -> std::string {
        double v = 0.0;
        const auto [ptr, ec] = std::from_chars(s.data(), s.data() + s.size(), v);
        if (ec != std::errc() || ptr != s.data() + s.size() || !std::isfinite(v) || v < lo ||
            v > hi) {
          return "must be a finite number in " + text + ", got " + s;
        }
        return {};
      },
      std::string("FINITE in ") + range);
}

/// A whole number of digits only, in [lo, hi].
inline CLI::Validator count_in(unsigned long long lo, unsigned long long hi) {
  return CLI::Validator(
      [lo, hi](std::string& s) -> std::string {
        unsigned long long v = 0;
        const auto [ptr, ec] = std::from_chars(s.data(), s.data() + s.size(), v);
        if (s.empty() || ec != std::errc() || ptr != s.data() + s.size() || v < lo || v > hi) {
          return "must be a whole number in [" + std::to_string(lo) + ", " + std::to_string(hi) +
                 "], got " + s;
        }
        return {};
      },
      "INT in [" + std::to_string(lo) + ", " + std::to_string(hi) + "]");
}

}  // namespace reuleaux::cli
