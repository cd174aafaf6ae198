// SPDX-License-Identifier: BSD-3-Clause
#include "format.hpp"

#include <cmath>
#include <cstdio>

namespace reuleaux::cli {

std::string format_number(double value, int significant) {
  if (std::isnan(value)) {
    return "nan";
  }
  if (std::isinf(value)) {
    return value > 0 ? "inf" : "-inf";
  }
  // Values this small are rounding noise of quantities of order one (m, rad, D in %).
  if (std::abs(value) < 1e-12) {
    return "0";
  }
  char buffer[64];
  std::snprintf(buffer, sizeof buffer, "%.*g", significant, value);
  return buffer;
}

std::string format_fixed(double value, int decimals) {
  char buffer[64];
  std::snprintf(buffer, sizeof buffer, "%.*f", decimals, value);
  std::string s = buffer;
  // "-0.000" reads as a sign error: print the rounded zero unsigned.
  if (s.front() == '-' && s.find_first_not_of("-0.") == std::string::npos) {
    s.erase(0, 1);
  }
  return s;
}

std::string count(std::size_t n, const std::string& word, const std::string& plural_word) {
  const std::string many = plural_word.empty() ? word + "s" : plural_word;
  return std::to_string(n) + " " + (n == 1 ? word : many);
}

}  // namespace reuleaux::cli
