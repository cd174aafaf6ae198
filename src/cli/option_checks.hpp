// SPDX-License-Identifier: BSD-3-Clause
#pragma once

/// @file
/// Command-line checks: numbers finite and in range (CLI11's PositiveNumber and Range let NaN
/// through), counts written as plain digits (so "-1" is not read as a huge count), and words
/// from a fixed list.

#include <CLI/CLI.hpp>

#include <charconv>
#include <cmath>
#include <cstdio>
#include <initializer_list>
#include <string>
#include <vector>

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

/// One of the given words, spelled exactly.
inline CLI::Validator one_of(std::initializer_list<const char*> words) {
  std::vector<std::string> list(words.begin(), words.end());
  std::string text;
  for (const std::string& w : list) {
    text += (text.empty() ? "" : ", ") + w;
  }
  return CLI::Validator(
      [list, text](std::string& s) -> std::string {
        for (const std::string& w : list) {
          if (s == w) {
            return {};
          }
        }
        return "expected one of " + text + ", got '" + s + "'";
      },
      "one of " + text);
}

}  // namespace reuleaux::cli
